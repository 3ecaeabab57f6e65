"""``ektfoam hstop``: stopping height of non-local EKT per angle."""

from ..commands import add_hstop_arguments as add_arguments
from ..commands import run_hstop as run

__all__ = ["add_arguments", "run"]
