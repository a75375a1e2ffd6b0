"""habitat-lab 0.3 backend: import shim, the Env adapter and the habitat-lab extensions (measures, sensors, EmbeddedSim-v0)."""
