# Energy cost preset of the SpikeVLA paper (appendix "Theoretical Energy Consumption Evaluation"); `energy=paper`.
# 45 nm CMOS, Horowitz ISSCC 2014 via Yin et al. 2021: E_MAC = 4.6 pJ (32-bit float MAC), E_AC = 0.9 pJ (32-bit float add).
# ACE (PokeBNN) = sum n_ij * i * j: the paper's tables imply 128 per MAC and 16 per AC
# (NaVILA 141.25 J <-> 3930.21e12 ACE; Spike-A T=5 0.31 uJ <-> 5.53e6 ACE), i.e. 16x8-bit MACs and 16-bit x 1-bit ACs.
name: paper
e_mac_pj: 4.6
e_ac_pj: 0.9
mac_bits: [16, 8]
ac_bits: [16, 1]
