"""Run, clone and read OpenFOAM cases (the solver side of the validations)."""

from .runner import CaseError, openfoam_available, run_application

__all__ = ["CaseError", "openfoam_available", "run_application"]
