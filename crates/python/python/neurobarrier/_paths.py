"""`fspath(value, name)`: ``os.fspath`` whose error names the argument."""

from __future__ import annotations

import os
from typing import Any


def fspath(value: Any, name: str) -> str:
    """``os.fspath(value)``; a value that is not a path raises ``TypeError``
    naming the argument ``name``, with the original error as the cause."""
    try:
        p = os.fspath(value)
    except Exception as e:  # noqa: BLE001 - __fspath__ may raise anything
        raise TypeError(f"{name}: expected a path (str or os.PathLike), got {type(value).__name__} ({e})") from e
    return p if isinstance(p, str) else os.fsdecode(p)
