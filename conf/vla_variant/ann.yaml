# @package agent
# tab:vlt / tab:quant row "VLA (ANN)" (FP, no spiking module): `spikevla eval embedded agent=vla +vla_variant=ann` (a job of experiment=paper_modules / paper_quant).
spiking: false
modules: [vision, llm]
timesteps: 16
quant: null
