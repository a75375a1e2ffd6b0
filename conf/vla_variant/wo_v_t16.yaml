# @package agent
# tab:vlt row "SpikeVLA w/o V (T=16)" (Spike-L only): `spikevla eval embedded agent=vla +vla_variant=wo_v_t16` (a job of experiment=paper_modules / paper_quant).
spiking: true
modules: [llm]
timesteps: 16
quant: null
