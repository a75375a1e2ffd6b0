# @package _global_
# Reproduce VLN-CE's nDTW approximation (NDTW.FDTW: True): `spikevla eval embedded experiment=vln_vlnce_fastdtw`.
metrics:
  dtw: fastdtw
