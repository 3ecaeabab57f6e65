"""Solver runs at the extremes (issue 8): the tutorials pushed to the ends of their range.

Clones of tutorials/planeShear, tutorials/inclinedPlane/pimpleFoam and
tutorials/columnCollapse, set up by ``ektfoam.studies.extremes`` (the run matrix of
docs/extremes.md). Every run must end (``End``, no FOAM FATAL), hold only finite values in
every field of every written time, and stay below a velocity bound justified next to each
test; the viscosity must stay in ``[nuMin, nuMax]`` (cap) or finite and positive.

The references are worked out here from the physics, not taken from the runs:

- steady flow down a plane: mu(I_theta) = tan(theta) (brentq on ``ektfoam.EKT`` here; on the
  Barker-Gray branch in closed form, I_theta = exp(ln A - alpha/tan^2 theta)), Bagnold mean
  velocity 0.6 (2/3) I_theta sqrt(phi g cos theta) h^1.5/d;
- above atan(mu_inf) the basal friction is at most mu_inf p, so the depth-averaged
  acceleration is at least g (sin theta - mu_inf cos theta);
- below atan(mu_s) a regularised layer creeps: cap -> Newtonian film of nuMax
  (u = g sin theta y (2h - y)/(2 nuMax)); additive -> uniform shear rate
  delta r/sqrt(1 - r^2); Papanastasiou -> -ln(1 - r)/m, with r = tan theta/mu_s;
- plane shear between walls at 0 and U_w: the steady profile is linear, and the maximum
  principle of the momentum (diffusion) equation bounds |U| by U_w at all times;
- the column: the kinetic energy can never exceed the potential energy released, at most
  rho g (L0 H0 dz) H0/2 (the centroid falls at most H0/2); grains cannot outrun the
  frictionless dam-break front 2 sqrt(g H0) (Ritter).

``regularisation none`` at rest (documented as "use only where the flow is sheared everywhere")
once blew up on a slope and left the plane shear stuck; granularMuI now refuses it with a
FatalError naming the keyword and the alternatives, and the tests check that refusal.
"""
from __future__ import annotations

import math
import re
import textwrap
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import brentq

from ektfoam.studies import extremes as ex
from ektfoam.model import EKT
from ektfoam.wellposedness import regularisation

G = 9.81
H = 0.02                     # inclined layer depth [m]
D = 1e-3                     # grain diameter [m]
PHI = 1400 / 2500            # rho/rho_p of the inclined-plane tutorial
SPECS = {s.name: s for s in ex.matrix()}
M = EKT(0.7, 0.5)


def _run(name: str, tmp_path: Path, keep=()) -> ex.ExtremeRun:
    return ex.run_spec(SPECS[name], tmp_path, keep=keep)


def _tail(run: ex.ExtremeRun) -> str:
    log = run.case / f"log.{run.application}"
    return "\n".join(log.read_text(errors="replace").splitlines()[-30:]) if log.is_file() else "(no log)"


def _assert_sane(run: ex.ExtremeRun, u_bound: float, nu_range: tuple[float, float] | None = None) -> None:
    assert run.ended and run.returncode == 0, _tail(run)
    assert run.scan.files > 0 and run.scan.values > 0
    assert run.scan.nonfinite == [], run.scan.nonfinite
    assert 0 <= run.scan.max_U <= u_bound, (run.scan.max_U, u_bound)
    assert math.isfinite(run.scan.nu_min) and math.isfinite(run.scan.nu_max)
    if nu_range is None:
        assert run.scan.nu_min > 0
    else:
        lo, hi = nu_range
        assert lo * (1 - 1e-9) <= run.scan.nu_min <= run.scan.nu_max <= hi * (1 + 1e-9), \
            (run.scan.nu_min, run.scan.nu_max)
    s = run.steps
    assert s.steps > 0 and np.all(s.deltaT > 0)
    from ektfoam.cases.read import dictionary

    pimple = dictionary(run.case / "system" / "fvSolution").get("PIMPLE", {})
    if pimple.get("momentumPredictor", True) in (False, "no", "off", "false"):
        # no momentum solve (the collapse since issue 22): the pressure solves carry each step
        assert np.all(np.isfinite(s.pressure_iterations()))
    else:
        assert np.all(np.isfinite(s.velocity_iterations()))


def _bagnold_mean(theta: float, I: float) -> float:
    return 0.6 * 2 / 3 * I * math.sqrt(PHI * G * math.cos(math.radians(theta))) * H ** 1.5 / D


def _I_theta_ekt(theta: float) -> float:
    t = math.tan(math.radians(theta))
    return math.exp(brentq(lambda s: float(M.mu(math.exp(s))) - t, math.log(1e-10), math.log(5.0), xtol=1e-14))


def _I_theta_barker_gray(theta: float) -> float:
    reg = regularisation(M)
    t = math.tan(math.radians(theta))
    I = math.exp(reg.log_A - reg.alpha / t ** 2)       # mu = (alpha/(ln A - ln I))^(1/2)
    assert I < reg.I_join                               # on the branch
    return I


def _mean_u(run: ex.ExtremeRun) -> tuple[np.ndarray, np.ndarray]:
    from ektfoam.validation.inclined_plane import mean_velocity_history

    return mean_velocity_history(run.case / "log.pimpleFoam")


# --- the log reader (no solver) -------------------------------------------------------------

def test_step_statistics_of_a_hand_written_log(tmp_path):
    # OpenFOAM prints Courant and deltaT *before* the Time line of the step they belong to.
    log = tmp_path / "log.pimpleFoam"
    log.write_text(textwrap.dedent("""\
        Starting time loop

        Courant Number mean: 0 max: 0
        deltaT = 0.001
        Time = 0.001

        PIMPLE: iteration 1
        DILUPBiCGStab:  Solving for Ux, Initial residual = 1, Final residual = 1e-14, No Iterations 4
        DILUPBiCGStab:  Solving for Uy, Initial residual = 1, Final residual = 1e-14, No Iterations 3
        DICPCG:  Solving for p, Initial residual = 1, Final residual = 1e-3, No Iterations 2
        DICPCG:  Solving for p, Initial residual = 0.5, Final residual = 1e-11, No Iterations 6
        ExecutionTime = 0.01 s  ClockTime = 0 s

        Courant Number mean: 0.1 max: 0.25
        deltaT = 0.002
        Time = 0.003

        PIMPLE: iteration 1
        DILUPBiCGStab:  Solving for Ux, Initial residual = 0.1, Final residual = 1e-14, No Iterations 5
        DILUPBiCGStab:  Solving for Uy, Initial residual = 0.1, Final residual = 1e-14, No Iterations 1
        DICPCG:  Solving for p, Initial residual = 1, Final residual = 1e-3, No Iterations 7
        PIMPLE: iteration 2
        DICPCG:  Solving for p, Initial residual = 0.5, Final residual = 1e-11, No Iterations 8
        ExecutionTime = 0.02 s  ClockTime = 0 s

        End
        """))
    s = ex.step_statistics(log)
    np.testing.assert_allclose(s.times, [0.001, 0.003])
    np.testing.assert_allclose(s.deltaT, [0.001, 0.002])
    np.testing.assert_allclose(s.courant_max[1:], [0.25])
    np.testing.assert_allclose(s.velocity_iterations(), [7, 6])
    np.testing.assert_allclose(s.pressure_iterations(), [8, 15])
    np.testing.assert_allclose(s.pimple, [1, 2])
    assert ex.log_ended(log)
    # a fixed step prints no deltaT lines: the step is the difference of the times
    fixed = tmp_path / "log.fixed"
    fixed.write_text("\n".join(line for line in log.read_text().splitlines() if not line.startswith("deltaT")))
    np.testing.assert_allclose(ex.step_statistics(fixed).deltaT, [0.001, 0.002])


def test_regularisation_entries_swap_keywords():
    entries, remove = ex.regularisation_entries("additive", delta=1e-3)
    assert entries == {"regularisation": "additive", "delta": 1e-3}
    assert {"nuMax", "nuMin", "m", "delta"} <= set(remove)
    with pytest.raises(ValueError, match="needs"):
        ex.regularisation_entries("cap", nuMax=1.0)
    with pytest.raises(ValueError, match="legal"):
        ex.regularisation_entries("Bingham")


# --- inclined plane at both ends of the steady range -----------------------------------------

@pytest.mark.slow      # 6800 steps to steady state: 15 s on the idle machine, 55 s under load
@pytest.mark.parametrize("name, barker_gray", [("inclined 21.5", False), ("inclined 21.5 BG", True)])
def test_quasi_static_incline(openfoam, tmp_path, name, barker_gray):
    """atan(mu_s) + 0.3 deg: I_theta ~ 0.04, mu - mu_s ~ I^2 (the flat end of the curve)."""
    theta = 21.5
    I = _I_theta_barker_gray(theta) if barker_gray else _I_theta_ekt(theta)
    u_mean = _bagnold_mean(theta, I)
    run = _run(name, tmp_path)
    # Bound: from rest the layer accelerates monotonically towards the steady state
    # (comparison principle), whose surface speed is the Bagnold u(h) = u_mean/0.6 up to the
    # discretisation error (+15 % at the surface cell on 32 cells here): 1.5 u(h).
    _assert_sane(run, 1.5 * u_mean / 0.6, nu_range=(1e-7, 1e-2))
    t, um = _mean_u(run)
    assert t[-1] < 60, "no steady state within the tutorial's 60 s"
    # 32 cells: +8 % (EKT) and +9 % (BarkerGray) measured; the curve is flat here, so a small
    # stress error near the surface is a large rate error
    assert um[-1] == pytest.approx(u_mean, rel=0.15)
    y = ex.cell_y(run)
    mu = ex.last_fields(run, "muI")["muI"]
    assert np.median(mu[ex.bulk(y, H)]) == pytest.approx(math.tan(math.radians(theta)), rel=1e-2)


def test_incline_near_atan_mu_inf(openfoam, tmp_path):
    """31 deg, 0.2 deg below atan(mu_inf): I_theta = 0.82, I > 1 near the free surface."""
    run = _run("inclined 31", tmp_path, keep=("I",))
    u_surface = _bagnold_mean(31.0, _I_theta_ekt(31.0)) / 0.6
    # monotone approach to the steady state (see the quasi-static test); the steady surface
    # cell is 17 % above Bagnold on 32 cells at 31 deg (the plateau mu = mu_inf near the surface)
    _assert_sane(run, 1.5 * u_surface, nu_range=(1e-7, 1e-2))
    I_max = max(float(np.max(f["I"])) for t, f in run.scan.fields.items() if float(t) > 0)
    assert I_max > 1.0
    t, um = _mean_u(run)
    assert np.all(np.diff(um[t > 1.0]) > -1e-6)           # still speeding up towards steady


def test_incline_above_atan_mu_inf_accelerates(openfoam, tmp_path):
    """33 deg > atan(mu_inf): no steady state; the run stays bounded and NaN-free."""
    theta = math.radians(33.0)
    run = _run("inclined 33", tmp_path)
    t_end = SPECS["inclined 33"].end_time
    # Free fall along the slope bounds every speed: u_t = g sin + (shear-stress divergence)
    # with u = 0 at the base and no stress at the surface gives u <= g sin(theta) t
    # (maximum principle for u - g sin(theta) t).
    _assert_sane(run, G * math.sin(theta) * t_end, nu_range=(1e-7, 1e-2))
    t, um = _mean_u(run)
    sel = t > t[-1] - 1.0
    accel = np.polyfit(t[sel], um[sel], 1)[0]
    a_min = G * (math.sin(theta) - M.mu_inf * math.cos(theta))   # basal friction <= mu_inf p
    assert a_min == pytest.approx(0.358, abs=1e-3)
    assert a_min * 0.99 <= accel <= G * math.sin(theta)
    # measured 1.12 a_min at 3-4 s, falling towards a_min as the bulk reaches I(0.49)
    assert accel < 1.25 * a_min


# --- a layer at rest below atan(mu_s) = 21.2 deg ----------------------------------------------

def test_rest_tutorial_cap_creeps_as_a_newtonian_film(openfoam, tmp_path):
    """20 deg, the tutorial's cap nuMax = 1e-2: where mu p/(rho gammaDot) > nuMax the layer
    is a Newtonian film of nuMax, so it creeps at the Nusselt rate."""
    run = _run("rest 20 cap 1e-2", tmp_path)
    s = math.sin(math.radians(20.0))
    u_nusselt_surface = G * s * H ** 2 / (2 * 1e-2)      # 0.0671 m/s
    # Nusselt surface speed of nuMax bounds the creep; the surface cell slides up to +7 %
    _assert_sane(run, 1.2 * u_nusselt_surface, nu_range=(1e-7, 1e-2))
    t, um = _mean_u(run)
    assert um[-1] == pytest.approx(G * s * H ** 2 / (3 * 1e-2), rel=0.02)


@pytest.mark.parametrize("name, reg", [("rest 20 cap 1", "cap"), ("rest 20 additive", "additive"),
                                       ("rest 20 Papanastasiou", "Papanastasiou")])
def test_rest_stiff_regularisation_creeps_at_its_theoretical_rate(openfoam, tmp_path, name, reg):
    """A layer at rest (gammaDot = 0 everywhere) below atan(mu_s) stays at rest up to the
    regularisation's creep, with stiff settings (viscosity at rest 1 to 70 m2/s) and 4
    pressure correctors (with the tutorial's 2 the pressure near the surface goes negative
    and the layer slides at 0.05 m/s: docs/extremes.md)."""
    theta = 20.0
    spec = SPECS[name]
    run = _run(name, tmp_path)
    t_end = spec.end_time
    # free fall bounds everything; the creep is < 1e-3 m/s except the surface cell, whose
    # pressure (0.13 of hydrostatic) lets it slide at ~4e-3 m/s: 1e-2 m/s, 1/60 of the
    # 25 deg flow's mean velocity
    _assert_sane(run, min(G * math.sin(math.radians(theta)) * t_end, 1e-2),
                 nu_range=(1e-7, 1.0) if reg == "cap" else None)
    y = ex.cell_y(run)
    ux = ex.last_fields(run, "U")["U"].reshape(-1, 3)[:, 0]
    b = ex.bulk(y, H)
    r = math.tan(math.radians(theta)) / M.mu_s
    assert r == pytest.approx(0.93760, abs=1e-5)
    if reg == "cap":
        ref = G * math.sin(math.radians(theta)) * y[b] * (2 * H - y[b]) / (2 * 1.0)
        np.testing.assert_allclose(ux[b], ref, rtol=1e-2)
        assert np.max(ux[b]) < 1e-3
    else:
        rate = 1e-3 * r / math.sqrt(1 - r * r) if reg == "additive" else -math.log(1 - r) / 1e3
        assert rate == pytest.approx(2.6965e-3 if reg == "additive" else 2.7742e-3, rel=1e-4)
        slope, offset = np.polyfit(y[b], ux[b], 1)
        assert slope == pytest.approx(rate, rel=2e-2)
        # uniform shear in the bulk (the wall cell shears ~20 % faster: offset of the line)
        assert np.max(np.abs(ux[b] - (slope * y[b] + offset))) < 1e-2 * np.max(ux[b])


def _assert_refused_at_rest(run: ex.ExtremeRun) -> None:
    """regularisation none meeting cells at rest: a FatalError (exit 1, no signal) before the
    step that would carry nu = tau/0, naming the keyword, the count and the alternatives."""
    log = (run.case / f"log.{run.application}").read_text(errors="replace")
    assert not run.ended and run.returncode == 1, (run.returncode, _tail(run))
    assert "sigFpe" not in log and "Floating point exception trapped" not in log
    msg = ex.fatal_message(log)
    assert "'regularisation none'" in msg and "cells at rest" in msg, msg
    n = int(re.search(r"with (\d+) of (\d+) cells at rest", msg).group(1))
    assert n > 0
    for alternative in ("cap", "additive", "Papanastasiou"):
        assert alternative in log.split("FOAM FATAL", 1)[1]
    assert run.steps.steps <= 1, run.steps.steps     # refused at once, not after a blow-up
    assert run.scan.nonfinite == []
    assert "**refused**" in ex.measure(SPECS[run.name], run)[1]


def test_rest_without_regularisation_is_refused(openfoam, tmp_path):
    """At rest on a slope below atan(mu_s), nu = tau/0 everywhere: before this refusal the
    round-off (1e-154 m/s) grew x300 per step under nu = 1e150 to a floating-point exception
    after 57 steps (docs/extremes.md)."""
    _assert_refused_at_rest(_run("rest 20 none", tmp_path))


@pytest.mark.parametrize("name, reg", [("rest 20 BG cap 1", "cap"), ("rest 20 BG additive", "additive"),
                                       ("rest 20 BG Papanastasiou", "Papanastasiou")])
def test_rest_barker_gray_creeps_down_the_slope(openfoam, tmp_path, name, reg):
    """With lowIRegularisation BarkerGray mu -> 0 as I -> 0, so at 20 deg < atan(mu_s) the
    layer flows: a steady Bagnold flow at the branch's I_theta (0.0054), whatever the
    gammaDot -> 0 regularisation. The measured creep is that flow."""
    theta = 20.0
    I = _I_theta_barker_gray(theta)
    assert I == pytest.approx(5.434e-3, rel=1e-3)
    u_mean = _bagnold_mean(theta, I)                 # 0.0140 m/s
    run = _run(name, tmp_path)
    _assert_sane(run, 1.5 * u_mean / 0.6, nu_range=(1e-7, 1.0) if reg == "cap" else None)
    t, um = _mean_u(run)
    assert um[-1] == pytest.approx(u_mean, rel=0.15)   # +9.5 % on 32 cells, as at 21.5 deg
    y = ex.cell_y(run)
    mu = ex.last_fields(run, "muI")["muI"]
    assert np.median(mu[ex.bulk(y, H)]) == pytest.approx(math.tan(math.radians(theta)), rel=1e-2)


def test_rest_barker_gray_without_regularisation_is_refused(openfoam, tmp_path):
    """BarkerGray keeps mu > 0 as I -> 0 but not tau/gammaDot at gammaDot = 0: refused as
    without it (before: a floating-point exception after ~34 steps)."""
    _assert_refused_at_rest(_run("rest 20 BG none", tmp_path))


# --- plane shear started from rest (gammaDot = 0 in every cell at t = 0) -----------------------

@pytest.mark.parametrize("name", ["shear additive", "shear Papanastasiou", "shear BG additive",
                                  "shear BG Papanastasiou"])
def test_plane_shear_from_rest(openfoam, tmp_path, name):
    """The walls move at t = 0 over a layer at rest: additive and Papanastasiou give the
    viscosity tau/delta and m tau there (with BarkerGray: max(mu, mu(DBL_MIN)) keeps it
    positive); every run must reach simple shear."""
    U_w, Hs, P, rho, rho_p = 4.0, 0.04, 600.0, 1500.0, 2500.0
    run = _run(name, tmp_path)
    # maximum principle: the velocity between walls at 0 and U_w never leaves [0, U_w]
    _assert_sane(run, U_w * (1 + 1e-9))
    assert run.steps.times[-1] < 60, "the residual criterion (steady state) never triggered"
    from ektfoam.cases.read import cell_centres

    t = run.scan.times[-1]
    y = cell_centres(run.case, t)[1]
    f = ex.last_fields(run, "U", "nu")
    np.testing.assert_allclose(f["U"].reshape(-1, 3)[:, 0], U_w * y / Hs, atol=1e-6 * U_w)
    gd = U_w / Hs
    I = gd * D / math.sqrt(P / rho_p)
    assert I == pytest.approx(0.20412, rel=1e-4)
    np.testing.assert_allclose(f["nu"], float(M.mu(I)) * P / (rho * gd), rtol=1e-6)


def test_plane_shear_from_rest_without_regularisation_is_refused(openfoam, tmp_path):
    """Walls set moving over a layer at rest: before this refusal nu = 1e150 froze the layer
    (|U| ~ 1e-68), all the shear went into the wall face and the residual criterion ended the
    run as a false steady state; now it stops at once with the message."""
    _assert_refused_at_rest(_run("shear none", tmp_path))


# --- column collapse with a viscosity at rest 1e6 times the typical one ----------------------

def test_typical_collapse_viscosity_by_hand():
    typ = ex.typical_collapse_viscosity()
    # H0 = 0.05 m, g = 9.81: gammaDot_c = sqrt(g/H0) = 14.007 1/s; p_c = 1500 g H0/2 = 367.9 Pa;
    # I_c = 14.007e-3/sqrt(367.9/2500) = 0.03651
    assert typ["gammaDot"] == pytest.approx(math.sqrt(9.81 / 0.05), rel=1e-12)
    assert typ["p"] == pytest.approx(1500 * 9.81 * 0.025, rel=1e-12)
    assert typ["I"] == pytest.approx(0.036515, rel=1e-4)
    assert typ["nu"] == pytest.approx(float(M.mu(typ["I"])) * typ["p"] / (1500 * typ["gammaDot"]), rel=1e-12)
    assert 6.8e-3 < typ["nu"] < 6.9e-3


@pytest.fixture(scope="module")
def column_reference(openfoam, tmp_path_factory):
    """The tutorial's own cap (nuMax 10 = 1.5e3 nu_c) on the same coarse mesh."""
    return _run("column", tmp_path_factory.mktemp("column"), keep=("alpha.granular", "U"))


def _column_checks(run: ex.ExtremeRun, nu_range) -> None:
    typ = ex.typical_collapse_viscosity()
    H0, g = typ["H0"], typ["g"]
    # All cells, air included: 10 m/s, 7 times the dam-break front speed (a sanity bound: the
    # air is set moving by the grains; the energy bound below is the rigorous one, but it
    # allows fast air in a light cell)
    _assert_sane(run, 10.0, nu_range=nu_range)
    from ektfoam.cases.read import dictionary

    col = dictionary(run.case / "constant" / "column")
    dx, dz, L0 = float(col["dx"]), float(col["dz"]), float(col["L0"])
    tp = dictionary(run.case / "constant" / "transportProperties")
    rho_g, rho_a = float(tp["granular"]["rho"]), float(tp["air"]["rho"])
    e_bound = rho_g * g * (L0 * H0 * dz) * H0 / 2
    for t, f in run.scan.fields.items():
        if float(t) == 0:
            continue
        a = f["alpha.granular"]
        u2 = np.sum(f["U"].reshape(-1, 3) ** 2, axis=1)
        ke = 0.5 * np.sum((a * rho_g + (1 - a) * rho_a) * u2) * dx * dx * dz
        assert ke <= e_bound, (t, ke, e_bound)
        assert -1e-6 <= a.min() and a.max() <= 1 + 1e-3, (t, a.min(), a.max())
        grains = a > 0.5
        assert np.sqrt(u2[grains].max()) <= 2 * math.sqrt(g * H0)   # Ritter front, 1.40 m/s


def test_column_tutorial_reference(column_reference):
    from ektfoam.cases.read import dictionary

    coeffs = dictionary(column_reference.case / "constant" / "transportProperties")["granular"]["granularMuICoeffs"]
    _column_checks(column_reference, (float(coeffs["nuMin"]), float(coeffs["nuMax"])))


@pytest.mark.parametrize("name", ["column cap", "column additive",
                                  pytest.param("column Papanastasiou", marks=pytest.mark.slow)])
def test_column_collapse_with_stiff_regularisation(column_reference, tmp_path, name):
    spec = SPECS[name]
    typ = ex.typical_collapse_viscosity()
    if spec.reg == "cap":
        assert spec.reg_values["nuMax"] == pytest.approx(1e6 * typ["nu"], rel=1e-2)
        nu_range = (1e-5, spec.reg_values["nuMax"])
    else:
        nu_range = None
    run = _run(name, tmp_path, keep=("alpha.granular", "U"))
    _column_checks(run, nu_range)
    from ektfoam.validation import column_collapse as cc

    ref, dep = cc.analyse(column_reference.case), cc.analyse(run.case)
    # a stiffer regularisation of the static zones changes the deposit little: the tutorial's
    # nuMax 1000 is already 1.5e5 nu_c (before issue 22, with nuMax 10 = 1.5e3 nu_c: runout 4e-4,
    # height 5e-3 apart)
    assert dep.runout == pytest.approx(ref.runout, rel=1e-2)
    assert dep.final_height == pytest.approx(ref.final_height, rel=2e-2)
    assert dep.runout > 1.0 and dep.final_height < 1.0       # it did collapse
