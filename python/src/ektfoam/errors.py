"""Exception types shared by the sub-commands (a leaf module: it imports nothing of ektfoam)."""

from __future__ import annotations

__all__ = ["CommandError", "InputError"]


class CommandError(Exception):
    """Bad input to a sub-command: printed as one line, exit code 2."""


class InputError(ValueError):
    """A bad argument to a public function: the message names the argument, its value and what is legal.

    Raised by the checks of :mod:`ektfoam.checks` (the one place the rule is written). A
    ``ValueError``, so ``except ValueError`` keeps working and the ``ektfoam`` command prints it
    as one line with exit code 2.
    """
