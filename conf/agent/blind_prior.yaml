# Blind-prior baseline: walks to the most probable goal of the train split's goal distribution, never reads the instruction (`spikevla eval embedded agent=blind_prior`).
name: blind_prior
_target_: spikevla_cli.agents.blind_prior.BlindPriorAgent
success_distance: ${metrics.success_distance}   # m: it maximises the prior chance of ending this close to the goal
train_split: train                               # the split whose goals it learns (in benchmark.data_dir)
radius: ${benchmark.task.agent_radius}
at_furniture: 1.3      # m: a goal this close to a piece of furniture's footprint counts as "at" that piece
front_offset: 0.7      # m: furniture candidates stand this far in front of the piece, beyond its depth
stop_radius: 0.5       # m: the path follower stops this close to its chosen goal
plan_margin: 0.1       # m: extra clearance of the planning graph over agent_radius (keeps paths off walls)
