"""The well-posedness experiment: does a small perturbation of a steady granular flow converge
under mesh refinement?

A steady uniform (Bagnold) flow down a plane inclined at ``theta``, periodic along the slope
(``tutorials/wellPosedness``: buoyantBoussinesqPimpleFoam with a passive temperature, i.e.
pimpleFoam with the normal gravity in the pressure, and the ``granularMuI`` viscosity), is
started from the exact steady solution of the case's mu(I) curve plus a small perturbation
(smooth modes and grid-scale noise), and the perturbation is followed in time on several
meshes. Where the mu(I) equations are ill-posed (Barker, Schaeffer, Bohorquez & Gray 2015,
J. Fluid Mech. 779, 794-818, doi:10.1017/jfm.2015.412) short waves grow at a rate that
increases without bound with the wavenumber, so the measured growth rate increases with the
resolution; where they are well posed it stays bounded. Results and discussion:
``docs/wellposedness-experiment.md``.

Frozen-coefficient growth rate (the short-wave limit of the linearised incompressible mu(I)
equations around simple shear, derived in ``docs/wellposedness-experiment.md``): a plane
wave of wavenumber ``k`` whose wave vector makes the angle ``phi`` with the flow direction
grows at

.. math::

    \\sigma = \\nu k^2 \\lambda(s), \\qquad
    \\lambda(s) = -\\frac{n - \\beta s + (1 - n) s^2}{1 - \\beta s}, \\qquad
    s = \\sin 2\\phi, \\quad \\beta = \\mu (1 - n/2),

with ``nu = mu p / (rho gammaDot)`` the local kinematic viscosity and ``n = I mu'/mu``.
``max_s lambda > 0`` exactly where Barker et al.'s ``C = 4n^2 - 4n + mu^2 (1 - n/2)^2 > 0``.

Command line (``python -m ektfoam.wellposedness_experiment``):

``setup CASE``
    read ``constant/experiment`` and ``constant/transportProperties``, write
    ``constant/derived`` (mesh sizes, slope, time step; read by blockMeshDict, controlDict,
    fvOptions, fvSolution);
``perturb CASE``
    after blockMesh and writeCellCentres: write ``0/U`` (Bagnold + perturbation) and
    ``0/p_rgh`` (uniform: the pressure is hydrostatic);
``analyse CASE``
    the perturbation history, its growth rate, ``CASE/wellPosedness/summary.json`` and a plot;
``run`` (default)
    the whole experiment: clones of the tutorial at several resolutions, raw and with
    ``lowIRegularisation BarkerGray``, and a time-step check, run one after the other
    through the tutorial's Allrun; figures, a JSON summary and a table into
    ``OUTPUT/figures``.
"""
from __future__ import annotations

import argparse
import json
import math
import os
import subprocess
import sys
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np

__all__ = [
    "TUTORIAL",
    "growth_factor",
    "short_wave_growth",
    "second_order_estimate",
    "Experiment",
    "Material",
    "BaseState",
    "read_experiment",
    "read_material",
    "base_state",
    "stream_function_perturbation",
    "grid_noise",
    "setup_case",
    "perturb_case",
    "History",
    "read_history",
    "GrowthFit",
    "growth_rate",
    "cell_grid",
    "Mode",
    "dominant_mode",
    "analyse_case",
    "run_experiment",
    "default_plan",
    "timestep_plan",
    "check_plan",
    "main",
]

#: the tutorial this module drives
TUTORIAL = Path(__file__).resolve().parents[3] / "tutorials" / "wellPosedness"

#: keyword of granularMuICoeffs selecting the low-I treatment, and its value for the branch
#: of Barker & Gray (2017) rebuilt on EKT (docs/wellposedness.md)
LOW_I_KEY = "lowIRegularisation"
BARKER_GRAY = "BarkerGray"


# --------------------------------------------------------------------------------------
# Short-wave (frozen-coefficient) growth rate
# --------------------------------------------------------------------------------------

def growth_factor(mu: float, n: float, s: np.ndarray | float) -> np.ndarray | float:
    """Dimensionless short-wave growth rate ``lambda(s) = sigma / (nu k^2)``.

    .. math::

        \\lambda(s) = -\\frac{n - \\beta s + (1 - n) s^2}{1 - \\beta s}, \\qquad
        \\beta = \\mu \\left(1 - \\frac{n}{2}\\right), \\quad s = \\sin 2\\phi

    Parameters
    ----------
    mu : float
        Stress ratio of the base flow [-], ``0 <= mu < 1``.
    n : float
        ``I mu'(I)/mu`` of the base flow [-], ``0 <= n < 1``.
    s : float or ndarray
        ``sin 2 phi`` [-], in [-1, 1]; ``phi`` is the angle of the wave vector to the flow.

    Examples
    --------
    With ``mu = 0`` and ``n = 1`` (``nu`` independent of the strain rate and of the
    pressure: a Newtonian fluid) every short wave decays at ``nu k^2``:

    >>> float(growth_factor(0.0, 1.0, 0.3))
    -1.0
    """
    beta = mu * (1.0 - 0.5 * n)
    s = np.asarray(s, dtype=float)
    out = -(n - beta * s + (1.0 - n) * s * s) / (1.0 - beta * s)
    return float(out) if out.ndim == 0 else out


def short_wave_growth(mu: float, n: float) -> tuple[float, float]:
    """The largest short-wave growth factor over orientations: ``(lambda_max, s_max)``.

    ``sigma_max = nu k^2 lambda_max``: positive (short waves grow, at a rate that increases
    without bound with ``k``: ill-posed) exactly where Barker et al. (2015)'s
    ``C = 4 n^2 - 4 n + mu^2 (1 - n/2)^2 > 0``.

    Parameters
    ----------
    mu : float
        Stress ratio [-], in [0, 1).
    n : float
        ``I mu'/mu`` [-], in [0, 1].

    Returns
    -------
    (float, float)
        ``lambda_max`` [-] and the ``s = sin 2 phi`` where it is reached.

    Raises
    ------
    ValueError
        ``mu`` or ``n`` out of range.

    Examples
    --------
    A constant friction (``n = 0``) is ill-posed; for small ``mu`` the maximum is near
    ``mu^2/4`` at ``s = mu/2``:

    >>> lam, s = short_wave_growth(0.01, 0.0)
    >>> round(lam / (0.01**2 / 4), 3), round(s / 0.005, 3)
    (1.0, 1.0)
    """
    from scipy.optimize import minimize_scalar

    if not (0.0 <= mu < 1.0) or not math.isfinite(mu):
        raise ValueError(f"mu = {mu!r}: the stress ratio must be in [0, 1)")
    if not (0.0 <= n <= 1.0) or not math.isfinite(n):
        raise ValueError(f"n = {n!r}: I mu'/mu must be in [0, 1]")
    s = np.linspace(-1.0, 1.0, 4001)
    lam = growth_factor(mu, n, s)
    k = int(np.argmax(lam))
    lo, hi = s[max(k - 1, 0)], s[min(k + 1, s.size - 1)]
    res = minimize_scalar(lambda x: -growth_factor(mu, n, x), bounds=(lo, hi), method="bounded",
                          options={"xatol": 1e-14})
    best = (float(lam[k]), float(s[k]))
    if res.success and -res.fun >= best[0]:
        best = (float(-res.fun), float(res.x))
    return best


def second_order_estimate(mu: float, n: float) -> tuple[float, float, float]:
    r"""Fastest growing wave of a second-order collocated finite-volume scheme (an estimate).

    In the short-wave problem the growth factor ``lambda(s)`` is what is left of a near
    cancellation: the viscous term ``-nu k^2`` against the strain-rate dependence of ``nu``,
    ``+(1 - n) cos^2(2 phi) nu k^2/(1 - beta s)``. On a uniform mesh of spacing ``dy`` the
    first is discretised by the compact Laplacian, symbol ``k_L^2 = 4 sin^2(k dy/2)/dy^2``,
    the second through cell-centre gradients and face interpolation, symbol
    ``k_G^2 = sin^2(k dy)/dy^2 = k_L^2 cos^2(k dy/2)`` (waves along one mesh direction).
    Then

    .. math::

        \sigma \approx \nu k_L^2 \left[\lambda(s) - a(s) \sin^2\frac{k\,dy}{2}\right],
        \qquad a(s) = \frac{(1 - n)(1 - s^2)}{1 - \beta s},

    so the scheme damps every wave with ``sin^2(k dy/2) > lambda/a`` (for the raw EKT state
    of the tutorial: fewer than 17 cells per wavelength) and grows fastest the one at
    ``sin^2(k dy/2) = lambda/(2a)``, where ``sigma dy^2/nu = lambda^2/a``: a fixed number of
    cells per wavelength, so the fastest discrete rate grows as ``1/dy^2``. The pressure coupling, the walls and the
    variation of ``nu`` across the layer are left out: an estimate, to compare with the runs.

    Returns
    -------
    (float, float, float)
        ``k dy`` of the fastest wave, its ``s``, and ``c`` with ``sigma_max ~ c nu / dy^2``
        (``nan`` values when the curve is well posed there).

    Examples
    --------
    >>> kd, s, c = second_order_estimate(0.3895, 0.0065)   # raw EKT at I = 0.0196
    >>> round(2 * math.pi / kd, 1), round(s, 2), round(c * 1e3, 2)
    (24.4, 0.2, 1.12)
    """
    from scipy.optimize import minimize_scalar

    beta = mu * (1.0 - 0.5 * n)

    def best(sv: float) -> float:
        lam = growth_factor(mu, n, sv)
        if lam <= 0:
            return 0.0
        a = (1.0 - n) * (1.0 - sv * sv) / (1.0 - beta * sv)
        return lam * lam / a

    lam, s0 = short_wave_growth(mu, n)
    if lam <= 0:
        return float("nan"), float("nan"), float("nan")
    res = minimize_scalar(lambda sv: -best(sv), bounds=(max(-1.0, s0 - 0.5), min(1.0, s0 + 0.5)),
                          method="bounded", options={"xatol": 1e-12})
    sv = float(res.x) if -res.fun >= best(s0) else s0
    lam_s = growth_factor(mu, n, sv)
    a = (1.0 - n) * (1.0 - sv * sv) / (1.0 - beta * sv)
    q = lam_s / (2.0 * a)
    return 2.0 * math.asin(math.sqrt(min(q, 1.0))), sv, lam_s * lam_s / a


# --------------------------------------------------------------------------------------
# The case: parameters, material, base state
# --------------------------------------------------------------------------------------

def _entry(d: dict[str, Any], key: str, path: Path, kind: type = float) -> Any:
    from .cases.read import as_float

    if key not in d:
        raise KeyError(f"{path}: missing entry {key!r}")
    v = d[key]
    if kind is float:
        out = as_float(v, f"{path}: {key}")
        if not math.isfinite(out):
            raise ValueError(f"{path}: {key} = {v!r} must be finite")
        return out
    if kind is int:
        if isinstance(v, bool) or not isinstance(v, (int, np.integer)):
            raise ValueError(f"{path}: {key} = {v!r} must be an integer")
        return int(v)
    return v


@dataclass(frozen=True)
class Experiment:
    """The knobs of ``constant/experiment`` (units in brackets)."""

    theta: float            #: inclination [deg]
    g: float                #: gravity [m/s2]
    h: float                #: layer depth [m]
    ny: int                 #: cells across the depth
    length_ratio: float     #: domain length / h
    aspect_ratio: float     #: cell length along the slope / cell height (dx/dy)
    amplitude: float        #: RMS |u'| / u_surface of the smooth initial perturbation
    noise: float            #: RMS |u'| / u_surface of the grid-scale initial noise
    modes: tuple[int, int]  #: stream-function modes along and across the layer
    seed: int               #: random seed of the perturbation
    diffusion_number: float  #: nu_bed dt / dy^2
    end_time: float         #: [s]
    stop_amplitude: float   #: stop when RMS(v) / u_surface exceeds it
    n_writes: int           #: number of field writes

    @property
    def dy(self) -> float:
        return self.h / self.ny

    @property
    def nx(self) -> int:
        return max(1, int(round(self.length_ratio * self.ny / self.aspect_ratio)))

    @property
    def length(self) -> float:
        return self.length_ratio * self.h

    @property
    def dx(self) -> float:
        return self.length / self.nx


def read_experiment(case: str | os.PathLike[str]) -> Experiment:
    """``constant/experiment`` of a case, checked (a bad value names the file and entry)."""
    from .cases.read import dictionary

    path = Path(case) / "constant" / "experiment"
    d = dictionary(path)
    modes = _entry(d, "modes", path, object)
    if (not isinstance(modes, (list, tuple)) or len(modes) != 2
            or not all(isinstance(m, (int, np.integer)) and not isinstance(m, bool) and m >= 1 for m in modes)):
        raise ValueError(f"{path}: modes = {modes!r} must be two integers >= 1, e.g. (4 2)")
    e = Experiment(
        theta=_entry(d, "theta", path), g=_entry(d, "g", path), h=_entry(d, "h", path),
        ny=_entry(d, "ny", path, int), length_ratio=_entry(d, "lengthRatio", path),
        aspect_ratio=_entry(d, "aspectRatio", path) if "aspectRatio" in d else 1.0,
        amplitude=_entry(d, "amplitude", path), noise=_entry(d, "noise", path), modes=(int(modes[0]), int(modes[1])),
        seed=_entry(d, "seed", path, int), diffusion_number=_entry(d, "diffusionNumber", path),
        end_time=_entry(d, "endTime", path), stop_amplitude=_entry(d, "stopAmplitude", path),
        n_writes=_entry(d, "nWrites", path, int),
    )
    checks = [
        ("theta", 0 < e.theta < 90, "in (0, 90) deg"),
        ("g", e.g > 0, "> 0"), ("h", e.h > 0, "> 0"), ("ny", e.ny >= 4, ">= 4"),
        ("lengthRatio", e.length_ratio > 0, "> 0"),
        ("aspectRatio", e.aspect_ratio > 0, "> 0"),
        ("amplitude", 0 <= e.amplitude < 0.1, "in [0, 0.1)"),
        ("noise", 0 <= e.noise < 0.1, "in [0, 0.1)"),
        ("diffusionNumber", e.diffusion_number > 0, "> 0"), ("endTime", e.end_time > 0, "> 0"),
        ("stopAmplitude", e.stop_amplitude > e.amplitude + e.noise,
         f"> amplitude + noise = {e.amplitude + e.noise:g}"),
        ("nWrites", e.n_writes >= 1, ">= 1"),
    ]
    for key, ok, legal in checks:
        if not ok:
            raise ValueError(f"{path}: {key} = {getattr(e, _ATTR.get(key, key), '?')!r} must be {legal}")
    if e.amplitude > 0 and (2 * e.modes[0] > e.nx / 4 or 2 * e.modes[1] > e.ny / 4):
        raise ValueError(f"{path}: modes = {e.modes} too fine for {e.nx} x {e.ny} cells "
                         "(the shortest initial wave must span at least 8 cells)")
    return e


_ATTR = {"lengthRatio": "length_ratio", "aspectRatio": "aspect_ratio", "diffusionNumber": "diffusion_number",
         "endTime": "end_time", "stopAmplitude": "stop_amplitude", "nWrites": "n_writes"}


@dataclass(frozen=True)
class Material:
    """The grains and the mu(I) curve of ``constant/transportProperties``."""

    d: float                #: grain diameter [m]
    rho_p: float            #: grain density [kg/m3]
    rho: float              #: bulk density [kg/m3]
    e_n: float
    mu_p: float
    law: str                #: EKTdirect or EKTtable
    low_I: str              #: "none" or "BarkerGray"

    @property
    def phi(self) -> float:
        return self.rho / self.rho_p

    def curve(self) -> Any:
        """The curve the solver uses: :class:`EKT` or its Barker-Gray regularisation."""
        from .model import EKT
        from .wellposedness import regularisation

        m = EKT(self.e_n, self.mu_p)
        return regularisation(m) if self.low_I == BARKER_GRAY else m

    @property
    def label(self) -> str:
        return "Barker-Gray low-I branch" if self.low_I == BARKER_GRAY else "raw EKT"


def read_material(case: str | os.PathLike[str]) -> Material:
    """``granularMuICoeffs`` of ``constant/transportProperties`` (EKT laws only)."""
    from .cases.read import dictionary

    path = Path(case) / "constant" / "transportProperties"
    d = dictionary(path)
    if d.get("transportModel") != "granularMuI":
        raise ValueError(f"{path}: transportModel = {d.get('transportModel')!r}; the experiment "
                         "needs granularMuI")
    c = d.get("granularMuICoeffs")
    if not isinstance(c, dict):
        raise KeyError(f"{path}: no granularMuICoeffs dictionary")
    law = str(c.get("law"))
    if law not in ("EKTdirect", "EKTtable"):
        raise ValueError(f"{path}: law = {law!r}; the experiment supports EKTdirect, EKTtable")
    low = str(c.get(LOW_I_KEY, "none"))
    if low not in ("none", BARKER_GRAY):
        raise ValueError(f"{path}: {LOW_I_KEY} = {low!r}; legal: none, {BARKER_GRAY}")
    return Material(d=_entry(c, "d", path), rho_p=_entry(c, "rho_p", path),
                    rho=_entry(c, "rho", path), e_n=_entry(c, "e_n", path),
                    mu_p=_entry(c, "mu_p", path), law=law, low_I=low)


@dataclass(frozen=True)
class BaseState:
    """The steady uniform flow of a case: Bagnold profile of its curve at its angle."""

    theta: float            #: [deg]
    g: float                #: [m/s2]
    h: float                #: [m]
    d: float                #: [m]
    phi: float              #: rho / rho_p
    I: float                #: uniform inertial number, mu(I) = tan(theta)
    mu: float               #: tan(theta)
    n: float                #: I mu'(I) / mu at I
    C: float                #: Barker et al. criterion at I (ill-posed when > 0)

    @property
    def u_surface(self) -> float:
        from .validation import bagnold

        return bagnold.bagnold_surface_velocity(self.h, self.theta, self.I, self.d, self.phi, self.g)

    def velocity(self, y: np.ndarray) -> np.ndarray:
        from .validation import bagnold

        return bagnold.bagnold_velocity(np.clip(y, 0.0, self.h), self.h, self.theta, self.I,
                                        self.d, self.phi, self.g)

    def viscosity(self, y: np.ndarray | float) -> np.ndarray | float:
        """``nu = mu d sqrt(g cos(theta) (h - y) / phi) / I`` [m2/s] (mu p/(rho gammaDot))."""
        c = math.cos(math.radians(self.theta))
        return self.mu * self.d * np.sqrt(self.g * c * np.clip(self.h - np.asarray(y, float), 0, None)
                                          / self.phi) / self.I

    @property
    def nu_bed(self) -> float:
        return float(self.viscosity(0.0))

    def short_wave(self) -> tuple[float, float]:
        """``(lambda_max, s_max)`` of :func:`short_wave_growth` for this state."""
        return short_wave_growth(self.mu, self.n)


def base_state(exp: Experiment, mat: Material) -> BaseState:
    """The Bagnold state of the case's curve at its angle (``mu(I) = tan theta``)."""
    from .validation import bagnold
    from .wellposedness import well_posedness

    curve = mat.curve()
    mu_inf = float(curve.model.mu_inf if hasattr(curve, "model") else curve.mu_inf)
    I = bagnold.inertial_number(lambda x: float(curve.mu(x)), exp.theta, mu_s=float(curve.mu(1e-12)),
                                mu_inf=mu_inf, I_min=1e-12, I_max=10.0)
    wp = well_posedness(curve, I)
    return BaseState(theta=exp.theta, g=exp.g, h=exp.h, d=mat.d, phi=mat.phi, I=I,
                     mu=math.tan(math.radians(exp.theta)), n=float(wp.n), C=float(wp.C))


# --------------------------------------------------------------------------------------
# Writing the case
# --------------------------------------------------------------------------------------

def stream_function_perturbation(x: np.ndarray, y: np.ndarray, length: float, h: float,
                                 modes: tuple[int, int], seed: int) -> tuple[np.ndarray, np.ndarray]:
    """Velocity ``(u', v')`` of a random stream function, unscaled, at points ``(x, y)``.

    .. math::

        \\psi = \\sum_{p=1}^{P}\\sum_{q=1}^{Q} a_{pq}
                \\cos\\left(\\frac{2\\pi p x}{L} + \\varphi_{pq}\\right)
                \\left(1 - \\cos\\frac{2\\pi q y}{h}\\right), \\qquad
        u' = \\partial_y \\psi, \\quad v' = -\\partial_x \\psi,

    with ``a_pq`` standard normal and ``varphi_pq`` uniform in [0, 2 pi) (numpy's
    ``default_rng(seed)``). Divergence-free, periodic in x, ``u' = v' = 0`` at ``y = 0`` and
    ``v' = 0`` at ``y = h``; independent of the mesh.
    """
    rng = np.random.default_rng(seed)
    P, Q = modes
    a = rng.standard_normal((P, Q))
    ph = rng.uniform(0.0, 2.0 * math.pi, (P, Q))
    u = np.zeros_like(np.asarray(x, float))
    v = np.zeros_like(u)
    for p in range(1, P + 1):
        kx = 2.0 * math.pi * p / length
        for q in range(1, Q + 1):
            ky = 2.0 * math.pi * q / h
            arg = kx * x + ph[p - 1, q - 1]
            amp = a[p - 1, q - 1]
            u += amp * np.cos(arg) * ky * np.sin(ky * y)
            v += amp * kx * np.sin(arg) * (1.0 - np.cos(ky * y))
    return u, v


def grid_noise(x: np.ndarray, y: np.ndarray, nx: int, ny: int, dx: float, dy: float,
               seed: int) -> tuple[np.ndarray, np.ndarray]:
    """Discretely divergence-free noise at the cell centres of the uniform ``nx x ny`` mesh.

    A stream function ``psi`` with independent standard-normal values at the mesh vertices
    (periodic in x, zero on the bed and the lid rows) gives face velocities
    ``u_f = (psi_top - psi_bottom)/dy`` and ``v_f = -(psi_right - psi_left)/dx`` whose net
    flux out of every cell is zero; the cell value is the mean of its two opposite faces.
    Every mesh wavenumber is seeded. Unscaled; ``numpy.random.default_rng(seed + 1)``.
    """
    rng = np.random.default_rng(seed + 1)
    psi = np.zeros((nx, ny + 1))
    psi[:, 1:ny] = rng.standard_normal((nx, ny - 1))
    i = np.clip(np.floor(np.asarray(x) / dx).astype(int), 0, nx - 1)
    j = np.clip(np.floor(np.asarray(y) / dy).astype(int), 0, ny - 1)
    ip = (i + 1) % nx
    uf_left = (psi[i, j + 1] - psi[i, j]) / dy
    uf_right = (psi[ip, j + 1] - psi[ip, j]) / dy
    vf_bottom = -(psi[ip, j] - psi[i, j]) / dx
    vf_top = -(psi[ip, j + 1] - psi[i, j + 1]) / dx
    return 0.5 * (uf_left + uf_right), 0.5 * (vf_bottom + vf_top)


def _header(obj: str) -> str:
    return ("/*--------------------------------*- C++ -*----------------------------------*\\\n"
            "  ektFoam tutorial wellPosedness (OpenFOAM v1912)\n"
            "\\*---------------------------------------------------------------------------*/\n"
            "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       dictionary;\n"
            f"    object      {obj};\n}}\n")


def _write_atomic(path: Path, text: str) -> None:
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    tmp.write_text(text)
    os.replace(tmp, path)


def setup_case(case: str | os.PathLike[str]) -> dict[str, Any]:
    """Write ``constant/derived`` from ``constant/experiment`` and the material; return it.

    Entries: the mesh (``h L dz nx ny``), the slope (``theta g``; ``Su``, the body force along
    the slope; ``gNormal``, the gravity vector normal to the bed of ``constant/g``;
    ``pRefPoint pRefValue``, the hydrostatic pressure at a mid-depth cell centre), the
    time stepping (``dtTarget``, ``dtStart`` = 1e-6 dtTarget for the first step, ``endTime``,
    ``writeInterval``), the stop threshold ``stopValue`` on the
    domain average of ``v^2``, and, for information, the base state (``I_theta``,
    ``uSurface``, ``nuBed``, ``C``).
    """
    case = Path(case)
    exp = read_experiment(case)
    mat = read_material(case)
    st = base_state(exp, mat)
    th = math.radians(exp.theta)
    dy = exp.dy
    dt = exp.diffusion_number * dy * dy / st.nu_bed
    k = exp.ny // 2
    yc = (k + 0.5) * dy
    xc = (exp.nx // 2 + 0.5) * exp.dx
    d = {
        "h": exp.h, "L": exp.length, "dz": dy, "nx": exp.nx, "ny": exp.ny,
        "theta": exp.theta, "g": exp.g,
        "Su": (exp.g * math.sin(th), 0.0, 0.0), "gNormal": (0.0, -exp.g * math.cos(th), 0.0),
        "pRefPoint": (xc, yc, 0.5 * dy), "pRefValue": exp.g * math.cos(th) * (exp.h - yc),
        "dtTarget": dt, "dtStart": 1e-6 * dt, "endTime": exp.end_time,
        "writeInterval": exp.end_time / exp.n_writes,
        "stopValue": (exp.stop_amplitude * st.u_surface) ** 2,
        "I_theta": st.I, "uSurface": st.u_surface, "nuBed": st.nu_bed, "C": st.C, "n": st.n,
    }
    lines = [_header("derived"),
             "// Written by `python -m ektfoam.wellposedness_experiment setup` from constant/experiment",
             f"// and constant/transportProperties ({mat.label}): do not edit (Allclean removes it).",
             ""]
    for key, v in d.items():
        if isinstance(v, tuple):
            val = "(" + " ".join(f"{c:.12g}" for c in v) + ")"
        elif isinstance(v, int):
            val = str(v)
        else:
            val = f"{v:.12g}"
        lines.append(f"{key:<15} {val};")
    lines.append("")
    _write_atomic(case / "constant" / "derived", "\n".join(lines))
    return d


def perturb_case(case: str | os.PathLike[str]) -> dict[str, float]:
    """Write ``0/U`` (Bagnold + perturbation) and ``0/p_rgh`` at the cell centres.

    ``p_rgh = p - g.y = g cos(theta) h`` is uniform for the hydrostatic ``p``.

    Needs the mesh and ``0/C`` (``postProcess -func writeCellCentres -time 0``). Returns the
    perturbation's RMS |u'| and RMS v' relative to ``u_surface``.
    """
    from .cases.clone import set_internal_field
    from .cases.read import cell_centres

    case = Path(case)
    exp = read_experiment(case)
    st = base_state(exp, read_material(case))
    c = cell_centres(case, "0")
    x, y = c[0], c[1]
    us, vs = stream_function_perturbation(x, y, exp.length, exp.h, exp.modes, exp.seed)
    un, vn = grid_noise(x, y, exp.nx, exp.ny, exp.dx, exp.dy, exp.seed)

    def rms(a: np.ndarray, b: np.ndarray) -> float:
        return max(math.sqrt(float(np.mean(a * a + b * b))), 1e-300)

    up = exp.amplitude * st.u_surface * us / rms(us, vs) + exp.noise * st.u_surface * un / rms(un, vn)
    vp = exp.amplitude * st.u_surface * vs / rms(us, vs) + exp.noise * st.u_surface * vn / rms(un, vn)
    U = np.zeros((x.size, 3))
    U[:, 0] = st.velocity(y) + up
    U[:, 1] = vp
    set_internal_field(case / "0" / "U", U)
    p_rgh = np.full(x.size, exp.g * math.cos(math.radians(exp.theta)) * exp.h)
    set_internal_field(case / "0" / "p_rgh", p_rgh)
    return {"rms_u": rms(up, vp) / st.u_surface,
            "rms_v": math.sqrt(float(np.mean(vp * vp))) / st.u_surface}


# --------------------------------------------------------------------------------------
# Reading and analysing a run
# --------------------------------------------------------------------------------------

@dataclass
class History:
    """The perturbation of a run, every time step (function object ``perturbation``)."""

    t: np.ndarray           #: [s]
    v_rms: np.ndarray       #: sqrt(<v^2>) / u_surface
    u_mean: np.ndarray      #: <u> / (0.6 u_surface) (1 for the exact Bagnold layer)


def read_history(case: str | os.PathLike[str], u_surface: float) -> History:
    """``postProcessing/perturbation/0/volFieldValue.dat`` as arrays."""
    path = Path(case) / "postProcessing" / "perturbation" / "0" / "volFieldValue.dat"
    if not path.is_file():
        raise FileNotFoundError(f"{path}: no perturbation history (did pimpleFoam run?)")
    rows = []
    for line in path.read_text().splitlines():
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        vals = line.replace("(", " ").replace(")", " ").split()
        rows.append([float(v) for v in vals[:3]])
    if not rows:
        raise ValueError(f"{path}: empty")
    a = np.asarray(rows)
    return History(t=a[:, 0], v_rms=np.sqrt(np.clip(a[:, 1], 0, None)) / u_surface,
                   u_mean=a[:, 2] / (0.6 * u_surface))


class GrowthFit(NamedTuple):
    """An exponential fit ``a ~ exp(rate t)`` over ``[t_start, t_end]``."""

    rate: float             #: [1/s]
    residual: float         #: RMS residual of ln a (small: a clean exponential)
    t_start: float          #: [s]
    t_end: float            #: [s]


def _fit(t: np.ndarray, la: np.ndarray) -> tuple[float, float]:
    coef = np.polyfit(t, la, 1)
    res = la - np.polyval(coef, t)
    return float(coef[0]), float(np.sqrt(np.mean(res * res)))


def growth_rate(t: np.ndarray, a: np.ndarray, *, window: float = 0.2,
                mode: str = "last") -> GrowthFit:
    """Exponential rate of ``a(t)``: least-squares slope of ``ln a`` over a window of time.

    Parameters
    ----------
    t, a : array_like
        Times [s] and amplitudes (> 0; other samples are dropped).
    window : float
        Window length as a fraction of the record's duration.
    mode : {'last', 'max'}
        ``'last'``: the window at the end of the record. ``'max'``: the largest slope over
        windows sliding by a quarter window: the linear growth rate of a perturbation that
        grows and then saturates (for one that decays ever more slowly, the last window).
    """
    t = np.asarray(t, float)
    a = np.asarray(a, float)
    ok = np.isfinite(a) & (a > 0)
    t, a = t[ok], a[ok]
    if t.size < 3:
        raise ValueError("growth_rate needs at least 3 positive samples")
    if mode not in ("last", "max"):
        raise ValueError(f"mode = {mode!r}: legal are 'last', 'max'")
    if not 0 < window <= 1:
        raise ValueError(f"window = {window!r} must be in (0, 1]")
    la = np.log(a)
    span = window * (t[-1] - t[0])
    ends = [t[-1]] if mode == "last" else np.arange(t[-1], t[0] + span * (1 - 1e-9), -span / 4)
    best: GrowthFit | None = None
    for e in ends:
        sel = (t >= e - span) & (t <= e)
        if sel.sum() < 3:
            continue
        rate, res = _fit(t[sel], la[sel])
        if best is None or rate > best.rate:
            best = GrowthFit(rate, res, float(t[sel][0]), float(t[sel][-1]))
    if best is None:
        rate, res = _fit(t[-3:], la[-3:])
        best = GrowthFit(rate, res, float(t[-3]), float(t[-1]))
    return best


def cell_grid(values: np.ndarray, x: np.ndarray, y: np.ndarray, nx: int, ny: int,
              dx: float, dy: float) -> np.ndarray:
    """Cell values of the uniform mesh as an array ``[j, i]`` (row j from the bed, i along x)."""
    i = np.clip(np.floor(np.asarray(x) / dx).astype(int), 0, nx - 1)
    j = np.clip(np.floor(np.asarray(y) / dy).astype(int), 0, ny - 1)
    out = np.full((ny, nx), np.nan)
    out[j, i] = values
    if np.isnan(out).any():
        raise ValueError(f"the cells do not fill a {nx} x {ny} grid of cells {dx:g} x {dy:g} m")
    return out


@dataclass(frozen=True)
class Mode:
    """The dominant along-slope Fourier mode of a field on the grid."""

    p: int                  #: along-slope index, k_x = 2 pi p / L
    kx: float               #: [1/m]
    ky: float               #: [1/m], from the phase of the mode across the layer
    s: float                #: sin(2 phi), phi = atan2(ky, kx)
    y_centre: float         #: amplitude-weighted height of the mode [m]
    energy_fraction: float  #: share of the field's x-varying energy in this p

    @property
    def k(self) -> float:
        return math.hypot(self.kx, self.ky)

    def wavelength_cells(self, dy: float) -> float:
        """``2 pi / (k dy)``: cells per wavelength along the wave vector."""
        return 2.0 * math.pi / (self.k * dy)


def dominant_mode(v: np.ndarray, length: float, dy: float) -> Mode:
    """The along-slope Fourier mode ``p`` with the most energy in ``v[j, i]``, and its ``k_y``.

    For a plane wave ``v = A cos(k_x x + k_y y + c)`` the along-slope transform of row ``y``
    at ``k_x`` has the phase ``k_y y + c``; ``k_y`` is the weighted least-squares slope of
    the unwrapped phase over the contiguous rows where the mode has at least a quarter of its
    peak energy.
    """
    v = np.asarray(v, float)
    ny, nx = v.shape
    F = np.fft.rfft(v, axis=1)
    P = np.sum(np.abs(F) ** 2, axis=0)
    P[0] = 0.0
    total = float(P.sum())
    if not total > 0:
        raise ValueError("the field has no along-slope variation")
    p = int(np.argmax(P))
    a = F[:, p]
    w = np.abs(a) ** 2
    y = (np.arange(ny) + 0.5) * dy
    top = int(np.argmax(w))
    lo, hi = top, top
    while lo > 0 and w[lo - 1] >= 0.25 * w[top]:
        lo -= 1
    while hi < ny - 1 and w[hi + 1] >= 0.25 * w[top]:
        hi += 1
    kx = 2.0 * math.pi * p / length
    if hi - lo >= 2:
        ph = np.unwrap(np.angle(a[lo:hi + 1]))
        ky = float(np.polyfit(y[lo:hi + 1], ph, 1, w=np.sqrt(w[lo:hi + 1]))[0])
    else:
        ky = 0.0
    s = 2.0 * kx * ky / (kx * kx + ky * ky)
    return Mode(p=p, kx=kx, ky=ky, s=float(s), y_centre=float(np.sum(w * y) / np.sum(w)),
                energy_fraction=float(P[p] / total))


def _finite_fields(case: Path) -> bool:
    """True when every written U is finite (binary or ascii, via fluidfoam)."""
    from foamlib import FoamCase

    from .cases.read import vector_field

    for tdir in FoamCase(case):
        if (case / tdir.name / "U").is_file():
            if not np.all(np.isfinite(vector_field(case, tdir.name, "U"))):
                return False
    return True


def analyse_case(case: str | os.PathLike[str], *, plot: bool = True) -> dict[str, Any]:
    """Growth of the perturbation of a finished run; writes ``CASE/wellPosedness/summary.json``.

    The summary has the base state (``I_theta``, ``C``, the largest short-wave growth factor
    ``lambda_max`` and its ``s_max``), the measured growth rate of RMS(v) (the steepest
    window of 10 % of the run: :func:`growth_rate` ``mode='max'``; ``late_rate`` is the last
    window, and ``saturated`` flags a growth that slowed down by the end), the dominant mode of ``v`` at the last write (:func:`dominant_mode`) with the
    continuum (frozen-coefficient) growth rate of that mode, ``nu(y_centre) k^2 lambda(s)``,
    whether the run stopped on the amplitude threshold, and whether all fields are finite.
    Also writes ``history.csv``, ``fields.npz`` (``u``, ``v`` on the grid at the last write)
    and ``perturbation.png`` there.
    """
    case = Path(case)
    exp = read_experiment(case)
    mat = read_material(case)
    st = base_state(exp, mat)
    hist = read_history(case, st.u_surface)
    fit = growth_rate(hist.t, hist.v_rms, window=0.1, mode="max")
    late = growth_rate(hist.t, hist.v_rms, window=0.1, mode="last")
    rate, resid = fit.rate, fit.residual
    lam, s = st.short_wave()
    dt = float(np.max(np.diff(hist.t))) if hist.t.size > 1 else float("nan")
    from foamlib import FoamCase

    from .cases.read import cell_centres, vector_field

    last = FoamCase(case)[-1].name
    c = cell_centres(case, "0")
    U = vector_field(case, last, "U")
    v_grid = cell_grid(U[1], c[0], c[1], exp.nx, exp.ny, exp.dx, exp.dy)
    u_grid = cell_grid(U[0], c[0], c[1], exp.nx, exp.ny, exp.dx, exp.dy)
    mode = dominant_mode(v_grid, exp.length, exp.dy)
    mode_rate = float(st.viscosity(mode.y_centre)) * mode.k ** 2 * growth_factor(st.mu, st.n, mode.s)
    kd, s_est, c_est = second_order_estimate(st.mu, st.n)
    cpu = float("nan")
    for log in sorted(case.glob("log.*Foam")):
        for line in log.read_text(errors="replace").splitlines():
            if line.startswith("ExecutionTime"):
                cpu = float(line.split("=")[1].split()[0])
    summary = {
        "case": str(case.resolve()), "ny": exp.ny, "nx": exp.nx, "length": exp.length, "lowIRegularisation": mat.low_I,
        "theta": exp.theta, "I_theta": st.I, "mu": st.mu, "n": st.n, "C": st.C,
        "ill_posed": bool(st.C > 0), "u_surface": st.u_surface, "nu_bed": st.nu_bed,
        "lambda_max": lam, "s_max": s, "deltaT": dt,
        "measured_rate": rate, "fit_residual": resid, "fit_window": [fit.t_start, fit.t_end],
        "late_rate": late.rate,
        "saturated": bool(rate > 0 and late.rate < 0.8 * rate),
        "t_end": float(hist.t[-1]), "v_rms_start": float(hist.v_rms[0]),
        "v_rms_end": float(hist.v_rms[-1]), "v_rms_min": float(np.min(hist.v_rms)),
        "stopped_large": bool(hist.v_rms[-1] >= exp.stop_amplitude),
        "u_mean_drift": float(np.max(np.abs(hist.u_mean - hist.u_mean[0]))),
        "finite": bool(np.all(np.isfinite(hist.v_rms)) and _finite_fields(case)),
        "steps": int(hist.t.size),
        "cpu_time": cpu,
        "last_time": last,
        "mode": {"p": mode.p, "kx": mode.kx, "ky": mode.ky, "s": mode.s,
                 "y_centre_over_h": mode.y_centre / exp.h,
                 "wavelength_cells": mode.wavelength_cells(exp.dy),
                 "wavelength_over_h": 2 * math.pi / mode.k / exp.h,
                 "energy_fraction": mode.energy_fraction,
                 "frozen_coefficient_rate": mode_rate},
        "second_order_estimate": {
            "cells_per_wavelength": 2 * math.pi / kd if math.isfinite(kd) else None,
            "s": s_est if math.isfinite(s_est) else None,
            "rate_mid_depth": (c_est * float(st.viscosity(0.5 * exp.h)) / exp.dy ** 2
                               if math.isfinite(c_est) else None)},
    }
    out = case / "wellPosedness"
    out.mkdir(exist_ok=True)
    _write_atomic(out / "summary.json", json.dumps(summary, indent=2) + "\n")
    np.savez_compressed(out / "fields.npz", v=v_grid, u=u_grid, dx=exp.dx, dy=exp.dy, h=exp.h,
                        u_surface=st.u_surface, time=float(last))
    _write_atomic(out / "history.csv", "t,v_rms,u_mean\n" + "\n".join(
        f"{a:.12g},{b:.12g},{c:.12g}" for a, b, c in zip(hist.t, hist.v_rms, hist.u_mean)) + "\n")
    if plot:
        fig, ax = _figure()
        ax.semilogy(hist.t * 1e3, hist.v_rms, "k-")
        ax.set_xlabel("t [ms]")
        ax.set_ylabel(r"RMS($v$) / $u_{surface}$")
        ax.set_title(f"{exp.ny} cells across, {mat.label}: rate {rate:.4g} 1/s", fontsize=9)
        _save(fig, out / "perturbation.png")
    return summary


# --------------------------------------------------------------------------------------
# Figures
# --------------------------------------------------------------------------------------

def _figure(width: float = 5.6, height: float = 4.0, nrows: int = 1, ncols: int = 1,
            grid: bool = False):
    """A figure and its axes: one Axes, or (``grid`` or several) a 2-D array of them."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(width, height), layout="constrained")
    FigureCanvasAgg(fig)
    if nrows == 1 and ncols == 1 and not grid:
        return fig, fig.add_subplot()
    return fig, fig.subplots(nrows, ncols, squeeze=False)


def _save(fig: Any, path: Path, dpi: int = 130) -> Path:
    from .figures import save_atomic

    return save_atomic(fig, path, dpi)


_COLOURS = ("#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#66a61e", "#e6ab02")


def _colour(ny: int, all_ny: Sequence[int]) -> str:
    return _COLOURS[sorted(set(all_ny)).index(ny) % len(_COLOURS)]


def _load_history(case: Path) -> np.ndarray:
    return np.loadtxt(case / "wellPosedness" / "history.csv", delimiter=",", skiprows=1, ndmin=2)


def plot_amplitude(results: Sequence[dict[str, Any]], path: Path) -> Path:
    """RMS(v)/u_surface against time, every run (raw: solid, regularised: dashed)."""
    fig, ax = _figure(6.4, 4.4)
    all_ny = [r["ny"] for r in results]
    for r in sorted(results, key=lambda r: (r["lowIRegularisation"], r["ny"])):
        h = _load_history(Path(r["case"]))
        raw = r["lowIRegularisation"] == "none"
        ax.semilogy(h[:, 0] * 1e3, h[:, 1], "-" if raw else "--", color=_colour(r["ny"], all_ny),
                    lw=1.6 if raw else 1.2,
                    label=f"{r['ny']} cells, {'raw EKT' if raw else 'Barker-Gray'}: "
                          f"{r['measured_rate']:+.3g} 1/s")
    ax.set_xlabel("t [ms]")
    ax.set_ylabel(r"RMS($v$) / $u_{surface}$")
    ax.set_title("Perturbation of the Bagnold flow (rates: steepest 10 % window of each run)",
                 fontsize=9)
    ax.legend(fontsize=7, ncol=2)
    ax.grid(True, which="both", alpha=0.3)
    return _save(fig, path)


def plot_rates(results: Sequence[dict[str, Any]], path: Path) -> Path:
    """Measured growth rate against the resolution; the N^2 line of a fixed cells/wavelength."""
    fig, ax = _figure(6.0, 4.2)
    for tag, mk, lab in (("none", "o", "raw EKT (ill-posed)"), (BARKER_GRAY, "s", "Barker-Gray branch (well posed)")):
        rs = sorted((r for r in results if r["lowIRegularisation"] == tag), key=lambda r: r["ny"])
        if not rs:
            continue
        ax.plot([r["ny"] for r in rs], [r["measured_rate"] for r in rs], mk + "-", label=lab)
    raw = sorted((r for r in results if r["lowIRegularisation"] == "none" and r["measured_rate"] > 0),
                 key=lambda r: r["ny"])
    if raw:
        ref = raw[-1]
        n = np.array(sorted({r["ny"] for r in results}), float)
        ax.plot(n, ref["measured_rate"] * (n / ref["ny"]) ** 2, "k:", lw=1,
                label=rf"$\propto N^2$ (through {ref['ny']} cells)")
        ax.plot([r["ny"] for r in raw], [r["mode"]["frozen_coefficient_rate"] for r in raw], "o",
                mfc="none", color="C0", label=r"continuum $\nu k^2 \lambda(s)$ of the wave seen")
    est = sorted((r for r in results if r["lowIRegularisation"] == "none"
                  and (r.get("second_order_estimate") or {}).get("rate_mid_depth")), key=lambda r: r["ny"])
    if est:
        ax.plot([r["ny"] for r in est], [r["second_order_estimate"]["rate_mid_depth"] for r in est],
                "x--", color="0.4", lw=0.8, label="second-order scheme estimate (mid-depth nu)")
    ax.axhline(0.0, color="0.5", lw=0.8)
    ax.set_xscale("log", base=2)
    ax.set_yscale("symlog", linthresh=10.0)
    ax.set_xlabel("cells across the depth N")
    ax.set_ylabel(r"growth rate of RMS($v$) [1/s]")
    ax.legend(fontsize=7)
    ax.grid(True, which="both", alpha=0.3)
    return _save(fig, path)


def plot_fields(results: Sequence[dict[str, Any]], path: Path) -> Path:
    """v/u_surface at the end of the finest raw and regularised runs, with the predicted tilt."""
    picks = []
    for tag in ("none", BARKER_GRAY):
        rs = [r for r in results if r["lowIRegularisation"] == tag]
        if rs:
            picks.append(max(rs, key=lambda r: r["ny"]))
    fig, axes = _figure(7.0, 2.3 * len(picks) + 0.4, nrows=len(picks), grid=True)
    for ax, r in zip(axes[:, 0], picks):
        f = np.load(Path(r["case"]) / "wellPosedness" / "fields.npz")
        v = f["v"] / float(f["u_surface"])
        h = float(f["h"])
        L = v.shape[1] * float(f["dx"])
        lim = float(np.max(np.abs(v)))
        im = ax.imshow(v, origin="lower", cmap="RdBu_r", vmin=-lim, vmax=lim, aspect="auto",
                       extent=(0, L / h, 0, 1))
        fig.colorbar(im, ax=ax, label=r"$v/u_{surface}$", fraction=0.04)
        raw = r["lowIRegularisation"] == "none"
        title = (f"{r['ny']} cells across, {'raw EKT' if raw else 'Barker-Gray branch'}, "
                 f"t = {float(f['time']) * 1e3:.0f} ms")
        if raw:
            # crests of the fastest growing plane wave: k.x = const, tan(phi) = ky/kx from s_max
            phi = 0.5 * (math.pi - math.asin(r["s_max"]))     # the branch with ky >> kx
            slope = -1.0 / math.tan(phi)
            x0 = np.array([0.0, L / h])
            for c in (0.3, 0.6):
                ax.plot(x0, c + slope * x0, "k--", lw=0.8)
            title += f"; dashed: predicted crests (s = sin 2phi = {r['s_max']:.3f}), seen s = {r['mode']['s']:.3f}"
        ax.set_title(title, fontsize=8)
        ax.set_ylabel("y / h")
        ax.set_ylim(0, 1)
    axes[-1, 0].set_xlabel("x / h")
    return _save(fig, path)


def plot_timestep(results: Sequence[dict[str, Any]], path: Path) -> Path:
    """The time-step check: RMS(v) histories and the growth rate against diffusionNumber."""
    fig, axes = _figure(9.0, 3.6, ncols=2)
    rs = sorted(results, key=lambda r: -r["diffusionNumber"])
    for k, r in enumerate(rs):
        h = _load_history(Path(r["case"]))
        axes[0, 0].semilogy(h[:, 0] * 1e3, h[:, 1], color=_COLOURS[k % len(_COLOURS)],
                            label=f"D = {r['diffusionNumber']:g}: {r['measured_rate']:+.3g} 1/s")
    axes[0, 0].set_xlabel("t [ms]")
    axes[0, 0].set_ylabel(r"RMS($v$) / $u_{surface}$")
    axes[0, 0].legend(fontsize=7)
    axes[0, 0].set_title(f"raw EKT, {rs[0]['ny']} cells across, cells 4 x longer than high", fontsize=8)
    d = np.array([r["diffusionNumber"] for r in rs])
    g = np.array([r["measured_rate"] for r in rs])
    axes[0, 1].plot(d, g, "o-")
    if d.size >= 2:
        # first-order extrapolation to dt -> 0 from the two smallest steps
        i = np.argsort(d)[:2]
        g0 = g[i[0]] - d[i[0]] * (g[i[1]] - g[i[0]]) / (d[i[1]] - d[i[0]])
        axes[0, 1].plot([0.0, d[i[0]]], [g0, g[i[0]]], "k:", label=f"linear to dt = 0: {g0:.3g} 1/s")
        axes[0, 1].legend(fontsize=7)
    axes[0, 1].set_xlim(left=0.0)
    axes[0, 1].set_xlabel(r"diffusionNumber $D = \nu_{bed}\,\Delta t/\Delta y^2$")
    axes[0, 1].set_ylabel("growth rate [1/s]")
    for ax in axes[0]:
        ax.grid(True, alpha=0.3)
    return _save(fig, path)


# --------------------------------------------------------------------------------------
# The whole experiment
# --------------------------------------------------------------------------------------

def cpp_has_low_I_regularisation(repo: Path | None = None) -> bool:
    """True when the C++ granularMuI model reads ``lowIRegularisation`` (source grep)."""
    root = (repo or TUTORIAL.parents[1]) / "src" / "ektRheology"
    if not root.is_dir():
        return False
    for p in root.rglob("*.[CH]"):
        try:
            if LOW_I_KEY in p.read_text(errors="replace"):
                return True
        except OSError:
            continue
    return False


@dataclass
class RunSpec:
    """One run of the experiment: the resolution, the low-I treatment, entry overrides."""

    ny: int
    low_I: str = "none"
    entries: dict[str, Any] = field(default_factory=dict)   #: constant/experiment overrides
    group: str = "refinement"   #: "refinement" (the mesh study) or "timestep" (the dt check)

    @property
    def name(self) -> str:
        tag = "raw" if self.low_I == "none" else self.low_I
        extra = "".join(f"-{k}{v:g}" for k, v in sorted(self.entries.items()))
        return f"ny{self.ny}-{tag}{extra}"


def default_plan(resolutions: Sequence[int], regularised: bool) -> list[RunSpec]:
    """The runs of the mesh study: every resolution raw, then (when available) regularised.

    On 128 cells and more (to keep the CPU time near half an hour a run):

    - raw: a domain of 2 h instead of 4 h and 0.03 s instead of 0.05 s. The fastest growing
      wave has ``k_y ~ 2 pi/(25 dy)`` and ``k_y/k_x ~ 10``, so from 128 cells ``k_x = pi/h``
      (L = 2 h) holds it; it grows four to five times faster than on 64 cells and saturates
      (RMS v ~ 3e-4 u_surface) by 0.03 s;
    - regularised: the same 4 h and 0.05 s as on the coarser meshes (the slowest decaying
      waves are the longest), with cells 4 times longer than high (the waves that remain are
      long along the slope; checked on 64 cells, :func:`check_plan`).
    """
    def entries(n: int, low_I: str) -> dict[str, Any]:
        if n < 128:
            return {}
        return {"lengthRatio": 2, "endTime": 0.03} if low_I == "none" else {"aspectRatio": 4}

    specs = [RunSpec(n, "none", entries(n, "none")) for n in resolutions]
    if regularised:
        specs += [RunSpec(n, BARKER_GRAY, entries(n, BARKER_GRAY)) for n in resolutions]
    return specs


#: diffusion numbers of the time-step check
TIMESTEP_CHECK = (2.5, 1.25, 0.625)


def timestep_plan(ny: int = 64) -> list[RunSpec]:
    """The time-step check: raw EKT at ``ny`` cells, cells 4 times longer than high (the
    growing wave is 10 times longer along the slope than across, so this costs little
    accuracy and a quarter of the cells), ``diffusionNumber`` 2.5, 1.25 and 0.625."""
    return [RunSpec(ny, "none", {"aspectRatio": 4, "diffusionNumber": d}, group="timestep")
            for d in TIMESTEP_CHECK]


def check_plan(ny: int = 64, regularised: bool = True) -> list[RunSpec]:
    """The aspect-ratio check: the regularised run of ``ny`` cells with cells 4 times longer
    than high, to compare with the square-cell run (the raw one is the first time-step run)."""
    return [RunSpec(ny, BARKER_GRAY, {"aspectRatio": 4}, group="aspect")] if regularised else []


def prepare_run(spec: RunSpec, root: Path, tutorial: Path = TUTORIAL) -> Path:
    """A clone of the tutorial for ``spec`` under ``root``."""
    from .cases.clone import clone_case, set_entries

    case = clone_case(tutorial, root / spec.name, overwrite=True)
    set_entries(case / "constant" / "experiment", {"ny": spec.ny, **spec.entries})
    if spec.low_I != "none":
        set_entries(case / "constant" / "transportProperties",
                    {f"granularMuICoeffs/{LOW_I_KEY}": spec.low_I})
    return case


def run_case(case: Path, *, timeout: float = 4 * 3600.0) -> dict[str, Any]:
    """``./Allrun`` of a prepared case; its summary with the wall time [s] added."""
    t0 = time.perf_counter()
    proc = subprocess.run(["./Allrun"], cwd=case, capture_output=True, text=True, timeout=timeout)
    wall = time.perf_counter() - t0
    if proc.returncode != 0:
        raise RuntimeError(f"{case}/Allrun failed (exit {proc.returncode}):\n{proc.stdout[-2000:]}"
                           f"\n{proc.stderr[-2000:]}")
    summary = json.loads((case / "wellPosedness" / "summary.json").read_text())
    summary["wall_time"] = wall
    _write_atomic(case / "wellPosedness" / "summary.json", json.dumps(summary, indent=2) + "\n")
    return summary


def run_experiment(output: Path, work: Path, specs: Sequence[RunSpec], *, reuse: bool = False,
                   progress: bool = True) -> list[dict[str, Any]]:
    """Run ``specs`` one after the other (each run is serial: one core), then the figures.

    With ``reuse`` a run whose ``wellPosedness/summary.json`` exists in ``work`` is read,
    not rerun. Writes ``output/figures/wellposedness_experiment_{amplitude,rates,fields}.png``
    and ``output/figures/wellposedness_experiment.json``.
    """
    results = []
    for spec in specs:
        case = work / spec.name
        done = case / "wellPosedness" / "summary.json"
        if reuse and done.is_file():
            summary = json.loads(done.read_text())
        else:
            if progress:
                print(f"running {spec.name} in {case} ...", flush=True)
            case = prepare_run(spec, work)
            summary = run_case(case)
        summary["name"] = spec.name
        summary["group"] = spec.group
        summary["diffusionNumber"] = float(spec.entries.get("diffusionNumber",
                                                            read_experiment(case).diffusion_number))
        summary["case"] = str(case.resolve())
        results.append(summary)
        if progress:
            print(f"  {spec.name}: growth rate {summary['measured_rate']:+.4g} 1/s, "
                  f"{summary['steps']} steps, solver CPU {summary.get('cpu_time', float('nan')):.0f} s", flush=True)
    figs = output / "figures"
    figs.mkdir(parents=True, exist_ok=True)
    main_runs = [r for r in results if r["group"] == "refinement"]
    if main_runs:
        plot_amplitude(main_runs, figs / "wellposedness_experiment_amplitude.png")
        plot_rates(main_runs, figs / "wellposedness_experiment_rates.png")
        plot_fields(main_runs, figs / "wellposedness_experiment_fields.png")
    dt_runs = [r for r in results if r["group"] == "timestep"]
    if dt_runs:
        plot_timestep(dt_runs, figs / "wellposedness_experiment_timestep.png")
    _write_atomic(figs / "wellposedness_experiment.json", json.dumps(results, indent=2) + "\n")
    if progress:
        print(results_table(results))
    return results


def results_table(results: Sequence[dict[str, Any]]) -> str:
    """A markdown table of the runs."""
    rows = ["| N | cells | curve | D | I_theta | C | growth rate [1/s] | dominant wave: s, cells/wavelength | "
            "continuum rate of that wave [1/s] | steps | solver CPU [s] |",
            "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in results:
        m = r["mode"]
        rows.append(
            f"| {r['ny']} | {r['nx']} x {r['ny']} | "
            f"{'raw EKT' if r['lowIRegularisation'] == 'none' else 'Barker-Gray'} | "
            f"{r.get('diffusionNumber', float('nan')):g} | {r['I_theta']:.4f} | "
            f"{r['C']:+.4f} | {r['measured_rate']:+.3g} | {m['s']:.3f}, {m['wavelength_cells']:.1f} | "
            f"{m['frozen_coefficient_rate']:+.3g} | {r['steps']} | {r.get('cpu_time', float('nan')):.0f} |")
    return "\n".join(rows)


# --------------------------------------------------------------------------------------
# Command line
# --------------------------------------------------------------------------------------

def main(argv: Sequence[str] | None = None) -> int:
    """``python -m ektfoam.wellposedness_experiment [setup|perturb|analyse CASE | run ...]``."""
    argv = list(sys.argv[1:] if argv is None else argv)
    parser = argparse.ArgumentParser(
        prog="python -m ektfoam.wellposedness_experiment",
        description="Mesh-refinement test of the well-posedness of the mu(I) equations on a "
                    "perturbed Bagnold flow (tutorials/wellPosedness). Without a sub-command: run.")
    sub = parser.add_subparsers(dest="command")
    for name, text in (("setup", "write constant/derived (before blockMesh)"),
                       ("perturb", "write 0/U and 0/p_rgh (after blockMesh, writeCellCentres)"),
                       ("analyse", "growth of the perturbation of a finished run")):
        p = sub.add_parser(name, help=text)
        p.add_argument("case", type=Path)
    p = sub.add_parser("run", help="the whole experiment (default)")
    p.add_argument("--output", type=Path, default=Path("wellposedness-experiment"),
                   help="figures and results go to OUTPUT/figures (default %(default)s; "
                        "--output docs writes the documentation's figures)")
    p.add_argument("--work", type=Path, default=None,
                   help="folder for the runs (default: a new folder under the system temp dir)")
    p.add_argument("--resolutions", type=int, nargs="+", default=[16, 32, 64, 128],
                   help="cells across the depth (default %(default)s)")
    p.add_argument("--no-regularised", action="store_true",
                   help="skip the runs with lowIRegularisation BarkerGray")
    p.add_argument("--reuse", action="store_true",
                   help="read runs already finished in --work instead of rerunning them")
    p.add_argument("--no-timestep-check", action="store_true",
                   help="skip the time-step and aspect-ratio checks (4 runs at 64 cells, "
                        "cells 4 x longer than high)")
    if not argv or argv[0] not in ("setup", "perturb", "analyse", "run", "-h", "--help"):
        argv = ["run", *argv]
    args = parser.parse_args(argv)
    try:
        if args.command == "setup":
            d = setup_case(args.case)
            print(f"I_theta = {d['I_theta']:.6g}, u_surface = {d['uSurface']:.6g} m/s, "
                  f"nu_bed = {d['nuBed']:.6g} m2/s, C = {d['C']:.4g}, dt = {d['dtTarget']:.4g} s, "
                  f"{d['nx']} x {d['ny']} cells")
        elif args.command == "perturb":
            d = perturb_case(args.case)
            print(f"perturbation: RMS|u'| = {d['rms_u']:.3g} u_s, RMS v' = {d['rms_v']:.3g} u_s")
        elif args.command == "analyse":
            s = analyse_case(args.case)
            m = s["mode"]
            print(f"growth rate of RMS(v): {s['measured_rate']:+.6g} 1/s (fit residual "
                  f"{s['fit_residual']:.2g}); C = {s['C']:.4g} "
                  f"({'ill-posed' if s['ill_posed'] else 'well posed'}); dominant mode p = {m['p']}, "
                  f"s = {m['s']:.3f} (fastest short wave: {s['s_max']:.3f}), "
                  f"{m['wavelength_cells']:.1f} cells per wavelength; finite: {s['finite']}")
            if not s["finite"]:
                return 1
        else:
            if any(n < 4 for n in args.resolutions):
                raise ValueError(f"--resolutions {args.resolutions}: at least 4 cells across")
            regularised = not args.no_regularised
            if regularised and not cpp_has_low_I_regularisation():
                raise RuntimeError(f"the C++ model has no {LOW_I_KEY} keyword: use --no-regularised")
            if args.work is None:
                import tempfile

                work = Path(tempfile.mkdtemp(prefix="wellposedness-"))
            else:
                work = args.work
            plan = default_plan(args.resolutions, regularised)
            if not args.no_timestep_check:
                plan += timestep_plan() + check_plan(regularised=regularised)
            run_experiment(args.output, work, plan, reuse=args.reuse)
    except (OSError, ValueError, KeyError, RuntimeError) as exc:
        print(f"wellposedness_experiment: {exc}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
