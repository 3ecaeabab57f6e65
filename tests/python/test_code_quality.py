"""The package's static checks, run with the test suite so CI (``./Alltest``) enforces them.

Configuration: ``python/pyproject.toml`` (``[tool.ruff]``, ``[tool.mypy]``, ``[tool.importlinter]``);
the layers the import contract keeps are described in ``docs/architecture.md``. The tools come
with the package's ``test`` extra.
"""
from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

PYTHON_DIR = Path(__file__).resolve().parents[2] / "python"


def _tool(name: str) -> str:
    exe = Path(sys.executable).parent / name
    found = str(exe) if exe.is_file() else shutil.which(name)
    if found is None:
        pytest.fail(f"{name} is not installed: it comes with the test extra (pip install -e 'python[test]')")
    return found


def _run(*cmd: str) -> None:
    proc = subprocess.run(cmd, cwd=PYTHON_DIR, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, f"{' '.join(cmd)} failed:\n{proc.stdout[-6000:]}\n{proc.stderr[-3000:]}"


def test_ruff_lint():
    _run(_tool("ruff"), "check", "--no-cache", ".")


def test_ruff_format():
    _run(_tool("ruff"), "format", "--check", "--no-cache", "src")


def test_mypy():
    _run(_tool("mypy"), "--no-incremental")


def test_import_layers():
    """No import cycles between layers and no upward import (import-linter ``layers`` contract)."""
    _run(_tool("lint-imports"), "--no-cache")
