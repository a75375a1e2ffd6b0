# @package agent
# tab:quant row "VLA (INT4 RTN)" (round-to-nearest INT4 weights): `spikevla eval embedded agent=vla +vla_variant=int4_rtn` (a job of experiment=paper_modules / paper_quant).
spiking: false
modules: [vision, llm]
timesteps: 16
quant: int4_rtn
