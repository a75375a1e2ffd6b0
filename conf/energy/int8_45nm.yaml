# Energy cost preset for an 8-bit integer datapath at 45 nm (Horowitz ISSCC 2014): `energy=int8_45nm`.
# int8 multiply 0.2 pJ + int32 add 0.1 pJ per MAC; a spike-driven accumulate is one int32 add (0.1 pJ).
name: int8_45nm
e_mac_pj: 0.3
e_ac_pj: 0.1
mac_bits: [8, 8]
ac_bits: [8, 1]
