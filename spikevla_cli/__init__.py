"""spikevla: an experiment pipeline for spiking vision-language-action models (SpikeVLA).

Stages (``spikevla --help``): ``convert`` (Spike-V), ``train-policy`` (Spike-A), ``eval <benchmark>``.
"""

__version__ = "0.1.0"
