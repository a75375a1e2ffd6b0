# Go2 velocity tracking on flat ground (MuJoCo, menagerie unitree_go2); used by `spikevla train-policy` and `spikevla eval go2`.
name: go2_flat
num_envs: 128            # parallel envs; 128 x 24 steps = 3072 samples/iteration fits 2 CPU cores (notes: ~9k env steps/s)
menagerie_root: null     # null -> $MENAGERIE_ROOT (offline checkout containing unitree_go2/), else the menagerie cache
stepping: rollout        # rollout: one mujoco.rollout call per control step for all envs; loop: python loop (benchmark)
nthread: 2               # rollout threads (this machine has 2 cores)
episode_length_s: 20.0   # 1000 control steps; mujoco_playground Go1 joystick / Isaac Lab velocity task
action_scale: 0.25       # PD target = home + 0.25 * a (legged_gym / Isaac Lab Go2; playground Go1 uses 0.5, which
                         # with init std 1 kept a short CPU run stuck standing)
action_clip: 3.0         # actions clipped to [-3, 3] = +-0.75 rad around home (legged_gym clips at 100)
contact_margin: 0.005    # foot counts as in contact when its centre is below radius + 5 mm (flat ground only)
physics:
  timestep: 0.005        # 200 Hz physics, 4 substeps -> 50 Hz control (legged_gym / Isaac Lab: dt 0.005, decimation 4)
  substeps: 4
  cone: pyramidal        # menagerie uses elliptic + impratio 100: ~4x slower on this CPU (scripts/bench_go2_env.py)
  impratio: 1.0
  iterations: 4          # go2_mjx.xml uses 1; 4 keeps contacts stiff with the Newton solver at 5 ms
  ls_iterations: 8
  foot_condim: 3         # menagerie feet use condim 6 (rolling friction); 3 is the mjx / playground choice
  frictionloss: true     # keep menagerie joint frictionloss 0.2
  kp: 35.0               # PD gains of mujoco_playground Go1 joystick (Kp 35, Kd 0.5); menagerie joint damping 2 is kept
  kd: 0.5
commands:                # sampled uniformly (issue 3 / Isaac Lab UniformVelocityCommand ranges)
  lin_vel_x: [-1.0, 1.0]
  lin_vel_y: [-0.5, 0.5]
  ang_vel_z: [-1.0, 1.0]
  resample_s: [5.0, 10.0]  # resample every U(5, 10) s (mjlab uses 3-8 s, Isaac Lab 10 s)
  standing_prob: 0.1       # 10% zero commands (mjlab rel_standing_envs 0.1)
noise:                   # uniform U(-1,1) * level on actor obs (mujoco_playground Go1 joystick noise_config)
  enabled: true
  linvel: 0.1
  gyro: 0.2
  gravity: 0.05
  joint_pos: 0.03
  joint_vel: 1.5
domain_rand:             # light DR: a pool of model copies, each env draws one at reset
  enabled: true
  num_models: 8
  floor_friction: [0.4, 1.0]   # mujoco_playground randomize.py floor friction U(0.4, 1.0)
  base_mass_add: [-1.0, 1.0]   # mujoco_playground torso mass +U(-1, 1) kg
reset:
  yaw: 3.14              # initial yaw U(-pi, pi) (mujoco_playground reset)
  joint_pos: 0.05        # joint jitter around home (mujoco_playground qpos0 jitter +-0.05)
  base_vel: 0.2          # base 6-D velocity U(+-0.2); playground uses 0.5, lowered for a short CPU budget
termination:
  min_up_z: 0.5          # fall when the base z-axis tilts more than 60 deg (mjlab bad_orientation 70 deg)
  min_base_height: 0.12  # or when the base drops below 12 cm (body on the floor)
gait:                    # gait clock (envs/gait.py); not in the paper: env.gait.enabled=false = its 48-d observation
  enabled: true          # (sin, cos) of a per-env phase appended to the actor (and critic) observation; without
                         # it PPO alone never found a gait for Spike-A in 60 min here (docs/policy.md)
  frequency_hz: 2.0      # gait cycles per second (Walk These Ways trains Go1 gaits at 2-4 Hz)
  offsets: [0.0, 0.5, 0.5, 0.0]   # FL, FR, RL, RR phase offsets: a trot (diagonal pairs in phase)
  duty: 0.5              # share of the cycle a foot is in stance
  swing_height: 0.08     # swing-foot clearance target (m) of gait_clearance (Walk These Ways default 0.08)
rewards:
  tracking_sigma: 0.25   # exp(-err^2 / 0.25) in legged_gym, Isaac Lab and mujoco_playground
  air_time_target: 0.1   # mujoco_playground feet_air_time offset (s)
  soft_joint_limit: 0.95 # mujoco_playground soft_joint_pos_limit_factor
  clip_negative: true    # total step reward clipped at 0 (playground clip / legged_gym only_positive_rewards)
  scales:                # reward = sum(scale * term * dt); sources: mujoco_playground Go1 joystick unless noted
    tracking_lin_vel: 1.5   # Isaac Lab Go2 rough: 1.5 (playground 1.0)
    tracking_ang_vel: 0.75  # Isaac Lab Go2 rough: 0.75 (playground 0.5)
    lin_vel_z: -0.5
    ang_vel_xy: -0.05
    orientation: -5.0
    torques: -2.0e-4        # legged_gym Go2 / Isaac Lab Go2 (sum of squares form)
    action_rate: -0.01
    pose: 0.0               # playground 0.5; off: it held a short CPU run at the standing optimum
    dof_pos_limits: -1.0
    feet_air_time: 0.25     # Isaac Lab Go2 flat: 0.25
    stand_still: -1.0
    gait_contact: 1.0       # + share of feet matching the gait clock's schedule (dropped without env.gait.enabled)
    gait_clearance: -30.0   # - squared swing-height miss of the scheduled swing feet (Walk These Ways: -30)
    termination: -1.0
