# @package agent
# tab:vlt / tab:quant row "SpikeVLA (T=16)" (Spike-V + Spike-L): `spikevla eval embedded agent=vla +vla_variant=spike_t16` (a job of experiment=paper_modules / paper_quant).
spiking: true
modules: [vision, llm]
timesteps: 16
quant: null
