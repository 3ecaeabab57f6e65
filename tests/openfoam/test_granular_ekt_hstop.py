"""h_stop of granularEKT against ektfoam.non_local.hstop_linear, bracketed by runs.

At two angles (25 and 22 deg; e_n 0.7, mu_p 0.5, Johnson-Jackson base phi' 1, e_w 0.7) a layer
0.9 h_stop deep, started from rest with Theta = 1e-4 m2/s2, decelerates to the creep of the Theta
floor (nu_eff = K d p/(rho ThetaMin^1/2): mean velocity below 1 % of the flowing layer's), and a
layer 1.1 h_stop deep reaches a steady flowing state: the model's h_stop lies within 10 % of the
closed form. Cells: at least 5 per grain diameter (16 cells at 25 deg showed the 22 deg layer
(2.5 per d) flowing at 0.9 h_stop; 32 cells stop it).
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent / "cases"))
import nonlocal_helpers as nh  # noqa: E402

from ektfoam import non_local as nl  # noqa: E402

GRAINS = nl.Grains(0.7, 0.5, 1e-3, 2500.0)
BASE = nl.JohnsonJackson(1.0, 0.7)


def _run(tmp: Path, theta: float, h: float, end: float):
    ny = max(16, int(np.ceil(5 * h / GRAINS.d / 8.0)) * 8)
    c = nh.make_case(tmp / f"h{h:.6f}", theta=theta, h=h, ny=ny, end_time=end, write_interval=end)
    text = (c / "system" / "controlDict").read_text()
    i = text.index("    steadyState")
    (c / "system" / "controlDict").write_text(text[:i] + "}\n")  # no early stop: the full history
    nh.run(["pimpleFoam"], c)
    return nh.mean_velocity(c)


@pytest.mark.parametrize("theta, end", [(25.0, 3.0), (22.0, 6.0)])
def test_hstop_bracketed_by_runs(openfoam, tmp_path, theta, end, record_property):
    hs = nl.hstop_linear(GRAINS, theta, BASE).h_stop
    t_thin, u_thin = _run(tmp_path, theta, 0.9 * hs, end)
    t_thick, u_thick = _run(tmp_path, theta, 1.1 * hs, end)
    ref = nl.incline(GRAINS, theta, 1.1 * hs, BASE, density="constant", rho=1400.0).u_mean
    record_property("u_mean", {"thin": u_thin[-1], "thick": u_thick[-1], "python_1.1": ref})
    print(f"theta {theta}: h_stop {hs / GRAINS.d:.3f} d; u_mean 0.9 h_stop {u_thin[-1]:.3e}, "
          f"1.1 h_stop {u_thick[-1]:.3e} m/s (Python at 1.1 h_stop {ref:.3e})")
    # thin: it decelerates to the creep of the Theta floor
    assert u_thin[-1] < 0.01 * u_thick[-1]
    assert u_thin[-1] < 0.05 * u_thin.max()
    # thick: flowing and steady over the last 20 % of the run
    k = int(0.8 * u_thick.size)
    assert u_thick[-1] > 0.3 * ref
    assert abs(u_thick[-1] - u_thick[k]) < 1e-3 * u_thick[-1]
