# Embedded MuJoCo backend (`spikevla eval embedded backend.mode=discrete|legged`).
name: embedded
mode: discrete                 # discrete: VLN-CE teleport actions; legged: the Go2 walks each action in MuJoCo
render: true                   # egocentric RGB (MUJOCO_GL=osmesa|egl); false: blind agents only
shortest_path_sensor: true     # privileged oracle action observation (what agent=oracle reads)
stop_radius: 0.5               # m, the oracle sensor says STOP within this geodesic distance (VLN-CE SHORTEST_PATH_SENSOR.GOAL_RADIUS)
legged:                        # backend.mode=legged: NaVILA-Bench's action -> velocity mapping
  controller: auto             # auto: the Spike-A checkpoint if the file exists, else scripted | spike_a | scripted
  checkpoint: data/checkpoints/spike_a_dagger_go2_flat.pt   # the best Spike-A (tracking, data/checkpoints/README.md)
  forward_speed: 0.5           # m/s, NaVILA-Bench get_vel_command
  turn_rate: 0.5235987755982988   # rad/s = pi/6, NaVILA-Bench
  settle_steps: 25             # zero-command 50 Hz control steps before each episode (NaVILA-Bench warms up 100)
  camera_pos: [0.3, 0.0, 0.08] # m, egocentric camera on the trunk (front, above the head), looking forward
  stop_radius: 0.5             # m, the oracle sensor's STOP distance when walking (VLN-CE's 0.5 m)
  plan_margin: 0.2             # m, the oracle plans on a grid inflated by radius + this (Go2 feet reach ~0.24 m)
  fall_height: 0.15            # m; trunk below this (or tilted > fall_tilt) = a fall, episode ends
  fall_tilt: 1.0               # rad
  stuck_actions: 40            # end the episode if the trunk stayed within stuck_radius over this many actions
  stuck_radius: 0.15           # m (NaVILA-Bench stops after 1,000 stationary 50 Hz steps = 20 s = 40 actions)
  torch_threads: 1             # torch intra-op threads for the 50 Hz policy (2.3 ms vs 57 ms per step here)
