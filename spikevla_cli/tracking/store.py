"""Safe first use of a sqlite MLflow store by several processes at once (a sweep, two stages started together).

MLflow creates a new sqlite store's schema (alembic migrations) on first connection, without a lock; two
processes doing it at once crash with ``table ... already exists`` and can leave a half-migrated file that every
later command fails on. :func:`store_lock` serialises that first connection with an advisory file lock
(``<db>.lock`` beside the database, ``fcntl.flock``: released by the kernel even after kill -9).
"""

from __future__ import annotations

import contextlib
import os
from collections.abc import Iterator
from pathlib import Path

try:
    import fcntl
except ImportError:  # not POSIX: no lock (sqlite stores there are used by one process at a time)
    fcntl = None  # type: ignore[assignment]


def sqlite_path(uri: str) -> Path | None:
    """The database file of a ``sqlite:///`` URI, else None."""
    return Path(uri[len("sqlite:///") :]) if uri.startswith("sqlite:///") else None


@contextlib.contextmanager
def store_lock(uri: str) -> Iterator[None]:
    """Hold an exclusive lock on a sqlite store while its schema may be created; no-op for other stores."""
    db = sqlite_path(uri)
    if db is None or fcntl is None:
        yield
        return
    fd = os.open(db.with_name(db.name + ".lock"), os.O_RDWR | os.O_CREAT, 0o666)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX)
        yield
    finally:
        os.close(fd)  # closing the descriptor releases the lock
