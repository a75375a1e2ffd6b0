# The fine-tuned VLA (`spikevla eval embedded agent=vla agent.checkpoint=data/checkpoints/vla_embedded`).
name: vla
_target_: spikevla_cli.vla.agent.VLAAgent
checkpoint: data/checkpoints/vla_embedded   # a VLA directory written by `spikevla finetune` (<run dir>/vla)
device: ${device}
spiking: false                 # true: the Spike-L spiking LLM (not available yet: a one-line error)
instructions: own              # own | shuffled (each episode gets another episode's instruction: the ablation)
split: ${benchmark.split}      # the instruction pool for `shuffled`
torch_threads: 1               # torch intra-op threads (a shared 2-core CPU)
e_mac_pj: ${energy.e_mac_pj}   # energy_j per episode = dense MACs x E_MAC (ANN)
