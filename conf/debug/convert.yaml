# @package _global_
# Tiny CPU preset of `spikevla convert debug=convert`: the shared debug settings + a seconds-long conversion.
# It also puts a full-scale preset back on the embedded tower and photos (`experiment=paper_ann2sn debug=convert`).
defaults:
  - default
  - /experiment/convert_smoke@_here_
  - override /model: tiny_siglip
  - override /data: embedded
