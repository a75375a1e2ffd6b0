# ANN actor baseline (MLP, same sizes as Spike-A); `spikevla train-policy policy=ann`.
name: ann
class_name: MLPModel            # rsl_rl.models.MLPModel
actor_dims: [128, 128]          # same hidden sizes as Spike-A for a like-for-like energy comparison
activation: elu                 # rsl_rl / Isaac Lab default
critic_dims: [512, 256, 128]
critic_activation: elu
init_std: 1.0
learning_rate: 3.0e-4           # PPO lr (train.algorithm.learning_rate): mujoco_playground rsl_rl Go1 joystick, fixed
