# Published numbers of the SpikeVLA paper, one block per table (key = our table id, `label` = the paper's \label),
# shown beside ours by `spikevla report` when report.paper_values=on. Units as printed in the paper (OS/SR/SPL/nDTW
# in %, Mem in MB unless stated, energy in J or uJ, ACEs in 1e12 or 1e6); "-" in the paper is null here.
ann2sn:
  source: "SpikeVLA paper, Table tab:ann2sn (SigLIP2 so400m, ImageNet calibration)"
  columns: [T, mse, ifr, afr, energy_j]
  rows:
    - [2, 2.4648, 0.3456, 0.2372, 0.3091]
    - [4, 1.4209, 0.4744, 0.3526, 2.2458]
    - [6, 0.6577, 0.3950, 0.3777, 4.4890]
    - [8, 0.3704, 0.3176, 0.3665, 6.2860]
    - [10, 0.2456, 0.2723, 0.3497, 7.7378]
    - [12, 0.1863, 0.2384, 0.3324, 8.9972]
    - [14, 0.1498, 0.2190, 0.3169, 10.1200]
    - [16, 0.1237, 0.2072, 0.3034, 11.1500]
table1:
  source: "SpikeVLA paper, Table tab:table1 (R2R-CE val-unseen; Mem MB, Eng J, ACEs 1e12)"
  columns: [method, ne, os, sr, spl, mem_mb, energy_j, ace]
  rows:
    - [CM2, 7.02, 41.0, 34.0, 27.0, null, null, null]
    - [WS-MGMap, 6.28, 47.0, 38.0, 34.0, null, null, null]
    - [CMA, 6.20, 52.0, 41.0, 36.0, null, null, null]
    - [Sim2Sim, 6.07, 52.0, 43.0, 36.0, null, null, null]
    - [GridMM, 5.11, 61.0, 49.0, 41.0, null, null, null]
    - [Ego2-Map, 5.54, 56.0, 47.0, 41.0, null, null, null]
    - [DreamWalker, 5.53, 59.0, 49.0, 44.0, null, null, null]
    - [HAMT+ScaleVLN, 4.80, null, 55.0, 51.0, null, null, null]
    - [ETPNav, 4.71, 65.0, 57.0, 49.0, null, null, null]
    - [HNR, 4.42, 67.0, 61.0, 51.0, null, null, null]
    - [AO-Planner, 5.55, 59.0, 47.0, 33.0, null, null, null]
    - [NaVid, 5.47, 49.0, 37.0, 35.0, 14231.96, 157.29, 4376.68]
    - [UniNaVid, 5.58, 53.3, 47.0, 42.7, 14231.96, 157.29, 4376.68]
    - [NaVILA, 5.28, 61.5, 53.9, 49.3, 16119.98, 141.25, 3930.21]
    - [MapNav, 4.93, 53.0, 39.7, 37.2, null, null, null]
    - [SpikeVLA, 5.38, 63.4, 53.3, 47.9, 6249.18, 49.09, 1196.16]
table2:
  source: "SpikeVLA paper, Table tab:table2 (RxR-CE val-unseen; Mem MB, Eng J, ACEs 1e12)"
  columns: [method, ne, sr, spl, ndtw, mem_mb, energy_j, ace]
  rows:
    - [BEVBert, 4.00, 68.5, null, 69.6, null, null, null]
    - [CMA, 8.76, 26.5, 22.1, 47.0, null, null, null]
    - [ETPNav, 5.64, 54.7, 44.8, 61.9, null, null, null]
    - [HNR, 5.50, 56.3, 46.7, 63.5, null, null, null]
    - [AO-Planner, 7.06, 43.3, 30.5, 50.1, null, null, null]
    - [UniNaVid, 6.24, 48.7, 40.9, null, 14231.96, 157.29, 4376.68]   # nDTW cell empty in the paper
    - [NaVILA, 6.12, 52.3, 46.1, 61.0, 16119.98, 141.25, 3930.21]
    - [SpikeVLA, 6.20, 51.9, 45.3, 60.4, 6249.18, 49.09, 1196.16]
table3:
  source: "SpikeVLA paper, Table tab:table3 (VLN-CE-Isaac, 1,077 episodes; NaVILA-R reproduced by the authors)"
  columns: [method, ne, os, sr, spl, mem_mb, energy_j, ace]
  rows:
    - [NaVILA-R, 6.29, 52.1, 36.5, 29.5, 16126.18, 141.25, 3930.21]
    - [SpikeVLA, 6.02, 53.6, 32.7, 28.5, 6251.53, 44.23, 1109.61]
table4:
  source: "SpikeVLA paper, Table tab:table4 (closed-loop low-level policy; Eng uJ, ACEs 1e6)"
  columns: [method, lin_vel_error, ang_vel_error, mem_mb, energy_uj, ace]
  rows:
    - [NaVILA, 0.23, 0.38, 1.20, 5.80, 161.48]
    - [SpikeVLA, 0.42, 0.29, 2.35, 0.31, 5.53]
table6:
  source: "SpikeVLA paper, Table tab:table6 (population encoder kernels; Eng uJ, ACEs 1e6)"
  columns: [method, reward, mel, mem_mb, energy_uj, ace]
  rows:
    - [ANN, 33.45, 976.81, 1.20, 5.80, 161.48]
    - [gaussian, 23.10, 973.11, 2.35, 0.41, 7.34]
    - [imq, 22.73, 939.35, 2.35, 0.68, 12.06]
    - [triangular, 25.15, 966.29, 2.35, 0.25, 4.42]
    - [laplacian, 26.72, 983.94, 2.35, 0.31, 5.53]
action_ablation_T:
  source: "SpikeVLA paper, Table tab:action_ablation_T (baseline T=3; Eng uJ, ACEs 1e6)"
  columns: [method, timesteps, pop_dim, actor_dims, critic_dims, lin_vel_error, ang_vel_error, mem_mb, energy_uj, ace]
  rows:
    - ["T=2", 2, 5, "[128, 128]", "[512, 256, 128]", 0.44, 0.55, 2.35, 0.07, 1.24]
    - ["T=3*", 3, 5, "[128, 128]", "[512, 256, 128]", 0.35, 0.47, 2.35, 0.10, 1.76]
    - ["T=5", 5, 5, "[128, 128]", "[512, 256, 128]", 0.35, 0.45, 2.35, 0.31, 5.53]
action_ablation_P:
  source: "SpikeVLA paper, Table tab:action_ablation_P (baseline P=5; Eng uJ, ACEs 1e6)"
  columns: [method, timesteps, pop_dim, actor_dims, critic_dims, lin_vel_error, ang_vel_error, mem_mb, energy_uj, ace]
  rows:
    - ["P=2", 3, 2, "[128, 128]", "[512, 256, 128]", 0.77, 0.59, 0.98, 0.03, 0.53]
    - ["P=3", 3, 3, "[128, 128]", "[512, 256, 128]", 0.65, 0.68, 1.43, 0.15, 2.62]
    - ["P=5*", 3, 5, "[128, 128]", "[512, 256, 128]", 0.35, 0.47, 2.35, 0.10, 1.76]
action_ablation_A:
  source: "SpikeVLA paper, Table tab:action_ablation_A (the paper stars [256, 128]; its T/P tables use [128, 128])"
  columns: [method, timesteps, pop_dim, actor_dims, critic_dims, lin_vel_error, ang_vel_error, mem_mb, energy_uj, ace]
  rows:
    - ["A=[128, 128]", 3, 5, "[128, 128]", "[512, 256, 128]", 0.35, 0.47, 2.35, 0.10, 1.76]
    - ["A=[256, 128]*", 3, 5, "[256, 128]", "[512, 256, 128]", 0.43, 0.48, 4.63, 0.17, 2.96]
    - ["A=[256, 256]", 3, 5, "[256, 256]", "[512, 256, 128]", 0.34, 0.49, 4.48, 0.34, 6.14]
action_ablation_C:
  source: "SpikeVLA paper, Table tab:action_ablation_C (baseline [512, 256, 128]; Eng uJ, ACEs 1e6)"
  columns: [method, timesteps, pop_dim, actor_dims, critic_dims, lin_vel_error, ang_vel_error, mem_mb, energy_uj, ace]
  rows:
    - ["C=[512, 256, 128]*", 3, 5, "[128, 128]", "[512, 256, 128]", 0.35, 0.47, 2.35, 0.10, 1.76]
    - ["C=[512, 256, 256]", 3, 5, "[128, 128]", "[512, 256, 256]", 0.49, 0.54, 2.35, 0.09, 1.58]
    - ["C=[256, 256, 128]", 3, 5, "[128, 128]", "[256, 256, 128]", 0.44, 0.51, 2.35, 0.15, 2.72]
vlt:
  source: "SpikeVLA paper, Table tab:vlt (R2R-CE and RxR-CE val-unseen; Mem MB, Eng J, ACEs 1e12)"
  columns: [method, r2r_ne, r2r_os, r2r_sr, r2r_spl, rxr_ne, rxr_sr, rxr_spl, rxr_ndtw, mem_mb, energy_j, ace]
  rows:
    - ["NaVILA (ANN)", 5.28, 61.5, 53.9, 49.3, 6.12, 52.3, 46.1, 61.0, 16119.98, 141.25, 3930.21]
    - ["SpikeVLA w/o V", 5.56, 61.61, 52.80, 47.69, 6.34, 50.61, 44.35, 59.55, 6248.23, 60.64, 1629.38]
    - ["SpikeVLA w/o L (T=8)", 5.63, 61.34, 50.57, 46.13, 6.63, 48.16, 41.86, 58.61, 16125.93, 124.84, 3410.44]
    - ["SpikeVLA w/o L (T=16)", 5.17, 63.13, 54.70, 49.85, 6.19, 51.86, 46.02, 60.76, 16125.93, 129.70, 3496.99]
    - ["SpikeVLA (T=8)", 5.59, 63.30, 51.39, 45.88, 6.52, 47.83, 41.83, 58.34, 6249.18, 44.23, 1109.61]
    - ["SpikeVLA (T=16)", 5.38, 63.40, 53.29, 47.90, 6.20, 51.92, 45.25, 60.35, 6249.18, 49.09, 1196.16]
quant:
  source: "SpikeVLA paper, Table tab:quant (R2R-CE val-unseen; Mem in GB here, Eng J, ACEs 1e12)"
  columns: [method, ne, os, sr, spl, mem_gb, energy_j, ace]
  rows:
    - ["NaVILA (FP16)", 5.28, 61.5, 53.9, 49.3, 15.7, 141.25, 3930.21]
    - ["NaVILA (INT4)", 5.66, 56.8, 48.2, 43.6, 8.6, 72.49, 982.55]
    - ["SpikeVLA", 5.38, 63.4, 53.3, 47.9, 6.1, 49.09, 1196.16]
