"""Steady fully developed granular flow in a rectangular channel: a finite-volume reference.

A granular bed of depth ``H`` between two sidewalls a gap ``W`` apart, tilted at ``theta``,
flows along the slope (``x``) with a velocity ``u(y, z)`` that does not depend on ``x``
(``y`` across the gap, ``z`` from the base). Unidirectional flow of an incompressible
material whose viscosity depends on the strain rate and the pressure is an exact solution
of the 3D equations: the strain-rate tensor has only the ``xy`` and ``xz`` components, the
pressure is hydrostatic, ``p = rho g cos(theta) (H - z)``, and the along-slope momentum
balance is the scalar problem

.. math::

    \\partial_y (\\nu\\, \\partial_y u) + \\partial_z (\\nu\\, \\partial_z u) = -g \\sin\\theta,
    \\qquad \\nu = \\frac{\\mu(I)\\, p}{\\rho\\, \\dot\\gamma},\\quad
    \\dot\\gamma = |\\nabla u|,\\quad I = \\frac{\\dot\\gamma\\, d}{\\sqrt{p/\\rho_p}},

with ``u = 0`` on the sidewalls and the base (no slip) and ``du/dz = 0`` at the free surface.
``nu`` is regularised as the case's ``cap`` regularisation does: ``p`` floored at ``pMin``
before forming ``I``, ``nu`` clipped to ``[nuMin, nuMax]`` (``granularMuI``,
docs/configuration.md).

The discretisation is cell-centred on a uniform ``ny x nz`` grid, with the viscosity
evaluated **on the faces** from the face strain rate (normal difference and the average of
the two cells' central tangential differences), so that the stress a face carries is
``mu(I_f) p_f`` wherever the material flows. This differs from OpenFOAM's, where ``nu`` is
computed in the cells and interpolated to the faces: the two converge to the same solution,
at different rates (docs/sidewallChute.md). The solution is symmetric about mid-gap, so
the half ``0 < y < W/2`` is solved (zero flux through the centre plane) and mirrored. The
nonlinear system is solved by Picard iterations on the face viscosities (each a sparse
direct solve), until the velocity changes by less than ``tol`` of its maximum in an
iteration (Newton-Krylov was tried: it stalls at the kinks of the cap).

The integral momentum balance holds on the discrete solution to the solver tolerance:
``g sin(theta) W H = F_base + F_sidewalls`` (per unit length of channel), see
:func:`wall_forces`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .bagnold import G, MuILaw

__all__ = ["Regularisation", "CrossSection", "solve_cross_section", "wall_forces"]


@dataclass(frozen=True)
class Regularisation:
    """The case's ``cap`` regularisation and pressure floor (``granularMuICoeffs``)."""

    nuMax: float  #: viscosity cap [m2/s]
    nuMin: float  #: viscosity floor [m2/s]
    pMin: float  #: pressure floor before forming I [Pa]


@dataclass
class CrossSection:
    """A solution on the cross-section: ``u[k, j]`` at ``(y[j], z[k])``."""

    y: NDArray[np.float64]  #: cell-centre positions across the gap [m]
    z: NDArray[np.float64]  #: cell-centre heights above the base [m]
    u: NDArray[np.float64]  #: along-slope velocity, shape (nz, ny) [m/s]
    W: float  #: gap [m]
    H: float  #: depth [m]
    theta: float  #: slope [deg]
    g: float  #: gravity [m/s2]
    residual: float  #: max |momentum residual| / (g sin(theta) cell volume) at the end
    iterations: int  #: Picard iterations
    tau_side: NDArray[np.float64]  #: kinematic shear stress on the wall y = 0 per cell row [m2/s2]
    tau_base: NDArray[np.float64]  #: kinematic shear stress on the base per cell column [m2/s2]


def _check(name: str, value: float, lower: float = 0.0) -> float:
    v = float(value)
    if not (math.isfinite(v) and v > lower):
        raise ValueError(f"{name} = {value!r}: must be finite and > {lower:g}")
    return v


class _Problem:
    """The discrete operator on a uniform grid (internal)."""

    def __init__(
        self,
        law: MuILaw,
        theta_deg: float,
        W: float,
        H: float,
        d: float,
        rho_p: float,
        rho: float,
        ny: int,
        nz: int,
        reg: Regularisation,
        g: float,
    ) -> None:
        self.law, self.W, self.H, self.d, self.rho_p, self.rho = law, W, H, d, rho_p, rho
        self.ny, self.nz, self.reg = ny, nz, reg  # ny: cells of the half 0 < y < W/2
        self.dy, self.dz = W / (2 * ny), H / nz
        r = math.radians(theta_deg)
        self.gs, self.gc = g * math.sin(r), g * math.cos(r)
        zc = (np.arange(nz) + 0.5) * self.dz
        zf = np.arange(nz + 1) * self.dz
        self.p_yface = (self.gc * (H - zc))[:, None] * np.ones((1, ny + 1))  # kinematic
        self.p_zface = (self.gc * (H - zf))[:, None] * np.ones((1, ny))

    def viscosity(self, gd: NDArray[np.float64], pk: NDArray[np.float64]) -> NDArray[np.float64]:
        r = self.reg
        p_pa = np.maximum(self.rho * pk, r.pMin)
        I = gd * self.d * np.sqrt(self.rho_p / p_pa)
        mu = np.asarray(self.law.mu(np.maximum(I, 1e-300)), float)
        positive = gd > 0
        nu = np.where(positive, mu * p_pa / self.rho / np.where(positive, gd, 1.0), r.nuMax)
        return np.clip(nu, r.nuMin, r.nuMax)

    def face_gradients(self, U: NDArray[np.float64]) -> tuple[NDArray[np.float64], ...]:
        """(du/dy, |grad u|) on y-faces and (du/dz, |grad u|) on z-faces."""
        nz, ny, dy, dz = self.nz, self.ny, self.dy, self.dz
        Ug = np.zeros((nz + 2, ny + 2))
        Ug[1:-1, 1:-1] = U
        Ug[1:-1, 0], Ug[1:-1, -1] = -U[:, 0], U[:, -1]  # u = 0 on the sidewall, mirror at mid-gap
        Ug[0, 1:-1] = -U[0, :]  # u = 0 on the base
        Ug[-1, 1:-1] = U[-1, :]  # du/dz = 0 at the surface
        uy = (Ug[1:-1, 1:] - Ug[1:-1, :-1]) / dy
        cz = (Ug[2:, :] - Ug[:-2, :]) / (2 * dz)
        uz_y = 0.5 * (cz[:, 1:] + cz[:, :-1])
        uz_y[:, 0] = 0.0  # u = 0 along the wall
        uz = (Ug[1:, 1:-1] - Ug[:-1, 1:-1]) / dz
        cy = (Ug[:, 2:] - Ug[:, :-2]) / (2 * dy)
        uy_z = 0.5 * (cy[1:, :] + cy[:-1, :])
        uy_z[0, :] = 0.0  # u = 0 along the base
        return uy, np.hypot(uy, uz_y), uz, np.hypot(uz, uy_z)

    def face_viscosities(self, U: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        _, gy, _, gz = self.face_gradients(U)
        nuy = self.viscosity(gy, self.p_yface)
        nuz = self.viscosity(gz, self.p_zface)
        nuz[-1, :] = 0.0  # no flux through the free surface
        nuy[:, -1] = 0.0  # nor through the centre plane
        return nuy, nuz

    def residual(self, u: NDArray[np.float64]) -> NDArray[np.float64]:
        """Momentum residual per cell divided by ``g sin(theta)`` times the cell volume."""
        U = u.reshape(self.nz, self.ny)
        uy, _, uz, _ = self.face_gradients(U)
        nuy, nuz = self.face_viscosities(U)
        qy, qz = nuy * uy, nuz * uz
        R = (qy[:, 1:] - qy[:, :-1]) * self.dz + (qz[1:, :] - qz[:-1, :]) * self.dy + self.gs * self.dy * self.dz
        return np.asarray(R.ravel() / (self.gs * self.dy * self.dz))

    def matrix(self, nuy: NDArray[np.float64], nuz: NDArray[np.float64]) -> Any:
        import scipy.sparse as sp

        nz, ny = self.nz, self.ny
        n = nz * ny
        idx = np.arange(n).reshape(nz, ny)
        diag = np.zeros((nz, ny))
        rows, cols, vals = [], [], []
        cy = nuy * self.dz / self.dy
        c = cy[:, 1:-1]
        a, b = idx[:, :-1].ravel(), idx[:, 1:].ravel()
        rows += [a, b]
        cols += [b, a]
        vals += [c.ravel(), c.ravel()]
        diag[:, :-1] -= c
        diag[:, 1:] -= c
        diag[:, 0] -= 2 * cy[:, 0]
        cz = nuz * self.dy / self.dz
        c = cz[1:-1, :]
        a, b = idx[:-1, :].ravel(), idx[1:, :].ravel()
        rows += [a, b]
        cols += [b, a]
        vals += [c.ravel(), c.ravel()]
        diag[:-1, :] -= c
        diag[1:, :] -= c
        diag[0, :] -= 2 * cz[0, :]
        rows.append(idx.ravel())
        cols.append(idx.ravel())
        vals.append(diag.ravel())
        return sp.csc_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(n, n))


def solve_cross_section(
    law: MuILaw,
    theta_deg: float,
    W: float,
    H: float,
    d: float,
    rho_p: float,
    rho: float,
    reg: Regularisation,
    ny: int = 64,
    nz: int | None = None,
    g: float = G,
    tol: float = 1e-9,
    max_iterations: int = 20000,
) -> CrossSection:
    """Steady ``u(y, z)`` of the mu(I) material in the channel (module docstring).

    Parameters
    ----------
    law : object with ``mu(I)``
        The mu(I) curve (``ektfoam.EKT``, ``ektfoam.laws.JopForterrePouliquen``).
    theta_deg : float
        Slope [deg].
    W, H : float
        Gap between the sidewalls and depth of the bed [m].
    d, rho_p, rho : float
        Grain diameter [m], grain density and bulk density [kg/m3].
    reg : Regularisation
        ``nuMax``, ``nuMin`` [m2/s] and ``pMin`` [Pa] of the case.
    ny, nz : int
        Cells across the gap (even) and over the depth (default ``nz = ny H / W``, square cells).
    tol : float
        Convergence: the last Picard iteration changed u by less than ``tol`` of max u.
    max_iterations : int
        Picard iterations allowed.

    Raises
    ------
    ValueError
        A non-positive size or material constant, fewer than 4 cells or an odd ``ny``, or no
        convergence.

    Examples
    --------
    A Newtonian-like check: with ``nuMin = nuMax`` the viscosity is uniform and the centre
    of a wide, shallow channel carries the Nusselt film ``g sin(theta) H^2 / (2 nu)``.

    >>> from ektfoam.laws import JopForterrePouliquen
    >>> law = JopForterrePouliquen(0.38, 0.64, 0.279)
    >>> s = solve_cross_section(law, 25.0, 0.4, 0.01, 5e-4, 2500, 1500,
    ...                         Regularisation(1e-2, 1e-2, 1.0), ny=80, nz=10)
    >>> nusselt = 9.81 * math.sin(math.radians(25)) * 0.01**2 / (2 * 1e-2)
    >>> abs(s.u[-1].max() / nusselt - 1) < 0.01
    True
    """
    import scipy.sparse.linalg as spla

    for name, v in (("W", W), ("H", H), ("d", d), ("rho_p", rho_p), ("rho", rho), ("g", g)):
        _check(name, v)
    if not 0.0 < theta_deg < 90.0:
        raise ValueError(f"theta = {theta_deg!r} deg: must be in (0, 90)")
    _check("nuMin", reg.nuMin)
    _check("pMin", reg.pMin)
    if not reg.nuMax > reg.nuMin:
        raise ValueError(f"nuMax = {reg.nuMax!r} must exceed nuMin = {reg.nuMin!r}")
    nz = round(ny * H / W) if nz is None else int(nz)
    if ny < 4 or nz < 4 or ny % 2:
        raise ValueError(f"cells ny = {ny}, nz = {nz}: need at least 4 in each direction, ny even")

    half = ny // 2
    pb = _Problem(law, theta_deg, W, H, d, rho_p, rho, half, nz, reg, g)
    b = -pb.gs * pb.dy * pb.dz * np.ones(half * nz)
    u = np.zeros(half * nz)
    nuy, nuz = pb.face_viscosities(u.reshape(nz, half))
    change = 1.0
    iterations = 0
    while change > tol:
        if iterations == max_iterations:
            raise ValueError(
                f"cross-section reference did not converge in {max_iterations} iterations "
                f"(change {change:.3g} > {tol:g})"
            )
        un = spla.spsolve(pb.matrix(nuy, nuz), b)
        change = float(np.abs(un - u).max() / max(np.abs(un).max(), 1e-300))
        u = un
        nuy, nuz = pb.face_viscosities(u.reshape(nz, half))
        iterations += 1
    res = float(np.abs(pb.residual(u)).max())
    Uh = u.reshape(nz, half)
    uy, _, uz, _ = pb.face_gradients(Uh)
    nuy, nuz = pb.face_viscosities(Uh)
    return CrossSection(
        y=(np.arange(ny) + 0.5) * pb.dy,
        z=(np.arange(nz) + 0.5) * pb.dz,
        u=np.hstack([Uh, Uh[:, ::-1]]),
        W=W,
        H=H,
        theta=theta_deg,
        g=g,
        residual=res,
        iterations=iterations,
        tau_side=np.asarray(nuy[:, 0] * uy[:, 0]),
        tau_base=np.asarray(np.concatenate([nuz[0, :] * uz[0, :]] * 2)),
    )


def wall_forces(s: CrossSection) -> tuple[float, float, float]:
    """(base, both sidewalls, gravity) along-slope forces per unit length and density [m3/s2].

    ``gravity = g sin(theta) W H``; at steady state ``base + sidewalls = gravity``.
    """
    dy, dz = s.W / s.y.size, s.H / s.z.size
    base = float(np.sum(s.tau_base) * dy)
    side = float(2 * np.sum(s.tau_side) * dz)
    return base, side, s.g * math.sin(math.radians(s.theta)) * s.W * s.H
