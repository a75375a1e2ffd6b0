# @package agent
# tab:quant row "VLA (INT4 GPTQ)" (GPTQ INT4 weights): `spikevla eval embedded agent=vla +vla_variant=int4_gptq` (a job of experiment=paper_modules / paper_quant).
spiking: false
modules: [vision, llm]
timesteps: 16
quant: int4_gptq
