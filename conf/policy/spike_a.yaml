# Spike-A actor (population-coded SNN, paper sec. "Spiking Neural Network for Action Policy"); `spikevla train-policy policy=spike_a`.
name: spike_a
class_name: spikevla_cli.models.spike_a:SpikeAModel
actor_dims: [128, 128]          # paper baseline actor (tab:action_ablation_A, marked *)
critic_dims: [512, 256, 128]    # paper baseline critic (tab:action_ablation_C); ANN, elu
critic_activation: elu
timesteps: 3                    # T (tab:action_ablation_T baseline)
pop_dim: 5                      # P encoder neurons per observation dim (tab:action_ablation_P baseline)
kernel: laplacian               # laplacian|gaussian|triangular|imq (tab:table6; Laplacian best)
decoder_pop_dim: 10             # output neurons per action dim (PopSAN de_pop_dim 10)
neuron: clif                    # if|lif|clif; clif = PopSAN current-based LIF
mean_range: [-3.0, 3.0]         # mu spread over +-3 std of the normalised obs (PopSAN mean_range)
sigma_init: 1.0                 # initial sigma in units of the centre spacing (1.5 for P=5)
readout: membrane               # membrane: mean membrane of non-spiking output neurons (the paper's decoder
                                # equation; charged as MACs); rate: spike counts (the paper's text, PopSAN)
head: linear                    # linear: a = W_d x + b_d (paper); tanh: head_scale * tanh(.) (PopSAN's output_activation)
head_scale: 3.0                 # tanh head range = env.action_clip
decoder_init: 1.0               # decoder weights U(+-decoder_init/sqrt(Q)); 1 = PyTorch default
encoder:                        # deterministic soft-reset IF encoder (PopSAN ENCODER_REGULAR_VTH = 1 - eps)
  lam: auto                     # input scale; auto = theta*(T+1)/T: counts 0..T all reachable, evenly spaced in A
                                # (lam 1 with A <= 1 never reaches T spikes: 3 usable levels at T=3, not 4)
  theta: 1.0
  eps: 0.001
neuron_cfg:                     # PopSAN constants: NEURON_VTH 0.5, CDECAY 1/2, VDECAY 3/4, pseudo-grad window 0.5
  threshold: 0.5
  c_decay: 0.5
  v_decay: 0.75
  surrogate: rect
  width: 0.5
init_std: 1.0                   # initial Gaussian action std (rsl_rl default, mujoco_playground init_noise_std)
learning_rate: 1.0e-3           # PPO lr (train.algorithm.learning_rate), fixed schedule; 3e-4 (the ANN's) regressed
                                # 1.5x worse onto ANN actions in 200 Adam steps (scripts/diag_spike_a.py, docs/policy.md)
