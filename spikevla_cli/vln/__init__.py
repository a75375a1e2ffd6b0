"""spikevla_cli.vln"""
