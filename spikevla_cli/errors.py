"""The one exception type that reaches a user as a one-line message instead of a traceback."""


class SpikevlaError(Exception):
    """A user-facing error: bad config value, missing file, unreachable server.

    The message must name the key, file or value at fault, e.g. ``"snn.percentile=120: must lie in (0, 100]"``.
    The CLI prints ``spikevla <stage>: error: <message>`` on one line and exits with status 2.
    """
