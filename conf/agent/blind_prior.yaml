# Blind-prior baseline: walks to the most probable goal of the train split's goal distribution, never reads the instruction (`spikevla eval embedded agent=blind_prior`).
name: blind_prior
_target_: spikevla_cli.agents.blind_prior.BlindPriorAgent
success_distance: ${metrics.success_distance}   # m: it maximises the prior chance of ending this close to the goal
train_split: train                               # the split whose goals it learns (in benchmark.data_dir)
radius: ${benchmark.task.agent_radius}
