# habitat-lab 0.3 VLN-v0 backend (`spikevla eval r2r backend=habitat`; needs habitat-sim from conda, extra `habitat`).
name: habitat
mode: discrete
config: benchmark/nav/vln_r2r.yaml   # habitat-lab benchmark config the task starts from
simulator: Sim-v0                    # habitat-sim; EmbeddedSim-v0 = the embedded simulator under habitat-lab
render: true
shortest_path_sensor: true           # VLN-CE ShortestPathSensor (oracle action)
overrides: []                        # extra habitat-lab Hydra overrides, e.g. ["habitat.seed=1"]
