# @package _global_
# tab:ann2sn at full scale: `spikevla convert experiment=paper_ann2sn data.root=/data/imagenet/val` (GPU; SigLIP2 so400m).
# The convert_paper settings (fp32 SigLIP2, 1,024 disjoint ImageNet calibration images) plus the report's table tag.
defaults:
  - /experiment/convert_paper@_here_

tracking:
  tags:
    table: ann2sn        # `spikevla report` prefers the run tagged table=ann2sn for tab:ann2sn
