# VLN-CE metrics (`spikevla eval ... metrics.dtw=exact|fastdtw`); definitions in docs/vln.md.
dtw: exact               # exact DP; fastdtw = VLN-CE's NDTW.FDTW (approximate, over-estimates DTW)
success_distance: 3.0    # m, VLN-CE SUCCESS_DISTANCE (SR, OS, SPL, SDTW)
dtw_threshold: 3.0       # m, nDTW d_th (Ilharco et al. 2019)
