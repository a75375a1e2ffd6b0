# The oracle with independent mistakes (`spikevla eval embedded agent=noisy_oracle backend.render=false`): SR as a
# function of per-step accuracy. Sweep: `agent.error_rate=0,0.1,0.2,0.3,0.4 -m`; null: the confusion's own rows.
name: noisy_oracle
_target_: spikevla_cli.agents.baselines.NoisyOracleAgent
error_rate: null      # P(a wrong action) per step, every oracle action alike; null: 1 - C[a,a]/sum(C[a]) per row
# rows: the oracle's action, columns: the action taken (STOP, FORWARD, LEFT, RIGHT), counts. Default: the shipped
# VLA's teacher-forced action kinds on 512 val_unseen oracle states (scripts/vla_diagnose.py,
# data/checkpoints/vla_embedded/README.md): its per-row accuracy 0.30 / 0.69 / 0.58 / 0.46.
confusion:
  - [6, 10, 3, 1]
  - [3, 226, 53, 46]
  - [2, 23, 42, 6]
  - [1, 32, 16, 42]
seed: ${seed}
