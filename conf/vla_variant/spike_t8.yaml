# @package agent
# tab:vlt row "SpikeVLA (T=8)" (Spike-V + Spike-L): `spikevla eval embedded agent=vla +vla_variant=spike_t8` (a job of experiment=paper_modules / paper_quant).
spiking: true
modules: [vision, llm]
timesteps: 8
quant: null
