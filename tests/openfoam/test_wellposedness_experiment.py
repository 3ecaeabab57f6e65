"""The wellPosedness tutorial through its Allrun, raw EKT and with lowIRegularisation BarkerGray.

A short, coarse version of the study of docs/wellposedness-experiment.md: 64 cells across
the depth but cells 4 times longer than high (64 x 64 cells; the growing wave is 10 times
longer along the slope than across), 25 ms. What is asserted does not come from the code
under test:

- the base flow stays the Bagnold flow of each curve: the solver's depth-averaged velocity
  against 0.6 u_surface with I_theta solved here from mu(I) = tan(theta) (the regularised
  run thus checks the C++ Barker-Gray branch against the Python one at I = 0.0334);
- continuity: no mean normal velocity in any row of the final field (to 1 % of its RMS);
- raw EKT (C = 0.125 > 0 at I_theta = 0.0196): the perturbation grows, and the wave that
  grows has the orientation of the fastest short wave of the linearised equations
  (s = sin 2 phi = 0.202; the growth factor is checked against an independent eigenvalue
  computation in tests/python/studies/test_wellposedness_experiment_analysis.py); it is the longest wave along
  the slope the domain holds (p = 1);
  the wavelength, in cells, is the one a second-order scheme lets grow fastest (an estimate);
- Barker-Gray branch (C < 0): the same perturbation decays.
"""
from __future__ import annotations

import json
import math
import subprocess
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import brentq

from ektfoam import EKT
from ektfoam.wellposedness import regularisation
from ektfoam.cases.clone import clone_case, set_entries

TUTORIAL = Path(__file__).resolve().parents[2] / "tutorials" / "wellPosedness"
THETA = 21.28


def run(dst: Path, regularised: bool) -> dict:
    case = clone_case(TUTORIAL, dst)
    # edit values in place (keeps the file's comments): ny, aspect ratio, end time
    text = (case / "constant" / "experiment").read_text()
    for key, old, new in (("ny", "32", "64"), ("aspectRatio", "1", "4"), ("endTime", "0.05", "0.025")):
        line = f"{key:<16}{old};"
        assert line in text, line
        text = text.replace(line, f"{key:<16}{new};")
    (case / "constant" / "experiment").write_text(text)
    if regularised:
        set_entries(case / "constant" / "transportProperties",
                    {"granularMuICoeffs/lowIRegularisation": "BarkerGray"})
    proc = subprocess.run(["./Allrun"], cwd=case, capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    out = json.loads((case / "wellPosedness" / "summary.json").read_text())
    out["history"] = np.loadtxt(case / "wellPosedness" / "history.csv", delimiter=",", skiprows=1)
    out["fields"] = dict(np.load(case / "wellPosedness" / "fields.npz"))
    return out


@pytest.fixture(scope="module")
def runs(openfoam, tmp_path_factory) -> dict[str, dict]:
    root = tmp_path_factory.mktemp("wellPosedness")
    return {"raw": run(root / "raw", False), "BarkerGray": run(root / "bg", True)}


def I_theta(curve) -> float:
    t = math.tan(math.radians(THETA))
    return math.exp(brentq(lambda s: float(curve.mu(math.exp(s))) - t, math.log(1e-6), math.log(0.5),
                           xtol=1e-14))


@pytest.mark.parametrize("which", ["raw", "BarkerGray"])
def test_finite_and_still_the_bagnold_flow(runs, which):
    r = runs[which]
    ekt = EKT(0.7, 0.5)
    I = I_theta(regularisation(ekt) if which == "BarkerGray" else ekt)
    assert r["I_theta"] == pytest.approx(I, rel=1e-8)
    assert (r["C"] > 0) == (which == "raw")
    assert r["finite"] and np.all(np.isfinite(r["history"]))
    # u_mean column: <u> / (0.6 u_surface(I)), u_surface by hand
    u_s = 2 / 3 * I * math.sqrt(0.56 * 9.81 * math.cos(math.radians(THETA))) * 0.02 ** 1.5 / 1e-3
    assert r["u_surface"] == pytest.approx(u_s, rel=1e-12)
    assert np.max(np.abs(r["history"][:, 2] - 1.0)) < 2e-3
    # continuity: the face fluxes of every row sum to zero; the cell-centre v carries the
    # pressure-flux correction, so its row means are small, not zero (no odd-even lid mode)
    v = r["fields"]["v"]
    assert np.max(np.abs(v.mean(axis=1))) < 1e-2 * np.sqrt(np.mean(v * v))


def test_raw_curve_perturbation_grows_along_the_fastest_short_wave(runs):
    r = runs["raw"]
    a = r["history"][:, 1]
    assert r["measured_rate"] > 20.0                         # 1/s, clean exponential
    assert r["fit_residual"] < 0.05
    assert a[-1] > 2.0 * a.min()
    m = r["mode"]
    assert m["p"] == 1 and m["energy_fraction"] > 0.9
    # s of the fastest short wave at I_theta = 0.0196, mu = tan(theta): 0.202
    assert m["s"] == pytest.approx(r["s_max"], abs=0.04)
    assert r["s_max"] == pytest.approx(0.202, abs=0.002)
    # the scheme lets grow only waves longer than ~25 cells (second_order_estimate: 24.4)
    est = r["second_order_estimate"]["cells_per_wavelength"]
    assert abs(m["wavelength_cells"] / est - 1.0) < 0.35


def test_regularised_curve_perturbation_decays(runs):
    r = runs["BarkerGray"]
    a = r["history"][:, 1]
    assert r["measured_rate"] < 0.0
    assert a[-1] < 0.5 * a[0]
    assert runs["raw"]["measured_rate"] - r["measured_rate"] > 20.0
