# @package agent
# tab:vlt row "SpikeVLA w/o L (T=16)" (Spike-V only): `spikevla eval embedded agent=vla +vla_variant=wo_l_t16` (a job of experiment=paper_modules / paper_quant).
spiking: true
modules: [vision]
timesteps: 16
quant: null
