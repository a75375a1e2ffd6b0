"""Hydra configs, shipped inside the package as ``spikevla_cli.conf`` (pkg://spikevla_cli.conf)."""
