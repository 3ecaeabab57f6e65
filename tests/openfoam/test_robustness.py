"""Robustness, round 2 (issue 15), the C++ half: every class of bad or extreme input found by
trying about 160 of them, each tested with inputs of its own.

- total functions: I up to the largest double the reader takes (1e299) through EKTdirect, an
  EKTtable with an unbounded I_max, huge strain rates and pressures: finite, the dilute limit;
  a grain size that would overflow I is refused at read time;
- non-finite fields: NaN/Inf in p or U stops a real solver (pimpleFoam) with a FatalError naming
  the field, the cells and the time, the same with FOAM_SIGFPE on and off (before the fix: SIGFPE
  with trapping, silent pMin / gammaDot = 0 without);
- silent acceptances: floored pressure counted in the write-time line (and a warning when most
  of the granular region is floored); bulk density above the grain density refused;
- messages in the user's terms: a table path that is a folder, a bare-word writeFields, a
  number the reader turned into 0.

Round 3 (issue 25), at the end: JopForterrePouliquen with mu_inf total up to I = 1e300 (exact
rational reference), every regularisation at huge strain rates and stresses, mu_inf outside
[0, 1] refused, a bulk density below 1 kg/m3 with a kinematic pressure, word entries given a
number or a list (the granularEKT runs are in test_granular_ekt_robustness.py).
"""
from __future__ import annotations

import re
import shutil
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent / "cases"))
import granular_helpers as gh  # noqa: E402

from ektfoam.model import EKT  # noqa: E402

MU_INF = EKT(0.7, 0.5).mu_inf


def _values(proc) -> np.ndarray:
    _, _, rows = gh.parse_ekteval(proc.stdout)
    return rows


def _refused(case: Path, fragments: list[str], *args: str) -> str:
    proc = gh.ekteval(case, *(args or ("-I", "(0.1)")), check=False)
    msg = proc.stdout + proc.stderr
    assert proc.returncode != 0, msg[-2000:]
    assert "FOAM FATAL" in msg and "#0 " not in msg, msg[-3000:]   # an error, not a stack trace
    for fragment in fragments:
        assert fragment in msg, f"{fragment!r} not in:\n{msg[-3000:]}"
    assert not [ln for ln in proc.stdout.splitlines() if ln and not ln.startswith("#")], "partial output"
    return msg


# --- 1. total functions ------------------------------------------------------------------------

HUGE_I = [1e154, 1e160, 1e166, 1e200, 1e250, 1e299]   # 1e166: SIGFPE in the dilute branch before


@pytest.mark.parametrize("law,extra", [
    ("EKTdirect", ""),
    ("EKTtable", ""),                    # I above I_max: the table's end values
    ("EKTtable", "I_max 1e100;"),        # unbounded I_max: the build crossed 1e165 and crashed
    ("EKTtable", "I_max 1e200;"),
    ("EKTtable", "I_max 1e299;"),
])
def test_huge_inertial_number_is_the_dilute_limit(openfoam, tmp_path, law, extra):
    case = gh.eval_case(tmp_path / "c", gh.Model(law=law, write_fields=(), extra=extra))
    rows = _values(gh.ekteval(case, "-I", gh.fmt_list(HUGE_I)))
    assert rows.shape[0] == len(HUGE_I) and np.all(np.isfinite(rows))
    mu, alpha = rows[:, 1], rows[:, 2]
    assert np.all(mu == pytest.approx(MU_INF, rel=1e-12))
    assert np.all(alpha >= 0) and np.all(np.diff(alpha) <= 1e-12 * alpha[:-1])  # the table: to its tolerance
    if law == "EKTdirect":
        # nu -> (R/(2(1+e_n)))^1/2 / I: alpha I is constant in the dilute limit
        assert np.all(alpha * rows[:, 0] == pytest.approx(alpha[0] * rows[0, 0], rel=1e-9))


@pytest.mark.parametrize("law", ["EKTdirect", "EKTtable", "JopForterrePouliquen"])
def test_huge_strain_rate_and_pressure_stay_finite(openfoam, tmp_path, law):
    """gammaDot d sqrt(rho_p/p) and rho p beyond the largest double: held there, no SIGFPE."""
    jop = (0.38, 0.64, 0.279) if law == "JopForterrePouliquen" else None
    case = gh.eval_case(tmp_path / "c", gh.Model(law=law, jop=jop, write_fields=()))
    states = [(1.0, 1e299), (1e-3, 1e299), (-1e299, 1e299), (1e299, 1e299), (1e299, 1.0), (1e299, 0.0)]
    rows = _values(gh.ekteval(case, "-state", "(" + " ".join(f"({p!r} {g!r})" for p, g in states) + ")"))
    assert rows.shape[0] == len(states) and np.all(np.isfinite(rows)), rows
    assert np.all(rows[:, -1] > 0)


@pytest.mark.parametrize("entries,fragments", [
    (dict(d=1e28), ["'d' = 1e+28", "d sqrt(rho_p/pMin)", "legal d sqrt(rho_p/pMin) < 1e30"]),
    (dict(d=1e20, pMin=1e-280), ["'pMin' = 1e-280", "legal d sqrt(rho_p/pMin) < 1e30"]),
    (dict(d=1e150, rho_p=1e290, rho=1.0), ["'rho_p' = 1e+290", "too large to form I"]),
])
def test_grain_scale_that_overflows_I_is_refused(openfoam, tmp_path, entries, fragments):
    case = gh.eval_case(tmp_path / "c", gh.Model(write_fields=(), **entries))
    _refused(case, fragments)


# --- 2. non-finite fields in a real solver -------------------------------------------------------

_write_binary_internal = gh.write_binary_internal


N_CELLS = 100   # the cavity template


def _bad_p(kind: str) -> np.ndarray:
    p = np.ones(N_CELLS)
    if kind == "one NaN":
        p[7] = np.nan
    elif kind == "Inf":
        p[[3, 50]] = np.inf
    return p


NONFINITE = [
    # (id, field, values, fragments)
    ("p one NaN", "p", _bad_p("one NaN"), ["field 'p': 1 of 100 cells"]),
    ("p +Inf in 2 cells", "p", _bad_p("Inf"), ["field 'p': 2 of 100 cells"]),
    ("U NaN in 3 cells", "U", np.where(np.arange(N_CELLS)[:, None] % 40 == 1, np.nan, 0.0) * np.ones((1, 3)),
     ["field 'U': 3 of 100 cells"]),
    ("U NaN everywhere", "U", np.full((N_CELLS, 3), np.nan), ["field 'U': 100 of 100 cells"]),
    # (+-Inf in U is not here: OpenFOAM's own flux phi = U_f . S_f forms Inf * 0 before the model
    # is built, which traps in the solver under FOAM_SIGFPE; docs/extremes.md says so)
]


@pytest.mark.parametrize("trap", ["true", "false"], ids=["FOAM_SIGFPE on", "FOAM_SIGFPE off"])
@pytest.mark.parametrize("name,field,values,fragments", NONFINITE, ids=[c[0] for c in NONFINITE])
def test_nonfinite_field_stops_the_solver(openfoam, tmp_path, monkeypatch, trap, name, field, values, fragments):
    monkeypatch.setenv("FOAM_SIGFPE", trap)
    case = gh.make_case(tmp_path / "case", "cavity", gh.Model(), "pimpleFoam")
    _write_binary_internal(case / "0" / field, values)
    proc = gh.run(["pimpleFoam"], case, check=False, timeout=120)
    msg = proc.stdout + proc.stderr
    assert ("trapFpe: Floating point exception trapping enabled" in msg) == (trap == "true")
    assert proc.returncode == 1, msg[-3000:]                     # FatalError, not a signal
    assert "sigFpe" not in msg and "#0 " not in msg, msg[-3000:]
    for fragment in ["FOAM FATAL ERROR", "non-finite values (NaN or Inf) at time 0", *fragments]:
        assert fragment in msg, f"{fragment!r} not in:\n{msg[-3000:]}"
    assert not [p for p in case.iterdir() if p.name != "0" and p.name.replace(".", "").isdigit()]


# --- 3. silent acceptances -----------------------------------------------------------------------

@pytest.mark.parametrize("p_value,floored", [("1", False), ("100", False), ("-1", True), ("-50", True)])
def test_floored_pressure_is_counted_and_warned(openfoam, tmp_path, p_value, floored):
    """Write-time line: 'N at pMin'; a warning naming the pressure when most cells are floored."""
    case = gh.make_case(tmp_path / "case", "cavity", gh.Model(), "pimpleFoam")
    pfile = case / "0" / "p"
    pfile.write_text(pfile.read_text().replace("internalField   uniform 1;", f"internalField   uniform {p_value};"))
    control = case / "system" / "controlDict"
    gh.set_entry(control, "endTime", "0.002")
    gh.set_entry(control, "writeInterval", "1")
    gh.set_entry(control, "writeControl", "timeStep")
    # p is relative in the closed cavity: its level is pRefValue, put it where the test wants it
    solution = case / "system" / "fvSolution"
    solution.write_text(solution.read_text().replace("pRefValue       1;", f"pRefValue       {p_value};"))
    gh.run(["pimpleFoam"], case, timeout=120)
    log = (case / "log.pimpleFoam").read_text()
    lines = [ln for ln in log.splitlines() if re.match(r"granularMuI nu: \d+ cells, ", ln)]
    assert lines, log[-2000:]
    counts = [int(m.group(1)) for m in (re.search(r", (\d+) at pMin \(p <= pMin\)", ln) for ln in lines) if m]
    assert len(counts) == len(lines), lines
    warned = "is at or below pMin" in log
    if floored:
        assert counts[0] > N_CELLS // 2 and warned, lines
        assert "pressure 'p'" in log and "of 100 cells of the granular region" in log
    else:
        assert counts[0] < N_CELLS // 2 and not warned, lines


@pytest.mark.parametrize("model,template,fragments", [
    (dict(rho=2600.0), "cavity", ["'rho' = 2600", "'rho_p' = 2500", "rho/rho_p = 1.04 > 1", "rho <= rho_p"]),
    (dict(rho=1e6), "cavity", ["'rho' = 1000000", "solid fraction"]),
    (dict(rho_p=1000.0), "cavity", ["'rho' = 1500", "'rho_p' = 1000", "rho/rho_p = 1.5"]),
    (dict(rho=None, rho_p=1200.0), "column", ["'rho' = 1500", "'rho_p' = 1200"]),   # the phase's rho
])
def test_bulk_density_above_grain_density_is_refused(openfoam, tmp_path, model, template, fragments):
    case = gh.eval_case(tmp_path / "c", gh.Model(write_fields=(), **model), template=template)
    _refused(case, ["Bulk density", *fragments])


def test_bulk_density_equal_to_grain_density_is_legal(openfoam, tmp_path):
    case = gh.eval_case(tmp_path / "c", gh.Model(write_fields=(), rho=2500.0))
    assert np.all(np.isfinite(_values(gh.ekteval(case, "-I", "(0.1)"))))


# --- 5. messages in the user's terms ---------------------------------------------------------------

@pytest.mark.parametrize("typed", ["I", "mu", "3"])
def test_bare_word_writefields_gets_the_list_form(openfoam, tmp_path, typed):
    case = gh.eval_case(tmp_path / "c", gh.Model(write_fields=(), extra=f"writeFields {typed};"))
    _refused(case, [f"'writeFields' is '{typed}', not a list", f"writeFields ({typed});", "Valid fields"])


@pytest.mark.parametrize("where", ["<constant>", "<system>", "."])
def test_table_path_that_is_a_folder(openfoam, tmp_path, where):
    case = gh.eval_case(tmp_path / "c", gh.Model(law="tableFile", write_fields=(),
                                                 extra=f'file "{where}";'))
    msg = _refused(case, ["is a directory, not a table file", "ektfoam table"])
    assert "no such table file" not in msg


@pytest.mark.parametrize("entries,key", [
    (dict(d=1e-320), "'d'"), (dict(pMin=1e-310), "'pMin'"), (dict(rho_p=1e-305), "'rho_p'"),
])
def test_number_read_as_zero_is_explained(openfoam, tmp_path, entries, key):
    case = gh.eval_case(tmp_path / "c", gh.Model(write_fields=(), **entries))
    _refused(case, [key, "is out of range", "OpenFOAM reads a number of magnitude below about 1e-300 as 0"])


def test_unloaded_library_is_named(openfoam, tmp_path):
    """OpenFOAM's own 'Unknown viscosityModel type granularMuI': the runner adds the libs hint."""
    from ektfoam.cases.runner import CaseError, run_application

    case = gh.make_case(tmp_path / "case", "cavity", gh.Model(), "pimpleFoam")
    control = case / "system" / "controlDict"
    control.write_text(re.sub(r"libs\s*\([^)]*\);", "", control.read_text()))
    with pytest.raises(CaseError) as err:
        run_application("pimpleFoam", case, timeout=120)
    first = str(err.value).splitlines()[0]
    assert "Unknown viscosityModel type granularMuI" in first
    assert 'libs ("libektRheology.so");' in first and "system/controlDict" in first
    shutil.rmtree(case)


# --- 4. corrupted field files: `ektfoam advise` names the file and the time, leaves nothing -----

@pytest.fixture(scope="module")
def finished_cavity(tmp_path_factory, openfoam) -> Path:
    case = gh.make_case(tmp_path_factory.mktemp("finished") / "cavity", "cavity", gh.Model(), "pimpleFoam")
    control = case / "system" / "controlDict"
    gh.set_entry(control, "endTime", "0.0002")
    gh.run(["pimpleFoam"], case, timeout=120)
    return case


@pytest.mark.parametrize("damage", ["garbage", "truncated", "wrong size"])
def test_corrupted_field_names_file_and_time(tmp_path, finished_cavity, damage):
    import subprocess

    case = tmp_path / "case"
    shutil.copytree(finished_cavity, case)
    latest = gh.times(case)[-1]
    field = case / latest / "p"
    text = field.read_text()
    if damage == "garbage":
        field.write_text("FoamFile { format ascii; class volScalarField; }\ninternalField {{{ (\n")
    elif damage == "truncated":
        field.write_text(text[: len(text) // 2])
    else:
        head, rest = text.split("internalField", 1)
        field.write_text(head + "internalField nonuniform List<scalar> 3 (1 2 3);" + rest.split(";", 1)[1])
    r = subprocess.run([sys.executable, "-m", "ektfoam.cli", "advise", str(case), "--json",
                        str(tmp_path / "report" / "r.json")], capture_output=True, text=True, timeout=300)
    lines = [ln for ln in r.stderr.splitlines() if ln.strip()]
    assert r.returncode == 2 and len(lines) == 1 and "Traceback" not in r.stderr, r.stderr[-2000:]
    assert f"{latest}/p" in lines[0] and f"at time {latest}" in lines[0], lines[0]
    assert not (tmp_path / "report").exists()


# --- Robustness, round 3 (issue 25): huge doubles in the new terms, word entries ---------------

JOP = (0.38, 0.64, 0.279)
# up to the largest number OpenFOAM's reader takes; 1e155: SIGFPE in mu_inf I^2 before
HUGE_I_JOP = [1e-3, 1.0, 1e100, 1e154, 1e155, 1e200, 1e300]


def _jop_exact(I: float, mu_inf: float) -> tuple[float, float]:
    """mu and d mu/d ln I of Barker & Gray's form in exact rational arithmetic (no overflow)."""
    from fractions import Fraction as F

    mu_s, mu_2, I_0 = (F(v) for v in JOP)
    i, m = F(I), F(mu_inf)
    mu = (mu_s * I_0 + mu_2 * i + m * i * i) / (I_0 + i)
    dmu = i * ((mu_2 - mu_s) * I_0 + m * i * (i + 2 * I_0)) / (i + I_0) ** 2
    return float(mu), float(dmu)


@pytest.mark.parametrize("mu_inf", [0.05, 1.0])
def test_jop_mu_inf_is_total_up_to_huge_I(openfoam, tmp_path, mu_inf):
    """JFP with mu_inf: mu ~ mu_inf I finite up to the largest I (the kernel's I -> inf), its
    slope and the well-posedness criterion too (C held large where mu^2 would overflow)."""
    case = gh.eval_case(tmp_path / "c", gh.Model(law="JopForterrePouliquen", jop=JOP, write_fields=(),
                                                 extra=f"mu_inf {mu_inf!r};"))
    proc = gh.ekteval(case, "-I", gh.fmt_list(HUGE_I_JOP), "-derivatives", check=False)
    assert proc.returncode == 0 and "sigFpe" not in proc.stdout + proc.stderr, (proc.stdout + proc.stderr)[-2000:]
    _, cols, rows = gh.parse_ekteval(proc.stdout)
    assert rows.shape[0] == len(HUGE_I_JOP) and np.all(np.isfinite(rows))
    exact = np.array([_jop_exact(I, mu_inf) for I in HUGE_I_JOP])
    np.testing.assert_allclose(rows[:, cols.index("mu")], exact[:, 0], rtol=1e-12)
    np.testing.assert_allclose(rows[:, cols.index("dmu_dlnI")], exact[:, 1], rtol=1e-12)
    proc = gh.ekteval(case, "-I", gh.fmt_list(HUGE_I_JOP), "-wellposedness", check=False)
    assert proc.returncode == 0 and "sigFpe" not in proc.stdout + proc.stderr, (proc.stdout + proc.stderr)[-2000:]
    _, cols, rows = gh.parse_ekteval(proc.stdout)
    assert np.all(np.isfinite(rows))
    C = rows[:, cols.index("C")]
    mu, n = exact[:, 0], exact[:, 1] / exact[:, 0]
    with np.errstate(over="ignore"):
        C_exact = 4 * n * n - 4 * n + (mu * (1 - n / 2)) ** 2
    big = C_exact > 1e299
    np.testing.assert_allclose(C[~big], C_exact[~big], rtol=1e-9)
    assert np.all(C[big] >= 1e299)       # ill-posed beyond doubt: mu (1 - n/2) above 1e150


STRESS_LAWS = {
    "EKTdirect": dict(),
    "JFP mu_inf 1": dict(law="JopForterrePouliquen", jop=JOP, extra="mu_inf 1;"),
}
STRESS_REGS = {
    "cap": ("cap", {"nuMax": 0.05, "nuMin": 1e-5}),
    "cap nuMax 1e200": ("cap", {"nuMax": 1e200, "nuMin": 1e-5}),
    "additive": ("additive", {"delta": 1e-3}),            # gammaDot^2 overflowed (SIGFPE) before
    "additive delta 1e200": ("additive", {"delta": 1e200}),
    "Papanastasiou": ("Papanastasiou", {"m": 1e3}),
    "none": ("none", {}),
}
HUGE_STATES = [(1e299, 1e299), (1.0, 1e299), (1e-3, 1e299), (1e299, 0.0), (1e-3, 1e200), (1e299, 1e-3),
               (1e299, 1e160)]


@pytest.mark.parametrize("reg", list(STRESS_REGS))
@pytest.mark.parametrize("law", list(STRESS_LAWS))
def test_huge_strain_rate_and_stress_through_every_regularisation(openfoam, tmp_path, law, reg):
    """Round 2 held I and rho p at the largest double with regularisation cap; the others (and
    the stress of mu_inf I) overflowed: additive formed gammaDot^2, none nuLimit gammaDot,
    Papanastasiou tau m."""
    name, coeffs = STRESS_REGS[reg]
    case = gh.eval_case(tmp_path / "c", gh.Model(write_fields=(), regularisation=name, reg=coeffs,
                                                 **STRESS_LAWS[law]))
    states = "(" + " ".join(f"({p!r} {g!r})" for p, g in HUGE_STATES) + ")"
    for kinematic in ((), ("-kinematic",)):
        proc = gh.ekteval(case, "-state", states, *kinematic, check=False)
        out = proc.stdout + proc.stderr
        assert proc.returncode == 0 and "sigFpe" not in out, out[-2000:]
        rows = _values(proc)
        assert rows.shape[0] == len(HUGE_STATES) and np.all(np.isfinite(rows)), rows
        assert np.all(rows[:, -1] > 0)


@pytest.mark.parametrize("value,shown", [("1e300", "1e+300"), ("1.5", "1.5"), ("-0.1", "-0.1")])
def test_unphysical_mu_inf_is_refused(openfoam, tmp_path, value, shown):
    case = gh.eval_case(tmp_path / "c", gh.Model(law="JopForterrePouliquen", jop=JOP, write_fields=(),
                                                 extra=f"mu_inf {value};"))
    _refused(case, [f"Entry 'mu_inf' (high-I term of Barker & Gray (2017)", f") = {shown} is out of range",
                    "legal 0 <= mu_inf <= 1"])


@pytest.mark.parametrize("rho", [0.5, 1e-3])
def test_light_bulk_density_with_kinematic_pressure(openfoam, tmp_path, rho):
    """rho < 1 kg/m3 (legal: > 0): the overflow guard of rho p was itself largest/rho, an
    overflow (SIGFPE at the first evaluation of any kinematic pressure)."""
    model = gh.Model(write_fields=(), rho=rho)
    case = gh.eval_case(tmp_path / "c", model)
    p, g = np.array([1.0, 1e3]), np.array([1.0, 10.0])
    proc = gh.ekteval(case, "-state", "(" + " ".join(f"({float(a)!r} {float(b)!r})" for a, b in zip(p, g)) + ")",
                      "-kinematic", check=False)
    assert proc.returncode == 0 and "sigFpe" not in proc.stdout + proc.stderr, (proc.stdout + proc.stderr)[-2000:]
    rows = _values(proc)
    np.testing.assert_allclose(rows[:, -1], model.nu(p, True, g, rho), rtol=1e-9)


@pytest.mark.parametrize("model,fragments", [
    (dict(law="1"), ["Entry 'law' (the mu(I) curve", "= 1 is not legal: legal law is one word"]),
    (dict(pressure="1"), ["Entry 'pressure' (name of the pressure field) = 1 is not legal",
                          "legal pressure is one word (a name)"]),
    (dict(regularisation="2", reg={}), ["Entry 'regularisation' (the regularisation of gammaDot -> 0) = 2",
                                        "legal regularisation is one of"]),
    (dict(law="EKTtable", extra="belowRange 3;"), ["Entry 'belowRange'", "= 3 is not legal",
                                                   "legal belowRange is one of"]),
    (dict(extra="interface (mixture alphaWeighted);"),
     ["Entry 'interface'", "= ( mixture alphaWeighted ) is not legal", "legal interface is one of"]),
    (dict(extra="lowIRegularisation 0;"), ["Entry 'lowIRegularisation'", "legal lowIRegularisation is one of"]),
], ids=["law 1", "pressure 1", "regularisation 2", "belowRange 3", "interface (list)", "lowIRegularisation 0"])
def test_word_entry_given_a_number_or_list_is_refused(openfoam, tmp_path, model, fragments):
    """Before: OpenFOAM's 'Wrong token type - expected word, found on line 9: label 1', without
    the entry's meaning or what is legal."""
    case = gh.eval_case(tmp_path / "c", gh.Model(write_fields=(), **model))
    msg = _refused(case, fragments)
    assert "Wrong token type" not in msg
