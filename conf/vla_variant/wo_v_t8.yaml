# @package agent
# tab:vlt row "SpikeVLA w/o V (T=8)" (Spike-L only): `spikevla eval embedded agent=vla +vla_variant=wo_v_t8` (a job of experiment=paper_modules / paper_quant).
spiking: true
modules: [llm]
timesteps: 8
quant: null
