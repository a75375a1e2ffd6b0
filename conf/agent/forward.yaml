# Forward-only baseline: walk straight, then STOP (`spikevla eval embedded agent=forward`).
name: forward
_target_: spikevla_cli.agents.baselines.ForwardAgent
forward_steps: 37   # VLN-CE HandcraftedAgent: 37 x 0.25 m = 9.25 m, about the mean R2R path
