"""h_stop: closed form (static-limit bifurcation) against the nonlinear solver and its limits."""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.special import j0, j1

from ektfoam.non_local import Grains, JohnsonJackson, NoSlipAdiabatic, hstop, hstop_linear, incline_continued, theta_2
from ektfoam.non_local.hstop import theta_window
from ektfoam.studies.non_local import pouliquen_fit

G07 = Grains(0.7, 0.5, 1e-3, 2500.0)
BASE = JohnsonJackson(1.0, 0.7)


def test_hstop_finite_across_the_window() -> None:
    lo, hi = theta_window(G07)
    assert (lo, hi) == pytest.approx((21.2158, 31.2111), abs=1e-3)
    t2 = theta_2(G07, BASE)
    assert t2 is not None and t2 > hi  # this base drains energy at every angle of the window
    for th in np.linspace(lo + 1e-3, hi - 1e-3, 25):
        r = hstop_linear(G07, float(th), BASE)
        assert r.status == "finite" and 0.0 < r.h_stop_d < math.inf
    # outside the window
    assert hstop_linear(G07, lo - 0.5, BASE).status == "stops"
    assert hstop_linear(G07, hi + 0.5, BASE).status == "accelerates"


def test_hstop_decreases_with_angle_and_diverges_at_theta1() -> None:
    lo, hi = theta_window(G07)
    th = np.linspace(lo + 0.01, hi - 0.01, 30)
    hs = np.array([hstop_linear(G07, float(t), BASE).h_stop_d for t in th])
    assert np.all(np.diff(hs) < 0)
    # near theta_1, h_stop ~ j0,1 / kappa with kappa^2 ~ (tan theta - mu_s): h^2 (tan - mu_s) -> const
    x = G07.mu_s + np.array([1e-3, 1e-4, 1e-5, 1e-6])
    h = [hstop_linear(G07, math.degrees(math.atan(v)), BASE).h_stop_d for v in x]
    c = np.array([hh**2 * (v - G07.mu_s) for hh, v in zip(h, x)])
    # the product converges (differences shrink like the square root of the distance)
    d = np.abs(np.diff(c))
    assert np.allclose(d[1:] / d[:-1], 10**-0.5, rtol=0.1)


def test_bessel_root_satisfies_the_base_condition() -> None:
    r = hstop_linear(G07, 25.0, BASE)
    z = r.kappa * r.h_stop_d
    assert 0 < z < 2.404825557695773
    assert j1(z) / j0(z) == pytest.approx(r.beta, rel=1e-12)


def test_solver_amplitude_vanishes_at_hstop() -> None:
    """The nonlinear branch ends at the closed-form h_stop: T_max -> 0 linearly in h - h_stop."""
    th = 25.0
    hs = hstop_linear(G07, th, BASE).h_stop
    eps = np.array([0.04, 0.08, 0.16])
    Tm = []
    prof = None
    for e in eps[::-1]:
        prof = incline_continued(G07, th, (1 + e) * hs, BASE) if prof is None else incline_continued(G07, th, (1 + e) * hs, BASE)
        Tm.append(prof.T.max())
    Tm = np.array(Tm[::-1])
    # linear extrapolation of T_max(h) to zero lands on h_stop within 2 %
    slope, icpt = np.polyfit((1 + eps) * hs, Tm, 1)
    h0 = -icpt / slope
    assert h0 == pytest.approx(hs, rel=0.02)
    assert np.max(prof.nu) < G07.nu_s


def test_no_flow_below_hstop_and_flow_above() -> None:
    hs = hstop(G07, 27.0, BASE)  # with the solver bracket
    assert hs.bracket is not None and hs.bracket[0] == pytest.approx(hs.h_stop_d)
    from ektfoam.non_local import NoSteadyFlow

    with pytest.raises(NoSteadyFlow):
        incline_continued(G07, 27.0, 0.8 * hs.h_stop, BASE)


def test_noslip_base_has_no_hstop() -> None:
    r = hstop_linear(G07, 25.0, NoSlipAdiabatic())
    assert r.status == "none" and r.h_stop == 0.0
    prof = incline_continued(G07, 25.0, 0.5 * G07.d, NoSlipAdiabatic())  # half a grain still flows
    assert prof.u_surface > 0


def test_threshold_of_the_base_map() -> None:
    """phi'(1 - e_w^2) = 8 mu^2 c1^2 nu_s^4/pi^2 separates bases with and without h_stop."""
    th = 25.0
    mu = math.tan(math.radians(th))
    e_w = 0.7
    f_c = 8 * mu**2 * G07.c1**2 * G07.nu_s**4 / math.pi**2 / (1 - e_w**2)
    above = hstop_linear(G07, th, JohnsonJackson(min(1.0, 1.02 * f_c), e_w))
    below = hstop_linear(G07, th, JohnsonJackson(0.98 * f_c, e_w))
    assert above.status == "finite" and below.status == "none"
    assert above.h_stop_d < 0.2  # h_stop -> 0 at the threshold
    # theta_2 is the same threshold read as an angle
    t2 = theta_2(G07, JohnsonJackson(f_c, e_w))
    assert t2 == pytest.approx(th, abs=1e-9)


def test_pouliquen_fit_recovers_its_own_form() -> None:
    th = np.linspace(21, 30, 15)
    t = np.tan(np.radians(th))
    A, t1, t2 = 2.0, math.tan(math.radians(20.0)), math.tan(math.radians(33.0))
    f = pouliquen_fit(th, A * (t2 - t) / (t - t1))
    assert f["A"] == pytest.approx(A, rel=1e-5)
    assert f["theta_1"] == pytest.approx(20.0, abs=1e-4) and f["theta_2"] == pytest.approx(33.0, abs=1e-4)
