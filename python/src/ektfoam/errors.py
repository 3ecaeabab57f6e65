"""Exception types shared by the sub-commands (a leaf module: it imports nothing of ektfoam)."""

from __future__ import annotations

__all__ = ["CommandError"]


class CommandError(Exception):
    """Bad input to a sub-command: printed as one line, exit code 2."""
