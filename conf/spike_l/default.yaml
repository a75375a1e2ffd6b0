# Spike-L (the spiking LLM of the VLA) settings, keys spike_l.*: `spikevla convert target=vla` / `agent.spiking=true` (docs/spike_l.md).
timesteps: 16                 # T fine spiking steps of a salient channel (tab:vlt sweeps 8 and 16)
merge_window: 8               # L fine steps per multi-level spike s in {0..L}; T' = T/L = 2 merged steps (must divide T)
salient_fraction: 0.1         # channels per modality with T' steps, the rest one step (SpikeLLM W4A4: 10 %)
allocation: across            # across | within | shared: salient budget over (modality, channel) pairs jointly / per modality / modality-blind
alpha: 1.0                    # leak; 1 = no leak (with beta = 1: SpikeLLM's soft-reset IF, the closed form runs)
beta: 1.0                     # after-spike hyperpolarisation, in units of the token's threshold V_th
weight_bits: 4                # weights of every spiking Linear (null: keep floating point)
weight_group_size: 128        # input channels per weight scale/minimum (lowered to a divisor, as optimum-quanto does)
second_order: on              # on: GPTQ/OBS compensation with the calibration Hessian; off: round to nearest
salient_weight_fraction: 0.0  # weights kept unquantised by OBS cost w^2/[H^-1]_jj (PB-LLM style split); 0 = none
damp: 0.01                    # GPTQ damping: 1 % of mean(diag H) (GPTQ reference value)
