# @package _global_
# tab:quant (SpikeVLA vs the INT4-quantized ANN VLA) on the embedded benchmark: `spikevla eval embedded experiment=paper_quant`
# A multirun of agent=vla over the contract keys (conf/vla_variant/<row>.yaml): the FP ANN, INT4 weights by RTN and
# by GPTQ (agent.quant), the full SpikeVLA at T=16 (agent.spiking=true); all on the same episodes; one parent run.
# Full scale: `spikevla eval r2r experiment=paper_quant agent.checkpoint=<VLA dir> device=cuda ...`.
defaults:
  - override /agent: vla
hydra:
  mode: MULTIRUN
  sweeper:
    params:
      +vla_variant: ann,int4_rtn,int4_gptq,spike_t16
benchmark:
  split: val_unseen
tracking:
  tags:
    table: quant
