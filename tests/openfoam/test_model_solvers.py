"""granularMuI inside four OpenFOAM solvers: the written viscosity equals the model's equation
evaluated in Python from the written pressure and the strain rate recomputed from the written
velocity (``postProcess -func 'grad(U)'``, sqrt(2)|symm(grad U)|), with mu(I) from ektfoam.EKT.

When the solvers call correct() (v1912 sources): simpleFoam and pimpleFoam after the pressure
corrector, so nu(t_n) uses U(t_n), p(t_n); nonNewtonianIcoFoam and interFoam at the start of the
step, so nu(t_n) uses U(t_{n-1}), p(t_{n-1}). Every step is written (writePrecision 17).
"""
from __future__ import annotations

import re
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent / "cases"))
import granular_helpers as gh  # noqa: E402

from ektfoam.model import EKT  # noqa: E402

N_CELLS = 100
#: (template, pressure kinematic?, correct() lags the written fields by one step?)
SOLVERS = {
    "simpleFoam": ("cavity", True, False),
    "pimpleFoam": ("cavity", True, False),
    "nonNewtonianIcoFoam": ("cavity", True, True),
    "interFoam": ("column", False, True),
}


def run_case(tmp_path: Path, solver: str, model: gh.Model) -> Path:
    template, _, _ = SOLVERS[solver]
    if template == "column":
        model.rho = None  # the phase's rho (1500) is the model's
    case = gh.make_case(tmp_path / solver, template, model, solver)
    gh.run([solver], case)
    gh.run(["postProcess", "-func", "grad(U)"], case, log="postProcess.grad")
    return case


def check_case(case: Path, solver: str, model: gh.Model, tol: float) -> dict[str, float]:
    """Compare every written step; return the max relative errors."""
    template, kinematic, lag = SOLVERS[solver]
    nu_name = "nu1" if template == "column" else "nu"
    rho = gh.BASE["rho"]
    ts = gh.times(case)
    errs: dict[str, float] = {"nu": 0.0}
    n_checked = 0
    n_unclamped = 0
    for k, t in enumerate(ts):
        if float(t) == 0:
            continue
        src = ts[k - 1] if lag else t
        if template == "column" and float(src) == 0:
            continue  # interFoam builds p from p_rgh at start: not written at 0
        p = gh.field_or_uniform(case, src, "p", N_CELLS)
        g = gh.strain_rate(case, src, N_CELLS)
        nu = gh.field_or_uniform(case, t, nu_name, N_CELLS)
        # interFoam: interface alphaWeighted (the default in a phase), with the alpha of this
        # step (the mixture is corrected after the alpha solve, before the momentum solve)
        a = gh.field_or_uniform(case, t, "alpha.granular", N_CELLS) if template == "column" else None
        expected = model.nu(p, kinematic, g, rho, phase_alpha=a)
        errs["nu"] = max(errs["nu"], gh.rel_err(nu, expected))
        if model.regularisation == "cap":
            n_unclamped += int(np.sum((expected > model.reg["nuMin"]) & (expected < model.reg["nuMax"])))
        # the optional fields, computed with the same state
        p_pa = model.p_pa(p, kinematic, rho)
        I = model.inertial_number(p_pa, g)
        wf = set(model.write_fields)
        if "I" in wf:
            I_of = gh.field_or_uniform(case, t, "I", N_CELLS)
            errs["I"] = max(errs.get("I", 0.0), float(np.max(np.abs(I_of - I) / np.maximum(I, 1e-300))))
        if "mu" in wf:
            errs["muI"] = max(errs.get("muI", 0.0), gh.rel_err(gh.field_or_uniform(case, t, "muI", N_CELLS),
                                                                 model.mu(I)))
        if "alpha" in wf:
            errs["alphaEKT"] = max(errs.get("alphaEKT", 0.0),
                                   gh.rel_err(gh.field_or_uniform(case, t, "alphaEKT", N_CELLS), model.alpha(I)))
        if "pressure" in wf:
            errs["pGranular"] = max(errs.get("pGranular", 0.0),
                                    gh.rel_err(gh.field_or_uniform(case, t, "pGranular", N_CELLS), p_pa))
        n_checked += 1
    assert n_checked >= 3, f"only {n_checked} steps compared in {case}"
    if model.regularisation == "cap":  # the mu(I) p/(rho gammaDot) branch itself is exercised
        assert n_unclamped >= 20, n_unclamped
    for name, e in errs.items():
        assert e <= tol, (name, e, tol)
    return errs


CASES_DIRECT = [
    ("simpleFoam", 0.5),
    ("pimpleFoam", 0.0),
    ("nonNewtonianIcoFoam", 0.5),
    ("interFoam", 0.5),
]


@pytest.mark.parametrize("solver,mu_p", CASES_DIRECT)
def test_direct_law_in_solver(openfoam, tmp_path, solver, mu_p, record_property):
    wf = ("I", "mu", "alpha", "L", "pressure") if solver != "interFoam" else ("I", "mu", "alpha", "pressure")
    model = gh.Model(law="EKTdirect", mu_p=mu_p, write_fields=wf,
                     reg={"nuMax": 0.1 if solver == "interFoam" else 0.05, "nuMin": 1e-5})
    case = run_case(tmp_path, solver, model)
    errs = check_case(case, solver, model, tol=1e-8)
    record_property("max_rel_err", errs)
    print(solver, errs)
    # the correlation length field is the theory's L(alpha)
    if "L" in wf:
        t = gh.times(case)[-1]
        alpha = gh.field_or_uniform(case, t, "alphaEKT", N_CELLS)
        assert gh.rel_err(gh.field_or_uniform(case, t, "Lcorr", N_CELLS),
                          model.correlation_length(alpha)) <= 1e-10


@pytest.mark.parametrize("solver", ["pimpleFoam", "interFoam"])
def test_table_law_in_solver(openfoam, tmp_path, solver, record_property):
    tol = 1e-8
    model = gh.Model(law="EKTtable", tolerance=tol, write_fields=("I", "mu", "alpha"),
                     reg={"nuMax": 0.1 if solver == "interFoam" else 0.05, "nuMin": 1e-5})
    case = run_case(tmp_path, solver, model)
    # I above I_max (pressure floored) holds the I_max values, unlike the theory: only cells
    # inside the table range are compared with the theory at the table tolerance
    errs = check_case_in_range(case, solver, model, tol)
    record_property("max_rel_err", errs)


def check_case_in_range(case: Path, solver: str, model: gh.Model, tol: float) -> dict[str, float]:
    template, kinematic, lag = SOLVERS[solver]
    nu_name = "nu1" if template == "column" else "nu"
    rho = gh.BASE["rho"]
    ts = gh.times(case)
    worst = 0.0
    n_in = 0
    for k, t in enumerate(ts[1:], start=1):
        src = ts[k - 1] if lag else t
        if template == "column" and float(src) == 0:
            continue
        p = gh.field_or_uniform(case, src, "p", N_CELLS)
        g = gh.strain_rate(case, src, N_CELLS)
        I = model.inertial_number(model.p_pa(p, kinematic, rho), g)
        held = np.minimum(I, 10.0)  # above I_max the table holds its I_max values
        nu = gh.field_or_uniform(case, t, nu_name, N_CELLS)
        p_pa = model.p_pa(p, kinematic, rho)
        tau = model.mu(held) * p_pa / rho
        if template == "column":  # interface alphaWeighted, the default in an interFoam phase
            tau = tau / np.maximum(gh.field_or_uniform(case, t, "alpha.granular", N_CELLS), 0.01)
        expected = model.regularise(tau, g)
        worst = max(worst, gh.rel_err(nu, expected))
        n_in += int(np.sum((I >= 1e-8) & (I <= 10)))
    assert n_in > 50, n_in
    assert worst <= tol, worst
    return {"nu": worst}


@pytest.mark.parametrize("regularisation,reg", [
    ("additive", {"delta": 10.0}),
    ("Papanastasiou", {"m": 0.05}),
])
def test_regularisations_in_solver(openfoam, tmp_path, regularisation, reg):
    model = gh.Model(law="EKTdirect", regularisation=regularisation, reg=reg, write_fields=("I",))
    case = run_case(tmp_path, "pimpleFoam", model)
    check_case(case, "pimpleFoam", model, tol=1e-8)


def test_jop_forterre_pouliquen_in_solver(openfoam, tmp_path):
    model = gh.Model(law="JopForterrePouliquen", jop=(0.38, 0.64, 0.279), write_fields=("I", "mu", "pressure"))
    case = run_case(tmp_path, "pimpleFoam", model)
    check_case(case, "pimpleFoam", model, tol=1e-12)


@pytest.mark.parametrize("regularisation,reg,expected", [
    ("cap", {"nuMax": 0.07, "nuMin": 1e-5}, lambda mu_s: 0.07),
    ("Papanastasiou", {"m": 0.05}, lambda mu_s: 0.05 * mu_s * 1.0),          # m mu_s p_k
    ("additive", {"delta": 10.0}, lambda mu_s: mu_s * 1.0 / 10.0),           # mu_s p_k/delta
])
def test_fluid_at_rest(openfoam, tmp_path, regularisation, reg, expected):
    """Lid at rest: the strain rate is 0 at construction and round-off (~1e-15 1/s) after a
    solve; nu is finite and at the gammaDot -> 0 limit (exact gammaDot = 0: test_ekteval)."""
    model = gh.Model(regularisation=regularisation, reg=reg, write_fields=("I",))
    case = gh.make_case(tmp_path / "rest", "cavity", model, "pimpleFoam")
    u = case / "0" / "U"
    u.write_text(u.read_text().replace("uniform (0.1 0 0)", "uniform (0 0 0)"))
    gh.run(["pimpleFoam"], case)
    mu_s = EKT(0.7, 0.5).mu_s
    for t in gh.times(case)[1:]:
        nu = gh.field_or_uniform(case, t, "nu", N_CELLS)
        assert np.all(gh.field_or_uniform(case, t, "I", N_CELLS) < 1e-15)
        np.testing.assert_allclose(nu, expected(mu_s), rtol=1e-12)


def test_report_only_at_write_times(openfoam, tmp_path):
    """One line per write time, counts summed over cells and equal to the written field's."""
    model = gh.Model(write_fields=())
    case = gh.make_case(tmp_path / "report", "cavity", model, "pimpleFoam")
    gh.set_entry(case / "system" / "controlDict", "writeInterval", "2")
    gh.set_entry(case / "system" / "controlDict", "endTime", "3e-4")  # 6 steps, writes at 2 4 6
    log = gh.run(["pimpleFoam"], case).stdout
    lines = re.findall(r"granularMuI nu: (\d+) cells, (\d+) at nuMax, (\d+) at nuMin", log)
    written = [t for t in gh.times(case) if float(t) > 0]
    assert len(written) == 3 and len(lines) == 3, (written, lines)
    for t, (n, n_cap, n_floor) in zip(written, lines):
        nu = gh.field_or_uniform(case, t, "nu", N_CELLS)
        assert int(n) == N_CELLS
        assert int(n_cap) == int(np.sum(nu == 0.05))
        assert int(n_floor) == int(np.sum(nu == 1e-5))
    assert "granularMuI nu: " not in log.split("Time = 5e-05\n")[1].split("Time = 0.0001\n")[0]


def test_table_range_report(openfoam, tmp_path):
    """With a narrow table, the cells outside it are counted in the write-time line."""
    model = gh.Model(law="EKTtable", extra="I_min 1e-3; I_max 0.1;", write_fields=("I",))
    case = gh.make_case(tmp_path / "range", "cavity", model, "pimpleFoam")
    log = gh.run(["pimpleFoam"], case).stdout
    lines = re.findall(r"(\d+) below I_min, (\d+) above I_max", log)
    assert len(lines) == 5
    for t, (below, above) in zip(gh.times(case)[1:], lines):
        I = gh.field_or_uniform(case, t, "I", N_CELLS)
        assert int(below) == int(np.sum(I < 1e-3)) and int(above) == int(np.sum(I > 0.1))
        assert int(below) + int(above) > 0
