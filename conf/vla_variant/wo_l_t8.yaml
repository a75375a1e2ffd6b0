# @package agent
# tab:vlt row "SpikeVLA w/o L (T=8)" (Spike-V only): `spikevla eval embedded agent=vla +vla_variant=wo_l_t8` (a job of experiment=paper_modules / paper_quant).
spiking: true
modules: [vision]
timesteps: 8
quant: null
