"""Set up and read granularEKT column cases from tutorials/nonLocal/inclinedPlane (tests only)."""
from __future__ import annotations

import math
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[3]
TUTORIAL = REPO / "tutorials" / "nonLocal" / "inclinedPlane"


def _sub(path: Path, pattern: str, repl: str, count: int = 1) -> None:
    text = path.read_text()
    new, n = re.subn(pattern, repl, text, count=count, flags=re.M)
    assert n, f"{path}: no match for {pattern!r}"
    path.write_text(new)


def write_slope(case: Path, theta: float, h: float, ny: int, g: float = 9.81, gravity: bool = True) -> None:
    """constant/slope as the tutorial's Allrun writes it (Su zero without gravity)."""
    r = math.radians(theta)
    k = ny // 2
    yc = (k + 0.5) * h / ny
    su = (g * math.sin(r), -g * math.cos(r)) if gravity else (0.0, 0.0)
    pref = g * math.cos(r) * (h - yc) if gravity else 1.0
    (case / "constant" / "slope").write_text(
        f"theta {theta:.10g};\ng {g:.10g};\nSu ({su[0]:.10g} {su[1]:.10g} 0);\n"
        f"pRefPoint ({h / 2:.10g} {yc:.10g} {h / 2:.10g});\npRefValue {pref:.10g};\n")


def make_case(dst: Path, theta: float = 25.0, h: float = 0.02, ny: int = 64, end_time: float | None = None,
              write_interval: float | None = None, gravity: bool = True) -> Path:
    """A copy of the tutorial with depth h [m], ny cells, angle theta [deg]; mesh built."""
    if dst.exists():
        shutil.rmtree(dst)
    shutil.copytree(TUTORIAL, dst, ignore=shutil.ignore_patterns("log.*", "validation", "[1-9]*", "processor*"))
    bm = dst / "system" / "blockMeshDict"
    _sub(bm, r"^h\s+\S+;", f"h       {h!r};")
    _sub(bm, r"^ny\s+\S+;", f"ny      {ny};")
    write_slope(dst, theta, h, ny, gravity=gravity)
    cd = dst / "system" / "controlDict"
    if end_time is not None:
        _sub(cd, r"^endTime\s+\S+;", f"endTime         {end_time!r};")
    if write_interval is not None:
        _sub(cd, r"^writeInterval\s+\S+;", f"writeInterval   {write_interval!r};")
    if (dst / "0").exists():
        shutil.rmtree(dst / "0")
    shutil.copytree(dst / "0.orig", dst / "0")
    run(["blockMesh"], dst)
    run(["postProcess", "-func", "writeCellCentres", "-time", "0"], dst)
    return dst


def run(args: list[str], case: Path, timeout: float = 1800, check: bool = True, log: str | None = None):
    import os

    env = dict(os.environ)
    env.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
    env.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    env.setdefault("OMPI_MCA_rmaps_base_oversubscribe", "1")
    env["PWD"] = str(case)
    proc = subprocess.run(args, cwd=case, capture_output=True, text=True, timeout=timeout, check=False, env=env)
    name = log or args[0]
    (case / f"log.{name}").write_text(proc.stdout + proc.stderr)
    if check:
        assert proc.returncode == 0, f"{' '.join(args)} failed in {case}:\n{(proc.stdout + proc.stderr)[-3000:]}"
    return proc


def set_entry(path: Path, key: str, value: str) -> None:
    """Replace the first `key value;` line (at any indentation)."""
    _sub(path, rf"^(\s*){re.escape(key)}\s+[^;]*;", rf"\g<1>{key} {value};")


def times(case: Path) -> list[str]:
    out = []
    for p in case.iterdir():
        try:
            if p.is_dir() and float(p.name) > 0:
                out.append(p.name)
        except ValueError:
            pass
    return sorted(out, key=float)


def internal(case: Path, time: str, name: str) -> np.ndarray:
    from foamlib import FoamFieldFile

    return np.asarray(FoamFieldFile(case / time / name).internal_field, float)


def patch(case: Path, time: str, name: str, patch_name: str) -> np.ndarray:
    from foamlib import FoamFieldFile

    v = FoamFieldFile(case / time / name).boundary_field[patch_name]["value"]
    return np.atleast_1d(np.asarray(v, float))


def mean_velocity(case: Path, log: str = "log.pimpleFoam") -> tuple[np.ndarray, np.ndarray]:
    t, u = [], []
    time = None
    for line in (case / log).read_text().splitlines():
        if line.startswith("Time = "):
            time = float(line.split()[2])
        m = re.match(r"^\s*volAverage\(\S*\) of U = \((\S+) ", line)
        if m and time is not None:
            t.append(time)
            u.append(float(m.group(1)))
    return np.asarray(t), np.asarray(u)
