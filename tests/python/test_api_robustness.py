"""Robustness, round 3 (issue 25), the Python API and the non-local commands.

- class 4 (the Python half): the Python wall and ``--base`` take the C++ ranges
  (tests/python/non_local/test_wall_ranges.py compares them value by value);
- class 5: ``--base`` keys given twice refused; one rule for g in every non-local command and
  function; ``rho`` with the variable density refused; ``advise --accuracy`` within the model's
  table tolerance (refused below it, the table built at the model's largest above it);
- class 8: the 1D solver's failures said in physical terms with the values (below or at h_stop,
  a base that feeds energy, the node budget); every public function checks its arguments
  (``ektfoam.checks``) and names the right one, its value and what is legal.

Every refusal is one line: an ``InputError`` (a ValueError) in the API, exit 2 and one line on
stderr with no traceback on the command line.
"""
from __future__ import annotations

import math
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from ektfoam import EKT, JopForterrePouliquen, advise, cli, fit_jop, ill_posed_ranges, theory, well_posedness
from ektfoam import non_local as nl
from ektfoam import wellposedness as wp
from ektfoam.errors import InputError
from ektfoam.tables import build_ekt_table, read_table, write_table
from ektfoam.tables.build import TOLERANCE_RANGE

ROOT = Path(__file__).resolve().parents[2]
G = nl.Grains(0.7, 0.5)
M = G.local
JJ = nl.JohnsonJackson(1.0, 0.7)
FEEDS = nl.JohnsonJackson(0.2, 0.9)  # B_w > 0 at nu_s for every angle of the window (theta_2 ~ 10 deg)
MAT = ["--e-n", "0.7", "--mu-p", "0.5"]


def _one_line(text: str) -> str:
    assert "\n" not in text.strip() and "Traceback" not in text, text
    return text


def _refused(capsys: pytest.CaptureFixture[str], argv: list[str], *fragments: str) -> str:
    """``ektfoam ARGV``: exit 2, one line on stderr holding every fragment; returns the message."""
    assert cli.main(argv) == 2
    err = [ln for ln in capsys.readouterr().err.splitlines() if ln.strip()]
    assert len(err) == 1, err
    for fragment in fragments:
        assert fragment in err[0], (fragment, err[0])
    return err[0].split(": error: ", 1)[1]


# --- class 8: every public function names the bad argument, its value and what is legal --------

@pytest.fixture(scope="module")
def small_table():
    return build_ekt_table(M, 1e-3, 1e-3, 1.0)


API = [
    # (label, call, argument named, value shown)
    ("hstop theta nan", lambda: nl.hstop(G, math.nan, JJ), "theta_deg", "nan"),
    ("hstop_linear theta None", lambda: nl.hstop_linear(G, None, JJ), "theta_deg", "None"),
    ("hstop theta 100", lambda: nl.hstop(G, 100.0, JJ), "theta_deg", "100.0"),
    ("hstop theta str", lambda: nl.hstop(G, "25", JJ), "theta_deg", "'25'"),
    ("hstop base None", lambda: nl.hstop(G, 25.0, None), "base", "None"),
    ("hstop base str", lambda: nl.hstop(G, 25.0, "jj"), "base", "'jj'"),
    ("hstop base tuple", lambda: nl.hstop(G, 25.0, (1.0, 0.7)), "base", "(1.0, 0.7)"),
    ("hstop grains None", lambda: nl.hstop(None, 25.0, JJ), "grains", "None"),
    ("hstop eps", lambda: nl.hstop(G, 25.0, JJ, eps=-1.0), "eps", "-1.0"),
    ("theta_window", lambda: nl.theta_window("glass"), "grains", "'glass'"),
    ("theta_2 base", lambda: nl.theta_2(G, None), "base", "None"),
    ("incline h str", lambda: nl.incline(G, 25.0, "0.01"), "h", "'0.01'"),
    ("incline grains", lambda: nl.incline(None, 25.0, 0.01), "grains", "None"),
    ("incline density", lambda: nl.incline(G, 25.0, 0.01, density=None), "density", "None"),
    ("incline max_nodes", lambda: nl.incline(G, 25.0, 0.01, max_nodes=None), "max_nodes", "None"),
    ("incline max_nodes small", lambda: nl.incline(G, 25.0, 0.01, max_nodes=10), "max_nodes", "10"),
    ("incline guess", lambda: nl.incline(G, 25.0, 0.01, guess="x"), "guess", "'x'"),
    ("incline tol", lambda: nl.incline(G, 25.0, 0.01, tol=1e-20), "tol", "1e-20"),
    ("incline g huge", lambda: nl.incline(G, 25.0, 0.01, g=1e300), "g", "1e+300"),
    ("incline base str", lambda: nl.incline(G, 25.0, 0.01, "jj:specularity=1,restitution=0.7"), "base", "'jj:"),
    ("continued h", lambda: nl.incline_continued(G, 25.0, None), "h", "None"),
    ("couette one wall", lambda: nl.couette(G, 0.01, 1.0, 100.0, walls=(JJ,)), "walls", "1 entries"),
    ("couette three walls", lambda: nl.couette(G, 0.01, 1.0, 100.0, walls=(JJ, JJ, JJ)), "walls", "3 entries"),
    ("couette wall str", lambda: nl.couette(G, 0.01, 1.0, 100.0, walls=("jj", JJ)), "walls[0]", "'jj'"),
    ("couette H", lambda: nl.couette(G, None, 1.0, 100.0), "H", "None"),
    ("couette g_normal", lambda: nl.couette(G, 0.01, 1.0, 100.0, g_normal=-9.81), "g_normal", "-9.81"),
    ("flow_rule g", lambda: nl.flow_rule_point(G, 25.0, 0.01, JJ, g=0.0), "g", "0.0"),
    ("bagnold window", lambda: nl.bagnold_profile(G, 10.0, 0.01, [0.0]), "theta_deg", "10.0"),
    ("bagnold y", lambda: nl.bagnold_profile(G, 25.0, 0.01, None), "y", "None"),
    ("grains d", lambda: nl.Grains(0.7, 0.5, d=None), "d", "None"),
    ("grains rho_p", lambda: nl.Grains(0.7, 0.5, rho_p="2500"), "rho_p", "'2500'"),
    ("wall nu_max", lambda: nl.JohnsonJackson(1.0, 0.7, 0.3), "nu_max", "0.3"),
    ("wall unresolved", lambda: JJ.flux_factor(0.5, 0.4, 1.0), "nu_max", "None"),
    ("wall nu_s", lambda: JJ.with_nu_max(None), "nu_s", "None"),
    ("parse_wall None", lambda: nl.parse_wall(None), "base", "None"),
    ("fit_jop curve", lambda: fit_jop(None, 1e-3, 1.0), "curve", "None"),
    ("fit_jop n_fit", lambda: fit_jop(M, 1e-3, 1.0, n_fit=2.5), "n_fit", "2.5"),
    ("ill_posed curve", lambda: ill_posed_ranges("x"), "curve", "'x'"),
    ("well_posedness curve", lambda: well_posedness(None, 1e-3), "curve", "None"),
    ("regularisation model", lambda: wp.regularisation(None), "model", "None"),
    ("RegularisedEKT model", lambda: wp.RegularisedEKT("m"), "model", "'m'"),
    ("short_wave mu", lambda: wp.short_wave_growth("a", 0.1), "mu", "'a'"),
    ("growth_factor n", lambda: wp.growth_factor(0.3, 2.0, 0.1), "n", "2.0"),
    ("bounds_table", lambda: wp.bounds_table(0.7, 0.5), "mu_p_values", "0.5"),
    ("EKT e_n", lambda: EKT(None, 0.5), "e_n", "None"),
    ("EKT.mu str", lambda: M.mu("a"), "I", "'a'"),
    ("EKT.mu nan", lambda: M.mu([1e-3, math.nan]), "I", "nan"),
    ("theory.f1", lambda: theory.f1(None, 0.7, 0.5), "nu", "None"),
    ("JFP mu_2", lambda: JopForterrePouliquen(0.38, None, 0.3), "mu_2", "None"),
    ("table model", lambda: build_ekt_table(None), "model", "None"),
    ("table tolerance", lambda: build_ekt_table(M, 1e-20), "tolerance", "1e-20"),
    ("write_table", lambda: write_table(None, "t"), "table", "None"),
    ("read_table", lambda: read_table(None), "path", "None"),
    ("profile json", lambda: nl.Profile.from_json(None), "path", "None"),
]


@pytest.mark.parametrize("call,name,value", [a[1:] for a in API], ids=[a[0] for a in API])
def test_public_function_names_the_bad_argument(call, name, value):
    with pytest.raises(InputError) as err:
        call()
    text = _one_line(str(err.value))
    assert text.startswith(f"{name} = ") or text.startswith(f"{name} has "), text
    assert value in text and "legal" in text, text


def test_table_lookup_names_the_inertial_number(small_table):
    for bad, shown in (("a", "'a'"), (None, "None"), ([-1.0], "-1.0"), ([0.1, math.nan], "nan")):
        with pytest.raises(InputError) as err:
            small_table.mu(bad)
        text = _one_line(str(err.value))
        assert text.startswith("I = ") and shown in text and "legal" in text, text


def test_the_wrong_argument_is_not_named():
    """``hstop(g, nan, ...)`` said 'gamma_dot must not be NaN' (an argument of an inner function)."""
    with pytest.raises(InputError) as err:
        nl.hstop(G, math.nan, JJ)
    assert "gamma_dot" not in str(err.value) and "theta_deg" in str(err.value)


# --- class 8: failed 1D solves in physical terms, with the values ------------------------------

def test_below_hstop_is_said_with_hstop():
    hs = nl.hstop_linear(G, 25.0, JJ).h_stop_d
    for frac in (0.6, 0.9):
        with pytest.raises(nl.NoSteadyFlow) as err:
            nl.incline(G, 25.0, frac * hs * G.d, JJ, max_nodes=1000)
        text = _one_line(str(err.value))
        assert err.value.reason == "below_hstop", text
        assert f"below h_stop = {hs:.4g} d" in text and f"({frac * hs:.4g} d)" in text, text
        assert "mesh nodes" not in text and "maximum number" not in text, text


def test_just_above_hstop_is_said_with_hstop():
    hs = nl.hstop_linear(G, 25.0, JJ).h_stop_d
    try:
        nl.incline(G, 25.0, 1.02 * hs * G.d, JJ, max_nodes=1000)
    except nl.NoSteadyFlow as exc:
        assert exc.reason == "at_hstop" and f"above h_stop = {hs:.4g} d" in str(exc), str(exc)
    # the flowing solution is there: continuation finds it
    assert nl.incline_continued(G, 25.0, 1.02 * hs * G.d, JJ).u_surface > 0


def test_a_base_that_feeds_energy_is_named():
    mu = math.tan(math.radians(30.0))
    bw = FEEDS.with_nu_max(G.nu_s).flux_factor(G.nu_s, mu, G.c1)
    assert bw > 0
    with pytest.raises(nl.NoSteadyFlow) as err:
        nl.incline(G, 30.0, 10 * G.d, FEEDS, max_nodes=1000)
    text = _one_line(str(err.value))
    assert err.value.reason == "feeding_base", text
    assert "feeds fluctuation energy" in text and f"B_w = {bw:.3g} > 0" in text and FEEDS.describe() in text, text
    assert f"theta_2 = {nl.theta_2(G, FEEDS):.4g} deg" in text, text


def test_a_singular_system_is_said_in_words():
    prof = nl.incline(G, 25.0, 10 * G.d, JJ)
    prof.p = np.zeros_like(prof.p)  # a guess without weight: the collocation system is singular
    with pytest.raises(nl.NoSteadyFlow) as err:
        nl.incline(G, 25.0, 10 * G.d, JJ, guess=prof)
    text = _one_line(str(err.value))
    assert err.value.reason == "singular" and "(10 d)" in text and "collocation system became singular" in text, text


def test_a_guess_that_does_not_flow_is_refused():
    prof = nl.incline(G, 25.0, 10 * G.d, JJ)
    prof.T = np.where(prof.y > 0.5 * prof.y[-1], 0.0, prof.T)
    with pytest.raises(InputError) as err:
        nl.incline(G, 25.0, 10 * G.d, JJ, guess=prof)
    text = _one_line(str(err.value))
    assert text.startswith("guess = ") and f"{int(np.sum(prof.T <= 0))} of {prof.T.size}" in text and "legal" in text


@pytest.mark.parametrize("call,where", [
    (lambda: nl.incline(G, 25.0, 10 * G.d, JJ, max_nodes=200), "(10 d)"),
    (lambda: nl.incline(G, 25.0, 30 * G.d, nl.NoSlipAdiabatic(), max_nodes=200), "(30 d)"),
    (lambda: nl.couette(G, 0.01, 1.0, 100.0, max_nodes=200), "H = 0.01 m (10 d)"),
], ids=["incline JJ", "incline noslip", "couette"])
def test_the_node_budget_is_said_with_its_value(call, where):
    with pytest.raises(nl.NoSteadyFlow) as err:
        call()
    text = _one_line(str(err.value))
    assert err.value.reason == "node_budget", text
    assert "more than max_nodes = 200 mesh nodes" in text and "tol = 1e-07" in text and where in text, text
    assert "maximum number of mesh nodes" not in text, text


def test_cli_names_hstop_not_scipy(tmp_path, capsys):
    hs = nl.hstop_linear(G, 25.0, JJ).h_stop_d
    text = _refused(capsys, ["nonlocal-incline", *MAT, "--theta", "25", "--h", f"{0.8 * hs * G.d!r}",
                             "--output", str(tmp_path / "o")], f"below h_stop = {hs:.4g} d")
    assert "solve_bvp" not in text and "maximum number" not in text
    assert list(tmp_path.iterdir()) == []


# --- class 5: options given twice, one rule for g, rho with the variable density ----------------

@pytest.mark.parametrize("base,fragments", [
    ("jj:specularity=1,restitution=0.7,restitution=0.9", ["restitution is given twice", "restitution=0.7",
                                                           "restitution=0.9"]),
    ("jj:phi=1,specularity=0.5,restitution=0.9", ["specularity is given twice", "phi=1", "specularity=0.5"]),
    ("jj:specularity=1,restitution=0.7,e_w=0.7", ["restitution is given twice", "restitution=0.7", "e_w=0.7"]),
    ("jj:specularity=1,restitution=0.7,nu_max=0.5,nu_max=0.6", ["nu_max is given twice", "nu_max=0.5",
                                                                 "nu_max=0.6"]),
])
@pytest.mark.parametrize("command", ["hstop", "nonlocal-incline"])
def test_a_base_key_given_twice_is_refused(tmp_path, capsys, command, base, fragments):
    extra = ["--h", "0.01", "--output", str(tmp_path / "o")] if command == "nonlocal-incline" else ["--no-check"]
    _refused(capsys, [command, *MAT, "--theta", "25", "--base", base, *extra], *fragments, "legal: each parameter once")
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("base,value", [("nu_max=0.3", "0.3"), ("nu_max=0.64", "0.64"), ("nu_max=0.7", "0.7")])
def test_base_nu_max_outside_the_cpp_range_is_refused(capsys, base, value):
    _refused(capsys, ["hstop", *MAT, "--theta", "25", "--base", f"jj:specularity=1,restitution=0.7,{base}"],
             f"nu_max = {value}", "legal range (0.4, 0.64)")


@pytest.mark.parametrize("g", ["0", "-9.81", "nan", "inf", "1e300", "2e6"])
def test_one_rule_for_g_across_commands(tmp_path, capsys, g):
    """hstop computed an h_stop at --g 0 that nonlocal-incline refused; --g 1e300 overflowed."""
    a = _refused(capsys, ["hstop", *MAT, "--theta", "25", "--g", g, "--no-check"], "--g = ", "legal range")
    b = _refused(capsys, ["nonlocal-incline", *MAT, "--theta", "25", "--h", "0.01", "--g", g,
                          "--output", str(tmp_path / "o")])
    assert a == b  # the same rule, the same words
    assert "OverflowError" not in a and "internal error" not in a
    with pytest.raises(InputError) as err:
        nl.incline(G, 25.0, 0.01, g=float(g))
    assert str(err.value).startswith("g = ") and "legal range (0, 1000000]" in str(err.value)


def test_legal_g_still_runs(capsys):
    assert cli.main(["hstop", *MAT, "--theta", "25", "--g", "1e6", "--no-check"]) == 0
    assert "finite" in capsys.readouterr().out


def test_rho_with_the_variable_density_is_refused(tmp_path, capsys):
    with pytest.raises(InputError) as err:
        nl.incline(G, 25.0, 0.01, rho=1400.0)
    text = _one_line(str(err.value))
    assert text.startswith("rho = 1400.0") and "density = 'variable'" in text and "legal" in text
    _refused(capsys, ["nonlocal-incline", *MAT, "--theta", "25", "--h", "0.01", "--rho", "1400",
                      "--output", str(tmp_path / "o")], "--rho 1400", "--density constant")
    assert list(tmp_path.iterdir()) == []
    # where it is used, rho is honoured: the pressure at the base is rho g cos(theta) h
    prof = nl.incline(G, 25.0, 0.01, density="constant", rho=1400.0)
    assert prof.p[0] == pytest.approx(1400.0 * 9.81 * math.cos(math.radians(25.0)) * 0.01, rel=1e-6)


# --- class 5: advise --accuracy within the model's table tolerance ------------------------------

def _cpp_table_tolerance() -> tuple[float, float]:
    text = (ROOT / "src" / "ektRheology" / "muILaws" / "EKTtable" / "EKTtable.C").read_text()
    m = re.search(r'"tolerance"\s*,\s*\w+\s*,\s*ektIO::range::closed\(\s*([^,]+?)\s*,\s*([^)]+?)\s*\)', text)
    assert m, "EKTtable.C no longer reads tolerance with ektIO::range::closed: update this test"
    return float(m.group(1)), float(m.group(2))


def test_python_table_tolerance_is_the_cpp_one():
    assert (TOLERANCE_RANGE.lo, TOLERANCE_RANGE.hi) == _cpp_table_tolerance()
    assert not TOLERANCE_RANGE.lo_open and not TOLERANCE_RANGE.hi_open


@pytest.mark.parametrize("accuracy", ["1e-20", "0", "-1e-3", "0.5", "2", "nan"])
def test_advise_accuracy_the_model_refuses_is_refused_first(tmp_path, capsys, accuracy):
    # tmp_path is no case: the refusal comes before anything is read
    _refused(capsys, ["advise", str(tmp_path), f"--accuracy={accuracy}"], "--accuracy = ", "legal range",
             "1e-13 <= tolerance <= 0.01")


@pytest.fixture
def advise_case(tmp_path, monkeypatch):
    """A finished granularMuI case of four cells (U, p at time 1); grad(U) and the non-local check stubbed."""
    case = tmp_path / "case"
    (case / "constant").mkdir(parents=True)
    (case / "system").mkdir()
    (case / "1").mkdir()
    (case / "system" / "controlDict").write_text("application pimpleFoam;\n")
    (case / "constant" / "transportProperties").write_text(
        "transportModel granularMuI;\ngranularMuICoeffs\n{\n    d 1e-3; rho_p 2500; rho 1500; law EKTtable;\n"
        "    e_n 0.7; mu_p 0.5; regularisation cap; nuMax 1e2; nuMin 1e-6;\n}\n")
    head = "FoamFile\n{{\n    version 2.0;\n    format ascii;\n    class {c};\n    object {o};\n}}\n"
    (case / "1" / "U").write_text(head.format(c="volVectorField", o="U") + "dimensions [0 1 -1 0 0 0 0];\n"
                                  "internalField nonuniform List<vector> 4 ((0.1 0 0) (0.2 0 0) (0.3 0 0) (0.4 0 0));\n"
                                  "boundaryField\n{\n}\n")
    (case / "1" / "p").write_text(head.format(c="volScalarField", o="p") + "dimensions [0 2 -2 0 0 0 0];\n"
                                  "internalField nonuniform List<scalar> 4 (1 0.8 0.5 0.2);\nboundaryField\n{\n}\n")
    monkeypatch.setattr(advise, "strain_rate", lambda case, time, n: np.array([1.0, 3.0, 10.0, 30.0]))
    monkeypatch.setattr(advise, "_nonlocal_or_why",
                        lambda *a: {"needed": None, "verdict": "not asked", "reasons": [], "tolerance": 0.1})
    return case


@pytest.mark.parametrize("accuracy", [0.3, 0.05, 1e-2, 1e-6, 1e-13])
def test_advise_recommends_only_a_tolerance_the_model_takes(advise_case, monkeypatch, accuracy):
    real_fit = advise._jop_fit

    def missed(*a, **k):  # the closed form misses every accuracy: the table is the recommendation
        fit = dict(real_fit(*a, **k))
        fit["max_rel_error"] = 0.4
        return fit

    monkeypatch.setattr(advise, "_jop_fit", missed)
    a = advise.advise(advise_case, accuracy)
    tol = float(re.search(r"law EKTtable; tolerance ([^;]+);", a.recommendation).group(1))
    lo, hi = _cpp_table_tolerance()
    assert lo <= tol <= hi and tol <= accuracy, a.recommendation
    assert (tol == hi) == (accuracy >= hi)
    if accuracy > hi:
        assert "the model's largest tolerance" in a.recommendation and f"--accuracy {accuracy:g}" in a.recommendation


def test_no_traceback_from_the_entry_point(tmp_path):
    """Through the real entry point (a subprocess): exit 2, one line, for a class-8 and a class-5 input."""
    for args in (["nonlocal-incline", *MAT, "--theta", "25", "--h", "0.01", "--g", "1e300",
                  "--output", str(tmp_path / "o")],
                 ["hstop", *MAT, "--theta", "25", "--base", "jj:specularity=1,restitution=0.7,restitution=0.9"]):
        r = subprocess.run([sys.executable, "-m", "ektfoam.cli", *args], capture_output=True, text=True, timeout=300)
        assert r.returncode == 2, r.stderr
        _one_line(r.stderr)
