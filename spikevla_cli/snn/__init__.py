"""spikevla_cli.snn"""
