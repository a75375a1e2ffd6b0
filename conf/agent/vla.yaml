# The fine-tuned VLA (`spikevla eval embedded agent=vla agent.checkpoint=data/checkpoints/vla_embedded`).
name: vla
_target_: spikevla_cli.vla.agent.VLAAgent
checkpoint: data/checkpoints/vla_embedded   # a VLA directory written by `spikevla finetune` (<run dir>/vla)
device: ${device}
spiking: false                 # true: the spiking VLA, the modules below spiking (Spike-L lands with the Spike-L branch)
# Spike-L contract keys (the Spike-L branch adds the same three; the report and the paper_modules/paper_quant presets read them)
modules: [vision, llm]         # which modules spike when spiking=true: [llm] = tab:vlt "w/o V", [vision] = "w/o L"
timesteps: 16                  # T of every spiking module (tab:vlt: 8 and 16)
quant: null                    # null | int4_rtn | int4_gptq: the INT4 ANN baselines of tab:quant
instructions: own              # own | shuffled (each episode gets another episode's instruction: the ablation)
split: ${benchmark.split}      # the instruction pool for `shuffled`
torch_threads: 1               # torch intra-op threads (a shared 2-core CPU)
e_mac_pj: ${energy.e_mac_pj}   # energy_j per episode = dense MACs x E_MAC (ANN)
