#!/usr/bin/env python3
"""The inclined column of tutorials/inclinedPlane/pimpleFoam as a 1D implicit solve with a
lagged viscosity, without OpenFOAM: is the explicit viscosity lag what limits the time step?

Only the along-slope velocity u(y) is solved, implicitly (backward Euler, the same face
viscosity, cell gradient and walls as OpenFOAM's Gauss linear: noSlip base at half a cell,
stress-free surface), with the viscosity of the previous step,
``nu = min(max(mu(I) p/(rho gammaDot), nuMin), nuMax)`` (the tutorial's cap regularisation,
EKT mu(I) of e_n 0.7, mu_p 0.5 from ``ektfoam.EKT``), the hydrostatic pressure and the
tutorial's pMin 1 Pa. There is no pressure equation and no normal velocity. If the run is
stable and smooth at steps where pimpleFoam blew up, the lag is not the cause; its surface
velocity after ``--end`` seconds is the reference for pimpleFoam's transient at that step
(docs/non-local.md, "Robustness").

    . bin/ektfoam-env && python benchmarks/lagged_viscosity_1d.py [--cells 64 256] [--dt 1e-3 8e-3]
"""
from __future__ import annotations

import argparse
import math
import sys

import numpy as np


def mu_of_I(e_n: float, mu_p: float):
    """mu(I) of the seed theory on a log grid, interpolated in ln I (clamped at both ends)."""
    from ektfoam import EKT

    m = EKT(e_n=e_n, mu_p=mu_p)
    lnI = np.linspace(math.log(1e-9), math.log(10.0), 2000)
    mus = np.array([m.mu(math.exp(x)) for x in lnI])
    return lambda I: np.interp(np.log(np.maximum(I, 1e-300)), lnI, mus)


def run(n: int, dt: float, end: float, mu, *, h: float = 0.02, theta: float = 25.0, d: float = 1e-3,
        rho_p: float = 2500.0, rho: float = 1400.0, p_min: float = 1.0, nu_max: float = 1e-2,
        nu_min: float = 1e-7) -> tuple[float, np.ndarray]:
    """March from rest to ``end``; return (time reached, u). Stops early on a non-finite u."""
    from scipy.linalg import solve_banded

    dy = h / n
    y = (np.arange(n) + 0.5) * dy
    g = 9.81
    gs, gc = g * math.sin(math.radians(theta)), g * math.cos(math.radians(theta))
    p_pa = np.maximum(rho * gc * (h - y), p_min)
    u = np.zeros(n)
    nu = np.full(n, nu_max)
    steps = round(end / dt)
    for s in range(steps):
        nuf = np.empty(n + 1)
        nuf[1:-1] = 0.5 * (nu[:-1] + nu[1:])
        nuf[0], nuf[-1] = nu[0], 0.0            # noSlip base; stress-free surface
        lower = -nuf[1:-1] / dy**2              # a_{i,i-1}
        upper = -nuf[1:-1] / dy**2              # a_{i,i+1}
        diag = 1 / dt + (nuf[:-1] + nuf[1:]) / dy**2
        diag[0] += nuf[0] / dy**2               # the base face at dy/2: 2 nu/dy^2 in all
        ab = np.zeros((3, n))
        ab[0, 1:], ab[1], ab[2, :-1] = upper, diag, lower
        u = solve_banded((1, 1), ab, u / dt + gs)
        if not np.all(np.isfinite(u)):
            return s * dt, u
        uf = np.empty(n + 1)
        uf[1:-1] = 0.5 * (u[:-1] + u[1:])
        uf[0], uf[-1] = 0.0, u[-1]
        gd = np.abs(np.diff(uf)) / dy           # Gauss linear cell gradient
        I = gd * d / np.sqrt(p_pa / rho_p)
        tau = mu(I) * p_pa / rho
        with np.errstate(divide="ignore"):
            nu = np.clip(np.where(gd > 0, tau / np.maximum(gd, 1e-300), nu_max), nu_min, nu_max)
    return steps * dt, u


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--cells", type=int, nargs="+", default=[64, 128, 256])
    ap.add_argument("--dt", type=float, nargs="+", default=[2.5e-4, 1e-3, 2e-3, 4e-3, 8e-3])
    ap.add_argument("--end", type=float, default=1.0, help="simulated time from rest [s]")
    args = ap.parse_args(argv)
    mu = mu_of_I(0.7, 0.5)
    rough_head = "max|d2u|/max|du|"
    print(f"{'cells':>5} {'dt [s]':>8} {'nuMax dt/dy2':>12} {'t reached':>9} {'u(h) [m/s]':>10} {rough_head:>16}")
    for n in args.cells:
        for dt in args.dt:
            t, u = run(n, dt, args.end, mu)
            rough = float(np.abs(np.diff(u, 2)).max() / np.abs(np.diff(u)).max())
            print(f"{n:5d} {dt:8.3g} {1e-2 * dt / (0.02 / n) ** 2:12.3g} {t:9.3f} {u[-1]:10.4f} {rough:16.3f}",
                  flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
