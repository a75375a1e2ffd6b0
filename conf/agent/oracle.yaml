# Oracle agent: follows the simulator's shortest-path sensor (`spikevla eval embedded agent=oracle`).
name: oracle
_target_: spikevla_cli.agents.baselines.OracleAgent
