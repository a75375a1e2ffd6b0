"""``python -m spikevla_cli`` is the same as the ``spikevla`` command."""

from spikevla_cli.cli import main

if __name__ == "__main__":
    main()
