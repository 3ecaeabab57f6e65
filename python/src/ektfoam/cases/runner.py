"""Run OpenFOAM applications on a case, with the log kept in the case.

The OpenFOAM environment (``. bin/ektfoam-env``) must be active in the calling process.
"""

from __future__ import annotations

import os
import shutil
import subprocess
from collections.abc import Sequence
from pathlib import Path


class CaseError(RuntimeError):
    """An OpenFOAM application failed; the message carries the end of its log."""


#: (text in a failed log, what the user should do): the known causes, said in the user's terms
LOG_HINTS: tuple[tuple[str, str], ...] = (
    (
        "Unknown viscosityModel type granularMuI",
        'the case does not load the model: add libs ("libektRheology.so"); to system/controlDict '
        "(and build it with ./Allwmake; . bin/ektfoam-env puts it on LD_LIBRARY_PATH)",
    ),
    (
        "Unknown viscosityModel granularMuI",
        'the case does not load the model: add libs ("libektRheology.so"); to system/controlDict',
    ),
    ("non-finite values (NaN or Inf)", "a field holds NaN or Inf (see the log for the field and time)"),
)


def diagnose(log_text: str) -> str | None:
    """The first line of the FOAM error in a log, with the hint of a known cause, or None."""
    for text, hint in LOG_HINTS:
        if text in log_text:
            return f"{text}: {hint}"
    lines = log_text.splitlines()
    for k, line in enumerate(lines):
        if "FOAM FATAL" in line:
            rest = [ln.strip() for ln in lines[k + 1 : k + 6] if ln.strip()]
            return " ".join(rest[:2]) if rest else None
    return None


def openfoam_available(application: str = "pimpleFoam") -> bool:
    """True when an OpenFOAM environment is active and ``application`` is on PATH."""
    return bool(os.environ.get("WM_PROJECT_DIR")) and shutil.which(application) is not None


def run_application(
    application: str,
    case: str | os.PathLike[str],
    args: Sequence[str] = (),
    *,
    log: str | None = None,
    nprocs: int = 1,
    check: bool = True,
    timeout: float | None = None,
) -> subprocess.CompletedProcess[str]:
    """Run ``application -case CASE args`` and write its output to ``CASE/log.<application>``.

    Parameters
    ----------
    application : str
        OpenFOAM executable (``blockMesh``, ``pimpleFoam``, ...).
    case : path
        The case folder.
    args : sequence of str
        Extra command-line arguments.
    log : str, optional
        Log file name inside the case (default ``log.<application>``).
    nprocs : int
        With ``nprocs > 1`` the application runs as ``mpirun -np N application -parallel``.
    check : bool
        Raise :class:`CaseError` (with the last lines of the log) on a non-zero exit.
    timeout : float, optional
        Seconds before the run is killed.
    """
    case = Path(case)
    cmd = [application, "-case", str(case), *args]
    if nprocs > 1:
        cmd = ["mpirun", "-np", str(nprocs), *cmd, "-parallel"]
    logfile = case / (log or f"log.{application}")
    with open(logfile, "w") as out:
        proc = subprocess.run(cmd, stdout=out, stderr=subprocess.STDOUT, text=True, timeout=timeout)
    if check and proc.returncode != 0:
        text = logfile.read_text(errors="replace")
        tail = "\n".join(text.splitlines()[-25:])
        why = diagnose(text)
        head = f"{' '.join(cmd)} failed (exit {proc.returncode})" + (f": {why}" if why else "")
        raise CaseError(f"{head} (log: {logfile}); end of the log:\n{tail}")
    return proc
