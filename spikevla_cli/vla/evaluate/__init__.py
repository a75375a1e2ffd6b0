"""A trained VLA measured: the closed-loop agent, its per-module energy meter, paired tests and prompt comparisons."""
