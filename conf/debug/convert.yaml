# @package _global_
# Tiny CPU preset of `spikevla convert debug=convert`: the shared debug settings + a seconds-long conversion.
defaults:
  - default
  - /experiment/convert_smoke@_here_
