"""The EKT simple-shear mapping nu <-> I <-> mu of Berzi & Vescovi (2015), forward and inverse.

Reference: Berzi & Vescovi, Phys. Fluids 27, 013302 (2015), doi:10.1063/1.4905461, Eqs. 5-9
and Table I; the equations and the numerical method are in ``docs/theory.md``.

Forward (given the volume fraction ``nu``): :meth:`EKT.inertial_number` (Eq. 9),
:meth:`EKT.stress_ratio` (Eq. 7), :meth:`EKT.correlation_length` (Eq. 8),
:meth:`EKT.shear_rate_ratio` (Eq. 6). Inverse (given the inertial number ``I``):
:meth:`EKT.mu`, :meth:`EKT.volume_fraction`, :meth:`EKT.rigidity_gap` and the exact
derivatives :meth:`EKT.dmu_dlnI`, :meth:`EKT.dalpha_dlnI`.

Numerics. With ``B = 1 + (26 (1 - e)/15)(nu - 0.49)/(0.64 - nu)`` for nu > 0.49 and
``B = 1`` below, Eqs. 6-9 reduce to ``L = B``, ``mu = mu_inf B^(-1/2)`` and
``I^2 = R / (f1 B)`` (``R = f3/f2``). The inverse is solved for ``u = ln(x/nu)``, with
``x = nu_s - nu`` the gap to shear rigidity: ``x = nu_s/(1 + e^-u)`` and ``nu = nu_s/(1 + e^u)``
are then both exact to rounding, ``ln I`` is evaluated in the log domain (no overflow or
cancellation at any I), and ``ln I(u)`` is monotone with slope 1/2 as I -> 0 and 1 as
I -> infinity. Safeguarded Newton (bracket from a construction-time table, bisection fallback)
converges in one or two steps from a cubic Hermite initial guess.
"""

from __future__ import annotations

import itertools
import math
from typing import Literal, NamedTuple

import numpy as np
import numpy.typing as npt

from . import theory
from .theory import NU_DENSE, NU_FREEZE, NU_RCP, FloatOrArray, _as_float_array, _scalar_out

__all__ = ["EKT", "EKTState"]

Side = Literal["below", "above"]


_F64 = npt.NDArray[np.float64]


class EKTState(NamedTuple):
    """Everything the inverse mapping knows at given inertial numbers (see :meth:`EKT.evaluate`)."""

    #: stress ratio s/p [-]
    mu: FloatOrArray
    #: volume fraction nu [-]
    volume_fraction: FloatOrArray
    #: nu_s - nu [-]
    rigidity_gap: FloatOrArray
    #: d mu / d ln I [-]
    dmu_dlnI: FloatOrArray
    #: d nu / d ln I [-]
    dalpha_dlnI: FloatOrArray


class _Core(NamedTuple):
    lnI: npt.NDArray[np.float64]
    B: npt.NDArray[np.float64]
    xg: npt.NDArray[np.float64]  # x g0'(nu)/g0
    xb: npt.NDArray[np.float64]  # x B'(nu)/B


class EKT:
    r"""Extended kinetic theory in simple shear for one material (Berzi & Vescovi 2015).

    Parameters
    ----------
    e_n : float
        Normal coefficient of restitution [-], in (0, 1].
    mu_p : float
        Interparticle friction coefficient [-], finite, >= 0. Together they must give an
        effective restitution ``e = e_n - 1.5 mu_p exp(-3 mu_p)`` in (0, 1); ``e = 1``
        (``e_n = 1``, ``mu_p = 0``) is refused: no dissipation, no steady shear.

    Attributes
    ----------
    e_n, mu_p : float
        The material [-].
    e : float
        Effective restitution [-].
    nu_s : float
        Shear rigidity (Fig. 2 fit) [-]: I = 0.
    J : float
        Table I coefficient [-].
    R : float
        ``f3/f2 = 15 (1 - e^2)/(2 J)`` [-].
    mu_s : float
        Yield stress ratio, Eq. 7 at nu = nu_s [-]: ``mu(0)``.
    mu_inf : float
        Constant stress ratio of the classic-kinetic-theory branch nu <= 0.49 (L = 1),
        ``(f2 f3)^(1/2)/f1 = [4 J/(5 sqrt(pi)(1 + e_n))] R^(1/2)`` [-].
    I_freeze : float
        ``I(nu = 0.49)`` [-]: above it mu = mu_inf and L = 1; mu and nu have a slope jump here.
    I_dense : float
        ``I(nu = 0.4)`` [-]: end of the dense branch. Beyond it the Table I formulas are
        continued as they stand (f = 1, Carnahan-Starling g0): finite, mu = mu_inf,
        nu ~ 1/I, but an extrapolation (the streaming stresses are neglected).
    gap_coefficient : float
        ``c`` of ``nu_s - nu = c I^2 + O(I^4)``: ``c = 4 (1 + e_n) nu_s^2 B(nu_s) / R`` [-].
    mu_coefficient : float
        ``b`` of ``mu - mu_s = b I^2 + O(I^4)``: ``b = c mu_s B'(nu_s)/(2 B(nu_s))`` [-].

    Raises
    ------
    ValueError
        Parameters outside the legal ranges (the message names the parameter, its value
        and the legal range).

    References
    ----------
    Berzi & Vescovi (2015), Phys. Fluids 27, 013302, doi:10.1063/1.4905461.

    Examples
    --------
    The yield stress ratios quoted in the paper (Fig. 6) at e_n = 0.7:

    >>> round(EKT(0.7, 0.0).mu_s, 4), round(EKT(0.7, 0.5).mu_s, 4)
    (0.1144, 0.3882)
    >>> m = EKT(0.7, 0.5)
    >>> float(m.volume_fraction(0.0)) == m.nu_s, float(m.mu(0.0)) == m.mu_s
    (True, True)
    """

    #: guess-table nodes per unit of u = ln(x/nu) (stage 1) and per unit of s = ln I (stage 2)
    _NODES_PER_UNIT = 64
    #: u range of the guess table (x ~ 1e-31 ... nu ~ 1e-18); outside, the asymptotes seed Newton
    _U_LO = -70.0
    _U_HI = 40.0

    def __init__(self, e_n: float, mu_p: float) -> None:
        en, mp, e = theory.check_material(e_n, mu_p)
        self.e_n: float = en
        self.mu_p: float = mp
        self.e: float = e
        self.nu_s: float = float(theory.shear_rigidity(mp))
        self.J: float = float(theory.J(en))
        c1, c2, _c3, _ = (float(c) for c in theory.nuG_coefficients(en, mp))
        self.R: float = float(theory.dissipation_ratio(en, mp))
        #: f2/f1 = 4 J/(5 sqrt(pi)(1 + e_n))
        self._K = c2 / c1
        self.mu_inf: float = self._K * math.sqrt(self.R)
        self._a = float(theory.correlation_coefficient(e))
        self._lnR = math.log(self.R)
        self._ln2f = math.log(c1)
        self._lnnus = math.log(self.nu_s)
        self._rcp_gap = NU_RCP - self.nu_s  # exact (Sterbenz)
        self._freeze_gap = self.nu_s - NU_FREEZE
        B_s = 1.0 + self._a * (self.nu_s - NU_FREEZE) / (NU_RCP - self.nu_s)
        Bp_s = (NU_RCP - NU_FREEZE) * self._a / (NU_RCP - self.nu_s) ** 2
        self.mu_s: float = self.mu_inf / math.sqrt(B_s)
        self.gap_coefficient: float = 4.0 * (1.0 + en) * self.nu_s**2 * B_s / self.R
        self.mu_coefficient: float = self.gap_coefficient * 0.5 * self.mu_s * Bp_s / B_s
        self.I_freeze: float = float(self.inertial_number(NU_FREEZE))
        self.I_dense: float = float(self.inertial_number(NU_DENSE))
        self._s_freeze = math.log(self.I_freeze)
        self._build_guess_table()

    def __repr__(self) -> str:
        return f"EKT(e_n={self.e_n!r}, mu_p={self.mu_p!r})"

    # ------------------------------------------------------------------ kernel
    def _core(
        self,
        x: npt.NDArray[np.float64],
        nu: npt.NDArray[np.float64],
        lnx: npt.NDArray[np.float64],
        lnnu: npt.NDArray[np.float64],
        rigid: npt.NDArray[np.bool_],
    ) -> _Core:
        """ln I and the log-derivative pieces at consistent (x, nu, ln x, ln nu).

        ``rigid`` selects the nu > 0.49 branch (L = B > 1). No 1/x appears anywhere, so x may
        be 0 or subnormal (``ln x`` carries the magnitude).
        """
        N, xg = theory._xg0_and_slope(x, self.nu_s)  # x g0 and x g0'/g0
        # nu - 0.49 and 0.64 - nu from the gap: 0.64 - nu_s is small (0.004 at mu_p = 0), and
        # forming it from the rounded nu would cost ~160 ulps of B
        den = self._rcp_gap + x
        # B >= 1 on the rigid branch (max guards a one-sided evaluation a rounding below 0.49)
        B = np.where(rigid, np.maximum(1.0 + self._a * (self._freeze_gap - x) / den, 1.0), 1.0)
        Bp = np.where(rigid, (NU_RCP - NU_FREEZE) * self._a / (den * den), 0.0)
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            lng0 = np.log(N) - lnx
            lnI = 0.5 * (self._lnR - self._ln2f - 2.0 * lnnu - lng0 - np.log(B))
        xb = x * Bp / B
        return _Core(lnI, B, xg, xb)

    def _from_u(
        self, u: npt.NDArray[np.float64]
    ) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64]]:
        """(x, nu, ln x, ln nu) from u = ln(x/nu), each to rounding.

        ``x = nu_s/(1 + e^-u)``, ``nu = nu_s/(1 + e^u)``, with ``q = e^-|u|`` so nothing overflows.
        """
        q = np.exp(-np.abs(u))
        l1 = np.log1p(q)
        neg = u <= 0.0
        big = self.nu_s / (1.0 + q)
        small = big * q
        x = np.where(neg, small, big)
        nu = np.where(neg, big, small)
        lnx = self._lnnus - l1 + np.minimum(u, 0.0)
        lnnu = self._lnnus - l1 - np.maximum(u, 0.0)
        return x, nu, lnx, lnnu

    def _slope_u(self, c: _Core, x: npt.NDArray[np.float64], nu: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
        """d ln I / d u = 0.5 (2 x + nu (x g0'/g0 + x B'/B)) / nu_s (> 0)."""
        return 0.5 * (2.0 * x + nu * (c.xg + c.xb)) / self.nu_s

    # ------------------------------------------------------------------ guess table
    def _interval_slopes(self, u: npt.NDArray[np.float64]) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]:
        """d ln I/du at both ends of each interval of the sorted nodes ``u``, with the interval's branch.

        The kink at nu = 0.49 sits on a node, so each interval is smooth and a node shared by
        two intervals gets the one-sided slope of each.
        """
        x, nu, lnx, lnnu = self._from_u(u)
        rig = self._from_u(0.5 * (u[:-1] + u[1:]))[1] > NU_FREEZE
        out = []
        for idx in (slice(0, -1), slice(1, None)):
            xx, nn, lx, ln_ = x[idx], nu[idx], lnx[idx], lnnu[idx]
            out.append(self._slope_u(self._core(xx, nn, lx, ln_, rig), xx, nn))
        return out[0], out[1]

    def _build_guess_table(self) -> None:
        """Cubic Hermite table of u(ln I) for Newton's initial guesses and brackets.

        Stage 1: nodes uniform in u (segments split at u(0.49), u(0.4)), used only to solve
        stage 2: nodes uniform in s = ln I per segment [s_lo, s(0.49)], [s(0.49), s(0.4)],
        [s(0.4), s_hi], so that the lookup is O(1) (no search).
        """
        u49 = math.log((self.nu_s - NU_FREEZE) / NU_FREEZE)
        u40 = math.log((self.nu_s - NU_DENSE) / NU_DENSE)
        pieces = []
        for a, b in ((self._U_LO, u49), (u49, u40), (u40, self._U_HI)):
            n = max(2, math.ceil((b - a) * self._NODES_PER_UNIT))
            pieces.append(np.linspace(a, b, n + 1)[:-1])
        u = np.concatenate([*pieces, np.array([self._U_HI])])
        x, nu, lnx, lnnu = self._from_u(u)
        s_node = self._core(x, nu, lnx, lnnu, nu > NU_FREEZE).lnI
        sl0, sl1 = self._interval_slopes(u)
        if not (np.all(np.diff(s_node) > 0) and np.all(sl0 > 0) and np.all(sl1 > 0)):
            raise RuntimeError(f"{self!r}: ln I(u) is not increasing on the guess table (internal error)")
        # Newton acceptance: after a step of size d the error is <= M d^2 with
        # M = max |(d2 lnI/du2) / (2 d lnI/du)|, estimated on the table with a safety factor 4.
        curv = np.abs((sl1 - sl0) / np.diff(u)) / (2.0 * np.minimum(sl0, sl1))
        M = 4.0 * max(float(np.max(curv)), 0.05)
        self._accept_step = math.sqrt(2e-17 / M)
        self._uniform = False
        self._tab_u, self._tab_s, self._tab_m0, self._tab_m1 = u, s_node, 1.0 / sl0, 1.0 / sl1

        # stage 2
        cuts = [float(s_node[0]), self._s_freeze, math.log(self.I_dense), float(s_node[-1])]
        s_list, n_list = [], []
        for a, b in itertools.pairwise(cuts):
            n = max(2, math.ceil((b - a) * self._NODES_PER_UNIT))
            s_list.append(a + (b - a) * np.arange(n) / n)
            n_list.append(n)
        s2 = np.concatenate([*s_list, np.array([cuts[-1]])])
        u2 = self._solve(s2)
        k49 = n_list[0]
        u2[k49] = u49  # the kink node exactly at nu = 0.49 (to rounding)
        sl0, sl1 = self._interval_slopes(u2)
        self._seg_s0 = np.array(cuts[:3])
        self._seg_h = np.array([(b - a) / n for a, b, n in zip(cuts[:-1], cuts[1:], n_list)])
        self._seg_n = np.array(n_list)
        self._seg_off = np.concatenate([[0], np.cumsum(n_list)[:-1]])
        self._tab_u, self._tab_s, self._tab_m0, self._tab_m1 = u2, s2, 1.0 / sl0, 1.0 / sl1
        self._uniform = True

    def _guess(
        self, s: npt.NDArray[np.float64]
    ) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64]]:
        """Initial guess and bracket (lo, hi) for u at targets s = ln I."""
        tu, ts = self._tab_u, self._tab_s
        if self._uniform:
            seg = (s >= self._seg_s0[1]).astype(np.intp) + (s >= self._seg_s0[2])
            j = np.floor((s - self._seg_s0[seg]) / self._seg_h[seg])
            k = np.clip(j, 0, self._seg_n[seg] - 1).astype(np.intp) + self._seg_off[seg]
        else:
            k = np.clip(np.searchsorted(ts, s, side="right") - 1, 0, len(tu) - 2)
        s0, s1 = ts[k], ts[k + 1]
        u0, u1 = tu[k], tu[k + 1]
        h = s1 - s0
        t = (s - s0) / h
        t1 = 1.0 - t
        ug = (
            (1.0 + 2.0 * t) * t1 * t1 * u0
            + t * t * (3.0 - 2.0 * t) * u1
            + h * (t * t1 * t1 * self._tab_m0[k] - t * t * t1 * self._tab_m1[k])
        )
        lo, hi = u0 - 1e-12, u1 + 1e-12
        below = s < ts[0]
        if below.any():  # x < 1e-30: d ln I/du = 1/2 to ~1e-30
            ug[below] = tu[0] + 2.0 * (s[below] - ts[0])
            lo[below] = ug[below] - 1.0
            hi[below] = np.minimum(ug[below] + 1.0, tu[0])
        above = s > ts[-1]
        if above.any():  # nu < 1e-17: d ln I/du = 1 to ~1e-17
            ug[above] = tu[-1] + (s[above] - ts[-1])
            lo[above] = np.maximum(ug[above] - 1.0, tu[-1])
            hi[above] = ug[above] + 1.0
        np.clip(ug, lo, hi, out=ug)
        return ug, lo, hi

    # ------------------------------------------------------------------ inverse solve
    def _solve(self, s: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
        """u = ln(x/nu) with ln I(u) = s for finite s (1-D array)."""
        u, lo, hi = self._guess(s)
        act = np.arange(s.size)
        ua, la, ha, sa = u, lo, hi, s
        for _ in range(80):
            x, nu, lnx, lnnu = self._from_u(ua)
            c = self._core(x, nu, lnx, lnnu, nu > NU_FREEZE)
            r = c.lnI - sa
            slope = self._slope_u(c, x, nu)
            pos = r > 0.0
            ha = np.where(pos, ua, ha)
            la = np.where(pos, la, ua)
            un = ua - r / slope
            bis = (un < la) | (un > ha)  # Newton left the bracket: bisect
            un = np.where(bis, 0.5 * (la + ha), un)
            step = np.abs(un - ua)
            done = (r == 0.0) | ((step <= self._accept_step) & ~bis) | (ha - la <= 4e-16 * (1.0 + np.abs(ua)))
            ua = np.where(r == 0.0, ua, un)
            u[act] = ua
            keep = ~done
            if not keep.any():
                return u
            act, ua, la, ha, sa = act[keep], ua[keep], la[keep], ha[keep], sa[keep]
        raise RuntimeError(
            f"{self!r}: inverse mapping did not converge for I = {np.exp(sa[:3])} (internal error, please report)"
        )

    def _inverse(self, I: npt.ArrayLike) -> tuple[tuple[int, ...], _F64, _F64, _F64, _F64, _F64]:
        """(shape, x, nu, lnx, lnnu, s) for validated I (flattened arrays)."""
        Ia = _as_float_array("I", I)
        bad = Ia < 0.0
        if bad.any():
            raise ValueError(f"I = {float(Ia[bad].flat[0])!r} is outside the legal range [0, inf] (inertial number)")
        flat = Ia.ravel()
        with np.errstate(divide="ignore"):
            s = np.log(flat)
        x = np.empty_like(flat)
        nu = np.empty_like(flat)
        lnx = np.empty_like(flat)
        lnnu = np.empty_like(flat)
        zero = flat == 0.0
        inf = np.isinf(flat)
        x[zero], nu[zero], lnx[zero], lnnu[zero] = 0.0, self.nu_s, -np.inf, self._lnnus
        x[inf], nu[inf], lnx[inf], lnnu[inf] = self.nu_s, 0.0, self._lnnus, -np.inf
        reg = ~(zero | inf)
        if reg.any():
            u = self._solve(s[reg])
            x[reg], nu[reg], lnx[reg], lnnu[reg] = self._from_u(u)
        return Ia.shape, x, nu, lnx, lnnu, s

    def _rigid(self, nu: npt.NDArray[np.float64], s: npt.NDArray[np.float64], side: str) -> npt.NDArray[np.bool_]:
        if side not in ("below", "above"):
            raise ValueError(f"side = {side!r} must be 'below' or 'above' (one-sided limit at I_freeze)")
        rigid = nu > NU_FREEZE
        at = np.abs(s - self._s_freeze) <= 1e-14
        if at.any():
            rigid = np.where(at, side == "below", rigid)
        return rigid

    def evaluate(self, I: npt.ArrayLike, *, side: Side = "below") -> EKTState:
        """All inverse quantities at ``I`` from one solve.

        Parameters
        ----------
        I : array_like
            Inertial number [-], in [0, inf].
        side : {'below', 'above'}
            Which one-sided derivative is returned where I equals ``I_freeze`` (to 1e-14
            relative), where mu and nu have a slope jump: the limit from ``I < I_freeze``
            (``'below'``, default) or from ``I > I_freeze``.

        Returns
        -------
        EKTState
            ``(mu, volume_fraction, rigidity_gap, dmu_dlnI, dalpha_dlnI)``.
        """
        shape, x, nu, lnx, lnnu, s = self._inverse(I)
        rigid = self._rigid(nu, s, side)
        c = self._core(x, nu, lnx, lnnu, rigid)
        mu = self.mu_inf / np.sqrt(c.B)
        with np.errstate(invalid="ignore"):
            # S x nu with S = d ln(f1 B)/d nu; finite and > 0 everywhere (2 x + nu at the ends)
            xsn = 2.0 * x + nu * (c.xg + c.xb)
            dal = -2.0 * x * nu / xsn
            dmu = mu * c.xb * nu / xsn
        dal = np.where(np.isfinite(dal), dal, 0.0) + 0.0  # + 0.0: no -0.0 at I = 0
        dmu = np.where(np.isfinite(dmu), dmu, 0.0)

        def out(a: npt.NDArray[np.float64]) -> FloatOrArray:
            return _scalar_out(a.reshape(shape))

        return EKTState(out(mu), out(nu), out(x), out(dmu), out(dal))

    def mu(self, I: npt.ArrayLike) -> FloatOrArray:
        r"""Stress ratio mu = s/p at inertial number I (Eqs. 7 and 9 inverted).

        .. math::

            \mu(I) = \mu_\infty B(\nu(I))^{-1/2}, \qquad
            B = 1 + \frac{26 (1 - e)}{15} \frac{\nu - 0.49}{0.64 - \nu} \;(\nu > 0.49),
            \quad B = 1 \;(\nu \le 0.49)

        Parameters
        ----------
        I : array_like
            Inertial number ``gammaDot d / sqrt(p / rho_p)`` [-], in [0, inf]. 0 gives mu_s
            exactly, inf gives mu_inf.

        Returns
        -------
        float or ndarray
            mu [-], non-decreasing in I.

        Raises
        ------
        ValueError
            I negative, NaN, or not a real number.

        References
        ----------
        Berzi & Vescovi (2015), Eqs. 7, 9 and Fig. 7, doi:10.1063/1.4905461.

        Examples
        --------
        >>> m = EKT(0.7, 0.0)
        >>> float(m.mu(0.0)) == m.mu_s, float(m.mu(np.inf)) == m.mu_inf
        (True, True)
        """
        shape, x, nu, _lnx, _lnnu, _s = self._inverse(I)
        rigid = nu > NU_FREEZE
        # B >= 1: a nu one rounding above 0.49 must not give mu > mu_inf (as in _core)
        B = np.where(rigid, np.maximum(1.0 + self._a * (self._freeze_gap - x) / (self._rcp_gap + x), 1.0), 1.0)
        return _scalar_out((self.mu_inf / np.sqrt(B)).reshape(shape))

    def volume_fraction(self, I: npt.ArrayLike) -> FloatOrArray:
        """Volume fraction nu at inertial number I (Eq. 9 inverted).

        Parameters
        ----------
        I : array_like
            Inertial number [-], in [0, inf]. 0 gives nu_s exactly, inf gives 0.

        Returns
        -------
        float or ndarray
            nu [-], decreasing in I; ~ sqrt(R/(2 (1 + e_n)))/I as I -> inf (extrapolation of
            the dense-limit formulas beyond ``I_dense``).

        Raises
        ------
        ValueError
            I negative, NaN, or not a real number.

        References
        ----------
        Berzi & Vescovi (2015), Eq. 9 and Fig. 8, doi:10.1063/1.4905461.

        Examples
        --------
        >>> m = EKT(0.7, 0.5)
        >>> bool(abs(m.volume_fraction(m.I_freeze) - 0.49) < 1e-15)
        True
        """
        shape, _x, nu, *_ = self._inverse(I)
        return _scalar_out(nu.reshape(shape))

    def rigidity_gap(self, I: npt.ArrayLike) -> FloatOrArray:
        """Gap to shear rigidity ``nu_s - nu(I)``, accurate to rounding even as I -> 0.

        Parameters
        ----------
        I : array_like
            Inertial number [-], in [0, inf].

        Returns
        -------
        float or ndarray
            ``nu_s - nu`` [-]; ``~ c I^2`` (``c`` = :attr:`gap_coefficient`) as I -> 0.

        Raises
        ------
        ValueError
            I negative, NaN, or not a real number.

        References
        ----------
        Berzi & Vescovi (2015), Eq. 9, doi:10.1063/1.4905461.

        Examples
        --------
        >>> m = EKT(0.7, 0.0)
        >>> bool(abs(m.rigidity_gap(1e-12) / (m.gap_coefficient * 1e-24) - 1) < 1e-12)
        True
        """
        shape, x, *_ = self._inverse(I)
        return _scalar_out(x.reshape(shape))

    def dmu_dlnI(self, I: npt.ArrayLike, *, side: Side = "below") -> FloatOrArray:
        r"""Exact derivative d mu / d ln I (from the chain rule, not finite differences).

        .. math::

            \frac{d\mu}{d\ln I} = \mu \frac{B'/B}{(\ln f_1)' + B'/B}, \qquad
            (\cdot)' = \frac{d}{d\nu}

        Zero for I > I_freeze (mu constant). At ``I = I_freeze`` it jumps: ``side`` picks the
        one-sided limit (see :meth:`evaluate`).

        Parameters
        ----------
        I : array_like
            Inertial number [-], in [0, inf].
        side : {'below', 'above'}
            One-sided limit at I_freeze.

        Returns
        -------
        float or ndarray
            d mu / d ln I [-], >= 0; ~ 2 b I^2 as I -> 0.

        References
        ----------
        Berzi & Vescovi (2015), Eqs. 7, 9, doi:10.1063/1.4905461.

        Examples
        --------
        >>> m = EKT(0.7, 0.5)
        >>> float(m.dmu_dlnI(m.I_freeze, side="above"))
        0.0
        """
        return self.evaluate(I, side=side).dmu_dlnI

    def dalpha_dlnI(self, I: npt.ArrayLike, *, side: Side = "below") -> FloatOrArray:
        r"""Exact derivative d nu / d ln I of the volume fraction.

        .. math::

            \frac{d\nu}{d\ln I} = \frac{-2}{(\ln f_1)' + B'/B}

        Parameters
        ----------
        I : array_like
            Inertial number [-], in [0, inf].
        side : {'below', 'above'}
            One-sided limit at I_freeze (the slope jumps there with B').

        Returns
        -------
        float or ndarray
            d nu / d ln I [-], <= 0; ~ -2 c I^2 as I -> 0.

        References
        ----------
        Berzi & Vescovi (2015), Eq. 9, doi:10.1063/1.4905461.

        Examples
        --------
        >>> float(EKT(0.7, 0.5).dalpha_dlnI(0.0))
        0.0
        """
        return self.evaluate(I, side=side).dalpha_dlnI

    # ------------------------------------------------------------------ forward (given nu)
    def _check_nu(self, nu: npt.ArrayLike) -> npt.NDArray[np.float64]:
        nua = _as_float_array("nu", nu)
        bad = (nua < 0.0) | (nua > self.nu_s)
        if bad.any():
            raise ValueError(
                f"nu = {float(nua[bad].flat[0])!r} is outside the legal range [0, nu_s = {self.nu_s!r}] "
                "(volume fraction)"
            )
        return nua

    def _forward_lnI(self, x: npt.NDArray[np.float64], nu: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
        with np.errstate(divide="ignore"):
            lnx, lnnu = np.log(x), np.log(nu)
        return self._core(x, nu, lnx, lnnu, nu > NU_FREEZE).lnI

    def inertial_number(self, nu: npt.ArrayLike) -> FloatOrArray:
        r"""Inertial number I = gammaDot d / (p/rho_p)^1/2 at volume fraction nu (Eq. 9).

        .. math::

            I = f_1^{-1/2} \left(\frac{R}{L^*}\right)^{1/3} \; (\nu > 0.49), \qquad
            I = f_1^{-1/2} R^{1/2} \; (\nu \le 0.49)

        Evaluated in the log domain as ``I = [R/(f1 B)]^(1/2)``; the gap ``nu_s - nu`` is
        formed exactly (Sterbenz) and passed to the gap kernels.

        Parameters
        ----------
        nu : array_like
            Volume fraction [-], in [0, nu_s]; nu_s gives 0, 0 gives inf.

        Returns
        -------
        float or ndarray
            I [-].

        References
        ----------
        Berzi & Vescovi (2015), Eq. 9, doi:10.1063/1.4905461.

        Examples
        --------
        >>> m = EKT(0.7, 0.0)
        >>> float(m.inertial_number(m.nu_s)), float(m.inertial_number(0.0))
        (0.0, inf)
        """
        nua = self._check_nu(nu)
        with np.errstate(over="ignore"):  # nu below ~1e-308: I beyond the largest double is inf
            return _scalar_out(np.exp(self._forward_lnI(self.nu_s - nua, nua)))

    def inertial_number_from_gap(self, gap: npt.ArrayLike) -> FloatOrArray:
        """Inertial number (Eq. 9) from the gap ``x = nu_s - nu``: the I -> 0 form of :meth:`inertial_number`.

        Parameters
        ----------
        gap : array_like
            ``nu_s - nu`` [-], in [0, nu_s].

        Returns
        -------
        float or ndarray
            I [-]; ``~ (x/c)^(1/2)`` as x -> 0.

        References
        ----------
        Berzi & Vescovi (2015), Eq. 9, doi:10.1063/1.4905461.

        Examples
        --------
        >>> m = EKT(0.7, 0.0)
        >>> bool(abs(m.inertial_number_from_gap(1e-300) / (1e-300 / m.gap_coefficient) ** 0.5 - 1) < 1e-14)
        True
        """
        xa = _as_float_array("gap", gap)
        bad = (xa < 0.0) | (xa > self.nu_s)
        if bad.any():
            raise ValueError(
                f"gap = {float(xa[bad].flat[0])!r} is outside the legal range [0, nu_s = {self.nu_s!r}] "
                "(gap = nu_s - nu)"
            )
        with np.errstate(over="ignore"):  # nu_s - gap below ~1e-308: I = inf
            return _scalar_out(np.exp(self._forward_lnI(xa, self.nu_s - xa)))

    def _Lstar_terms(self, nua: npt.NDArray[np.float64]) -> tuple[npt.NDArray[np.bool_], npt.NDArray[np.float64]]:
        """(mask nu > 0.49, L* there from theory.L_star; 1 elsewhere as placeholder)."""
        rigid = nua > NU_FREEZE
        Ls = np.ones_like(nua)
        if rigid.any():
            Ls[rigid] = theory.L_star(nua[rigid], self.e_n, self.mu_p)
        return rigid, Ls

    def stress_ratio(self, nu: npt.ArrayLike) -> FloatOrArray:
        r"""Stress ratio s/p at volume fraction nu in simple shear (Eq. 7; constant for nu <= 0.49).

        .. math::

            \frac{s}{p} = \frac{4 J}{5 \sqrt{\pi} (1 + e_n)} R^{1/3} L^{*\,-1/3} \; (\nu > 0.49),
            \qquad \frac{s}{p} = \frac{(f_2 f_3)^{1/2}}{f_1} = \mu_\infty \; (\nu \le 0.49)

        Parameters
        ----------
        nu : array_like
            Volume fraction [-], in [0, nu_s].

        Returns
        -------
        float or ndarray
            s/p [-]; mu_s at nu_s.

        References
        ----------
        Berzi & Vescovi (2015), Eq. 7, doi:10.1063/1.4905461.

        Examples
        --------
        >>> m = EKT(0.7, 0.0)
        >>> bool(abs(m.stress_ratio(m.nu_s) - m.mu_s) < 1e-15)
        True
        """
        nua = self._check_nu(nu)
        rigid, Ls = self._Lstar_terms(nua)
        out = np.where(rigid, self._K * self.R ** (1.0 / 3.0) * Ls ** (-1.0 / 3.0), self.mu_inf)
        return _scalar_out(out)

    def correlation_length(self, nu: npt.ArrayLike) -> FloatOrArray:
        r"""Correlation length L in simple shear (Eq. 8; L = 1 for nu <= 0.49).

        .. math::

            L = R^{1/3} L^{*\,2/3} \; (\nu > 0.49), \qquad L = 1 \; (\nu \le 0.49)

        Parameters
        ----------
        nu : array_like
            Volume fraction [-], in [0, nu_s].

        Returns
        -------
        float or ndarray
            L [d] (grain diameters), >= 1, singular only at nu_rcp = 0.64 > nu_s.

        References
        ----------
        Berzi & Vescovi (2015), Eqs. 5, 8 and Fig. 5, doi:10.1063/1.4905461.

        Examples
        --------
        >>> float(EKT(0.7, 0.0).correlation_length(0.3))
        1.0
        """
        nua = self._check_nu(nu)
        rigid, Ls = self._Lstar_terms(nua)
        return _scalar_out(np.where(rigid, self.R ** (1.0 / 3.0) * Ls ** (2.0 / 3.0), 1.0))

    def shear_rate_ratio(self, nu: npt.ArrayLike) -> FloatOrArray:
        r"""gammaDot d / T^1/2 in simple shear (Eq. 6; from L = 1 for nu <= 0.49).

        .. math::

            \frac{\dot\gamma}{T^{1/2}} = \left(\frac{R}{L^*}\right)^{1/3} \; (\nu > 0.49),
            \qquad \frac{\dot\gamma}{T^{1/2}} = R^{1/2} \; (\nu \le 0.49)

        Parameters
        ----------
        nu : array_like
            Volume fraction [-], in [0, nu_s].

        Returns
        -------
        float or ndarray
            gammaDot d / T^1/2 [-].

        References
        ----------
        Berzi & Vescovi (2015), Eq. 6, doi:10.1063/1.4905461.

        Examples
        --------
        >>> m = EKT(0.7, 0.0)
        >>> bool(float(m.shear_rate_ratio(0.2)) == m.R ** 0.5)
        True
        """
        nua = self._check_nu(nu)
        rigid, Ls = self._Lstar_terms(nua)
        return _scalar_out(np.where(rigid, (self.R / Ls) ** (1.0 / 3.0), math.sqrt(self.R)))
