# Embedded MuJoCo backend (`spikevla eval embedded backend.mode=discrete|legged`).
name: embedded
mode: discrete                 # discrete: VLN-CE teleport actions; legged: the Go2 walks each action in MuJoCo
render: true                   # egocentric RGB (MUJOCO_GL=osmesa|egl); false: blind agents only
grid_resolution: 0.05          # m per geodesic-grid cell (16-connected: <= 2.7% over-estimate)
shortest_path_sensor: true     # privileged oracle action observation (what agent=oracle reads)
legged:                        # backend.mode=legged: NaVILA-Bench's action -> velocity mapping
  controller: auto             # auto: Spike-A checkpoint if present, else the scripted gait | spike_a | scripted
  checkpoint: data/checkpoints/spike_a_go2_flat.pt
  forward_speed: 0.5           # m/s, NaVILA-Bench get_vel_command
  turn_rate: 0.5235987755982988   # rad/s = pi/6, NaVILA-Bench
  control_dt: 0.02             # s, 50 Hz policy step (NaVILA-Bench decimation 4 x 0.005 s)
  settle_steps: 25             # zero-command policy steps before each episode (warm-up)
  fall_height: 0.15            # m; trunk below this (or tilted > fall_tilt) = a fall, episode ends
  fall_tilt: 1.0               # rad
