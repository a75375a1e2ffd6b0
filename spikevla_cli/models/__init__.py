"""Models built by the stages: vision towers (``vision.py``, Spike-V's ANN side) and policies (``spike_a.py``)."""
