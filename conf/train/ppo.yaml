# PPO settings for `spikevla train-policy` (rsl-rl-lib 5.x OnPolicyRunner / PPO keyword arguments).
iterations: 1500                # legged_gym Go2 rough / Isaac Lab rough use 1500; flat Isaac Lab 300 at 4096 envs
resume: null                    # path of a checkpoint (model_<it>.pt / last.pt) to continue from, same iteration counter
num_steps_per_env: 24           # rollout length per iteration (legged_gym / Isaac Lab / playground rsl config)
save_interval: 50               # checkpoint every 50 iterations (mujoco_playground rsl config)
init_at_random_ep_len: true     # spread episode phases so resets do not happen in lockstep
max_wall_s: null                # stop at the first iteration boundary this many seconds after the stage started
                                # (env build included; last.pt written, run FINISHED); null = no limit
teacher: null                   # checkpoint of a trained actor: DAgger warm start of the new actor before PPO (off)
teacher_rounds: 3               # DAgger rounds (round 0 drives with the teacher, later rounds with the student)
teacher_steps: 150              # control steps per round (x num_envs labelled observations)
teacher_updates: 800            # Adam steps on the aggregated data per round
teacher_lr: 1.0e-3
teacher_batch: 512
command_dependence_every: 10   # log train/command_dependence every 10 iterations (0 = off); ~10 ms each
threads: 1                      # torch threads: one beat two in the PPO loop on a shared 2-core box (measured)
algorithm:                      # rsl_rl PPO defaults unless noted (legged_gym / Isaac Lab Go2 use the same)
  learning_rate: ${policy.learning_rate}  # per actor: policy/spike_a.yaml 1e-3, policy/ann.yaml 3e-4
  schedule: fixed               # rsl_rl's adaptive (KL 0.01) schedule drove lr to its 1e-5 floor within ~100
                                # iterations here (3072-sample batches), for Spike-A and the ANN alike
  desired_kl: 0.01              # only used by schedule=adaptive
  entropy_coef: 0.001            # mujoco_playground rsl_rl Go1 joystick config; 0.01 kept the std at 1.0 here
  num_learning_epochs: 5
  num_mini_batches: 4
  clip_param: 0.2
  gamma: 0.99
  lam: 0.95
  value_loss_coef: 1.0
  max_grad_norm: 1.0
