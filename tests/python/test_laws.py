"""Jop-Forterre-Pouliquen law and its fit to the EKT curve (ektfoam.laws).

Independent facts: the law's closed-form values (mu(0), mu(I_0), mu(inf)); a fit to data made by
the law itself must return its parameters; the reported maximum error must agree with an
evaluation on a different, denser grid made here.
"""
from __future__ import annotations

import math

import numpy as np
import pytest

from ektfoam import EKT
from ektfoam.laws import JopFit, JopForterrePouliquen, check_I_range, fit_jop


def test_law_values():
    law = JopForterrePouliquen(0.38, 0.64, 0.279)
    assert law.mu(0.0) == 0.38
    assert law.mu(np.inf) == 0.64
    assert law.mu(0.279) == pytest.approx(0.51, rel=1e-15)
    assert law.mu(1e-300) == 0.38
    I = np.geomspace(1e-8, 1e8, 500)
    mu = law.mu(I)
    assert np.all(np.diff(mu) > 0) and np.all((mu > 0.38) & (mu < 0.64))
    assert np.asarray(law.mu([[0.1, 0.2]])).shape == (1, 2)


def test_law_derivative_against_differences():
    law = JopForterrePouliquen(0.38, 0.64, 0.279)
    s = np.log(np.geomspace(1e-4, 1e2, 40))
    h = 1e-4
    d = (law.mu(np.exp(s + h)) - law.mu(np.exp(s - h))) / (2 * h)
    assert np.allclose(law.dmu_dlnI(np.exp(s)), d, rtol=1e-7, atol=0)
    assert law.dmu_dlnI(0.0) == 0.0 and law.dmu_dlnI(np.inf) == 0.0
    # maximum of (mu_2 - mu_s) t (1 - t) at I = I_0: (mu_2 - mu_s)/4
    assert law.dmu_dlnI(0.279) == pytest.approx(0.26 / 4, rel=1e-15)


@pytest.mark.parametrize(
    "args, name",
    [
        ((0.0, 0.64, 0.279), "mu_s"),
        ((-0.1, 0.64, 0.279), "mu_s"),
        ((0.38, 0.38, 0.279), "mu_2"),
        ((0.38, 0.2, 0.279), "mu_2"),
        ((0.38, 0.64, 0.0), "I_0"),
        ((0.38, 0.64, float("nan")), "I_0"),
        ((0.38, float("inf"), 0.279), "mu_2"),
        ((True, 0.64, 0.279), "mu_s"),
        ((0.38, "0.64", 0.279), "mu_2"),
    ],
)
def test_law_rejects(args, name):
    with pytest.raises(ValueError, match=name):
        JopForterrePouliquen(*args)


@pytest.mark.parametrize("bad", [-0.1, np.nan, "x", True])
def test_law_rejects_bad_I(bad):
    with pytest.raises(ValueError, match="I"):
        JopForterrePouliquen(0.38, 0.64, 0.279).mu(bad)


class _LawAsCurve:
    def __init__(self, law):
        self.mu = law.mu


def test_fit_recovers_a_law_from_its_own_values():
    true = JopForterrePouliquen(0.38, 0.64, 0.279)
    fit = fit_jop(_LawAsCurve(true), 1e-4, 10.0)
    assert isinstance(fit, JopFit)
    assert fit.mu_s == pytest.approx(0.38, rel=1e-8)
    assert fit.mu_2 == pytest.approx(0.64, rel=1e-8)
    assert fit.I_0 == pytest.approx(0.279, rel=1e-8)
    assert fit.max_rel_error < 1e-9
    assert isinstance(fit.law(), JopForterrePouliquen)


@pytest.mark.parametrize("mu_p, rng", [(0.0, (1e-3, 0.5)), (0.5, (1e-2, 0.8)), (0.5, (1e-6, 10.0))])
def test_fit_error_is_honest(mu_p, rng):
    """The reported max error agrees with a denser, different grid evaluated here."""
    m = EKT(0.7, mu_p)
    fit = fit_jop(m, *rng)
    lo, hi = rng
    I = np.exp(np.random.default_rng(3).uniform(math.log(lo), math.log(hi), 200_000))
    I = np.concatenate([I, [lo, hi]])
    law_mu = fit.mu_s + (fit.mu_2 - fit.mu_s) * I / (fit.I_0 + I)  # the law written out here
    mine = float(np.max(np.abs(law_mu / m.mu(I) - 1)))
    assert mine <= fit.max_rel_error * (1 + 1e-3)
    assert mine >= fit.max_rel_error * (1 - 1e-2)
    assert lo <= fit.I_at_max <= hi
    # the fit is a least-squares optimum: worse than itself, better than a constant or a nudged law
    const = float(np.max(np.abs(np.median(m.mu(I)) / m.mu(I) - 1)))
    assert fit.max_rel_error < const
    s = np.geomspace(lo, hi, 400)
    law = fit.law()

    def rms(mu):
        return float(np.sqrt(np.mean((mu / m.mu(s) - 1) ** 2)))

    base = rms(law.mu(s))
    for k, f in ((0, 1.001), (1, 1.001), (2, 1.01)):
        p = [fit.mu_s, fit.mu_2, fit.I_0]
        p[k] *= f
        if p[1] > p[0]:
            assert rms(JopForterrePouliquen(*p).mu(s)) >= base


@pytest.mark.parametrize(
    "rng, name",
    [((0.0, 1.0), "I_min"), ((-1.0, 1.0), "I_min"), ((1e-3, np.inf), "I_max"), ((1.0, 0.5), "I_max"),
     ((np.nan, 1.0), "I_min"), ((True, 1.0), "I_min"), ((1e-3, "1"), "I_max"), ((1e-3, 1e-3), "I_max")],
)
def test_fit_rejects_bad_ranges(rng, name):
    with pytest.raises(ValueError, match=name):
        fit_jop(EKT(0.7, 0.5), *rng)
    with pytest.raises(ValueError, match=name):
        check_I_range(*rng)


def test_fit_rejects_bad_counts():
    m = EKT(0.7, 0.5)
    with pytest.raises(ValueError, match="n_fit"):
        fit_jop(m, 1e-3, 1, n_fit=3)
    with pytest.raises(ValueError, match="n_check"):
        fit_jop(m, 1e-3, 1, n_check=2.5)


def test_fit_jop_warns_when_it_degenerates():
    """Issue 17: EKT(0.7, 0.5) on [1e-3, 0.5] ran off to mu_2 ~ 9e11, I_0 ~ 3e12 silently."""
    import warnings

    from ektfoam import EKT
    from ektfoam.laws import DegenerateFitWarning

    with pytest.warns(DegenerateFitWarning, match="straight line"):
        fit = fit_jop(EKT(0.7, 0.5), 1e-3, 0.5)
    assert fit.degenerate and fit.I_0 > 100 * 0.5
    with warnings.catch_warnings():
        warnings.simplefilter("error", DegenerateFitWarning)
        good = fit_jop(EKT(0.7, 0.5), 1e-3, 5.0)
    assert not good.degenerate and good.I_0 < 5.0
