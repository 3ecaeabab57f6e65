"""``ektfoam nonlocal-incline``: steady non-local EKT layer on an incline -> profile.json + PNG."""

from ..commands import add_incline_arguments as add_arguments
from ..commands import run_incline as run

__all__ = ["add_arguments", "run"]
