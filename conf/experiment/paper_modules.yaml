# @package _global_
# tab:vlt (spiking-modules ablation) on the embedded benchmark: `spikevla eval embedded experiment=paper_modules`
# A multirun of agent=vla, one job per tab:vlt row: each conf/vla_variant/<row>.yaml sets the contract keys
# agent.spiking, agent.modules, agent.timesteps (T=8, 16) and agent.quant; every job on the same episodes; one
# parent run. Full scale: `spikevla eval r2r experiment=paper_modules agent.checkpoint=<VLA dir> device=cuda ...`.
defaults:
  - override /agent: vla
hydra:
  mode: MULTIRUN
  sweeper:
    params:
      # ANN; Spike-L only (w/o V) and Spike-V only (w/o L) at T=8, 16 (the paper gives no T for w/o V: both run);
      # the full SpikeVLA at T=8, 16; the INT4 ANN baselines (RTN, GPTQ) beside them
      +vla_variant: ann,wo_v_t8,wo_v_t16,wo_l_t8,wo_l_t16,spike_t8,spike_t16,int4_rtn,int4_gptq
benchmark:
  split: val_unseen
tracking:
  tags:
    table: vlt
