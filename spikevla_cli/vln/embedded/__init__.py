"""The embedded benchmark: procedural houses, exact geometry, instructions, discrete and legged simulators."""
