# VLN-CE's RandomAgent baseline (`spikevla eval embedded agent=random`).
name: random
_target_: spikevla_cli.agents.baselines.RandomAgent
probs: [0.02, 0.68, 0.15, 0.15]   # [STOP, FORWARD, LEFT, RIGHT], VLN-CE nonlearning_agents.py
seed: ${seed}
