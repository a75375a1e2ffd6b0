"""Go2 MuJoCo velocity-tracking environment (rsl-rl-lib VecEnv) and its closed-loop evaluation.

``go2_constants`` (robot facts) -> ``go2_base`` (model edits, batched stepping) -> ``go2_rewards`` (named terms)
-> ``go2_velocity`` (the task / VecEnv) -> ``evaluation`` (episodes, metrics, spike counting).
"""
