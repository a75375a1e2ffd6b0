# The fine-tuned VLA (`spikevla eval embedded agent=vla agent.checkpoint=data/checkpoints/vla_embedded`); SpikeVLA: agent.spiking=true.
defaults:
  - /spike_l@spike_l: default  # agent.spike_l.* = conf/spike_l/default.yaml (override e.g. agent.spike_l.merge_window=4)
  - _self_
name: vla
_target_: spikevla_cli.vla.evaluate.agent.VLAAgent
checkpoint: data/checkpoints/vla_embedded   # a VLA directory written by `spikevla finetune` (<run dir>/vla) or `spikevla convert target=vla`
device: ${device}
instructions: own              # own | shuffled (each episode gets another episode's instruction: the ablation)
stop_bias: 0.0                 # added to the stop answer's logit where it leaves the other actions; < 0 stops less (0: NaVILA's greedy decoding; docs/vla.md)
split: ${oc.select:benchmark.split,val_unseen}   # the instruction pool for `shuffled` (calibration must use another split)
torch_threads: 1               # torch intra-op threads (a shared 2-core CPU)
e_mac_pj: ${energy.e_mac_pj}   # energy: dense MACs x E_MAC ...
e_ac_pj: ${energy.e_ac_pj}     # ... + synaptic operations x E_AC (spiking modules), per module (docs/spike_l.md)
mac_bits: ${energy.mac_bits}   # ACE = MACs x mac_bits[0] x mac_bits[1] + SOPs x ac_bits[0] x ac_bits[1] (the energy preset's)
ac_bits: ${energy.ac_bits}
# SpikeVLA (docs/spike_l.md "SpikeVLA in the closed loop"): converted at start-up, or loaded from cache_dir
spiking: false                 # true: Spike-V on the tower and/or Spike-L on the LLM (agent.modules)
modules: [vision, llm]         # what spikes: [vision, llm] full SpikeVLA | [llm] w/o V | [vision] w/o L (tab:vlt)
timesteps: ${oc.select:spike_l.timesteps,16}   # T of Spike-V and Spike-L (tab:vlt: 8, 16); 16 = Spike-L's default (T' = T/L = 2 at L = 8) and the top of Spike-V's T grid
spike_l:                       # Spike-L settings: the spike_l group above; its T is agent.timesteps
  timesteps: ${..timesteps}
spike_v: {}                    # overrides of Spike-V's conversion settings (conf/snn/spike_v.yaml, conf/calibration/default.yaml: percentile, threshold_scale, num_levels, granularity, ...)
quant: null                    # int4_rtn | int4_gptq: weight-only INT4 of the LLM's block Linears (tab:quant baselines; not with spiking)
calibration:                   # Spike-V thresholds, Spike-L saliency + GPTQ Hessians, INT4 GPTQ: prompts of TRAIN episodes
  data_dir: ${oc.select:benchmark.data_dir,data/vln/embedded}   # an R2R-CE folder with {split}/ and scenes/
  split: train                 # never the evaluated split (refused)
  episodes: 8                  # first N train episodes, replayed along their ground-truth actions
  samples_per_episode: 4       # decision points per episode (evenly spaced): 32 prompts x (32 visual + ~45 text) tokens
  image_px: 96                 # render size, resized to the model's 64 px (as the SFT data: docs/vla.md)
  batch_size: 8                # frames per Spike-V calibration batch
  annotations: null            # full scale: a data=vlnce folder (NaVILA train annotations + rendered frames) instead of the embedded replay
  annotation_file: train.json
cache_dir: ~/.cache/spikevla/spike_vla   # converted models keyed by checkpoint files + every setting above (null: convert every time)
