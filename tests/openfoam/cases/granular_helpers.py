"""Helpers of the granularMuI tests: case set-up, runs, exact field reading, and an independent
Python statement of what the model must compute.

The expected viscosity is written here from docs/configuration.md and docs/theory.md (pressure
floor, kinematic conversion, I, the regularisations), with mu(I) from the Python reference
``ektfoam.EKT`` or the closed-form Jop-Forterre-Pouliquen law, never from the C++ output.
"""
from __future__ import annotations

import math
import os
import shutil
import subprocess
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ektfoam.model import EKT

CASES = Path(__file__).resolve().parent

#: Coefficients shared by the test variants (SI units)
BASE = {
    "d": 1e-3,
    "rho_p": 2500.0,
    "rho": 1500.0,
    "pMin": 1e-3,
}


@dataclass
class Model:
    """A granularMuICoeffs variant and the Python statement of its viscosity."""

    law: str = "EKTdirect"
    e_n: float = 0.7
    mu_p: float = 0.5
    tolerance: float | None = None          # EKTtable
    jop: tuple[float, float, float] | None = None  # (mu_s, mu_2, I_0)
    regularisation: str = "cap"
    reg: dict[str, float] = field(default_factory=lambda: {"nuMax": 0.05, "nuMin": 1e-5})
    d: float = BASE["d"]
    rho_p: float = BASE["rho_p"]
    rho: float | None = BASE["rho"]          # None: taken from the enclosing dictionary
    pMin: float = BASE["pMin"]
    pressure: str | None = None
    write_fields: tuple[str, ...] = ("I", "mu", "alpha", "L", "pressure")
    extra: str = ""                          # raw entries appended (bad-input tests)

    def coeffs(self) -> str:
        """The granularMuICoeffs body."""
        lines = [f"d {self.d!r};", f"rho_p {self.rho_p!r};"]
        if self.rho is not None:
            lines.append(f"rho {self.rho!r};")
        lines.append(f"pMin {self.pMin!r};")
        if self.pressure:
            lines.append(f"pressure {self.pressure};")
        lines.append(f"law {self.law};")
        if self.law.startswith("EKT"):
            lines += [f"e_n {self.e_n!r};", f"mu_p {self.mu_p!r};"]
        if self.tolerance is not None:
            lines.append(f"tolerance {self.tolerance!r};")
        if self.jop is not None:
            lines += [f"mu_s {self.jop[0]!r};", f"mu_2 {self.jop[1]!r};", f"I_0 {self.jop[2]!r};"]
        lines.append(f"regularisation {self.regularisation};")
        lines += [f"{k} {v!r};" for k, v in self.reg.items()]
        if self.write_fields:
            lines.append(f"writeFields ({' '.join(self.write_fields)});")
        if self.extra:
            lines.append(self.extra)
        return "\n        ".join(lines)

    # --- the Python statement of the model -------------------------------------------------

    def mu(self, I: np.ndarray) -> np.ndarray:
        I = np.asarray(I, dtype=float)
        if self.jop is not None:
            mu_s, mu_2, I_0 = self.jop
            return mu_s + (mu_2 - mu_s) * I / (I + I_0)
        return np.asarray(EKT(self.e_n, self.mu_p).mu(I), dtype=float)

    def alpha(self, I: np.ndarray) -> np.ndarray:
        return np.asarray(EKT(self.e_n, self.mu_p).volume_fraction(np.asarray(I, float)), float)

    def correlation_length(self, alpha: np.ndarray) -> np.ndarray:
        return np.asarray(EKT(self.e_n, self.mu_p).correlation_length(np.asarray(alpha, float)), float)

    def p_pa(self, p: np.ndarray, kinematic: bool, rho: float) -> np.ndarray:
        p_pa = rho * np.asarray(p, float) if kinematic else np.asarray(p, float)
        return np.maximum(p_pa, self.pMin)

    def inertial_number(self, p_pa: np.ndarray, gamma_dot: np.ndarray) -> np.ndarray:
        return gamma_dot * self.d / np.sqrt(p_pa / self.rho_p)

    def regularise(self, tau: np.ndarray, g: np.ndarray) -> np.ndarray:
        """nu from tau = mu p/rho [m2/s2] and the strain rate (docs/configuration.md)."""
        tau = np.asarray(tau, float)
        g = np.asarray(g, float)
        with np.errstate(divide="ignore", invalid="ignore"):
            if self.regularisation == "cap":
                nu = np.where(tau >= self.reg["nuMax"] * g, self.reg["nuMax"], tau / g)
                return np.where(nu <= self.reg["nuMin"], self.reg["nuMin"], nu)
            if self.regularisation == "additive":
                return tau / np.sqrt(g**2 + self.reg["delta"] ** 2)
            if self.regularisation == "Papanastasiou":
                m = self.reg["m"]
                z = m * g
                factor = np.where(z > 0, -np.expm1(-z) / np.where(z > 0, z, 1.0), 1.0)
                return tau * m * factor
            if self.regularisation == "none":
                # infinite viscosity (gammaDot = 0) replaced by the finite nuLimit = 1e150
                return np.where(tau >= 1e150 * g, 1e150, tau / g)
        raise ValueError(self.regularisation)

    def nu(self, p: np.ndarray, kinematic: bool, gamma_dot: np.ndarray, rho: float,
           phase_alpha: np.ndarray | None = None, alpha_small: float = 0.01) -> np.ndarray:
        """nu of the model; with ``phase_alpha`` (interFoam, interface alphaWeighted, the default
        there) the stress is divided by max(alpha, alpha_small) before the regularisation."""
        p_pa = self.p_pa(p, kinematic, rho)
        I = self.inertial_number(p_pa, gamma_dot)
        tau = self.mu(I) * p_pa / rho
        if phase_alpha is not None:
            tau = tau / np.maximum(np.asarray(phase_alpha, float), alpha_small)
        return self.regularise(tau, gamma_dot)


# --- cases -----------------------------------------------------------------------------------

def env() -> dict[str, str]:
    e = dict(os.environ)
    e.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
    e.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    e.setdefault("OMPI_MCA_rmaps_base_oversubscribe", "1")
    return e


def run(args: list[str], case: Path, check: bool = True, timeout: float = 300,
        log: str | None = None) -> subprocess.CompletedProcess[str]:
    """Run an OpenFOAM command in ``case``; its output goes to ``log.<name>``."""
    proc = subprocess.run(args, cwd=case, capture_output=True, text=True, env=env(), timeout=timeout)
    (case / f"log.{log or Path(args[0]).name}").write_text(proc.stdout + proc.stderr)
    if check:
        assert proc.returncode == 0, f"{' '.join(args)} failed:\n{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}"
    return proc


def set_entry(path: Path, key: str, value: str) -> None:
    """Replace the first top-level ``key value;`` line of an OpenFOAM dictionary file."""
    lines = path.read_text().splitlines()
    for i, line in enumerate(lines):
        parts = line.split()
        if parts and parts[0] == key and line.rstrip().endswith(";"):
            indent = line[: len(line) - len(line.lstrip())]
            lines[i] = f"{indent}{key} {value};"
            path.write_text("\n".join(lines) + "\n")
            return
    raise KeyError(f"{key} not in {path}")


def write_transport(case: Path, model: Model, template: str) -> None:
    if template == "cavity":
        text = (
            'FoamFile { version 2.0; format ascii; class dictionary; object transportProperties; }\n'
            "transportModel  granularMuI;\n"
            f"granularMuICoeffs\n{{\n        {model.coeffs()}\n}}\n"
        )
    else:
        rho = BASE["rho"]
        text = (
            'FoamFile { version 2.0; format ascii; class dictionary; object transportProperties; }\n'
            "phases (granular air);\n"
            f"granular\n{{\n    transportModel granularMuI;\n    rho {rho!r};\n"
            f"    granularMuICoeffs\n    {{\n        {model.coeffs()}\n    }}\n}}\n"
            "air { transportModel Newtonian; nu 1.48e-05; rho 1; }\nsigma 0;\n"
        )
    (case / "constant" / "transportProperties").write_text(text)


def make_case(dst: Path, template: str, model: Model, application: str, mesh: bool = True) -> Path:
    """Copy a template to ``dst``, restore 0, write the model, set the application, blockMesh."""
    shutil.copytree(CASES / template, dst)
    shutil.copytree(dst / "0.orig", dst / "0")
    write_transport(dst, model, template)
    control = dst / "system" / "controlDict"
    set_entry(control, "application", application)
    if application == "simpleFoam":
        set_entry(control, "deltaT", "1")
        set_entry(control, "endTime", "4")
        schemes = dst / "system" / "fvSchemes"
        schemes.write_text(schemes.read_text().replace("default         Euler;", "default         steadyState;"))
    if mesh:
        run(["blockMesh"], dst)
        if template == "column":
            run(["setFields"], dst)
    return dst


# --- fields ----------------------------------------------------------------------------------

def write_binary_internal(path: Path, values: np.ndarray) -> None:
    """Rewrite a field file's internalField in binary (ascii cannot hold NaN: the reader refuses)."""
    import re

    text = path.read_text()
    a = np.ascontiguousarray(values, dtype="<f8")
    kind = "scalar" if a.ndim == 1 else "vector"
    head, rest = text.split("internalField", 1)
    tail = rest.split(";", 1)[1]
    head = re.sub(r"format\s+ascii;", "format      binary;", head)
    data = f"internalField   nonuniform List<{kind}> {a.shape[0]}\n(".encode() + a.tobytes() + b")\n;"
    path.write_bytes(head.encode() + data + tail.encode())


def read_internal(case: Path, time: str, name: str) -> np.ndarray:
    """The internal field, exact (foamlib parses every digit of writePrecision 17)."""
    from foamlib import FoamFieldFile

    return np.asarray(FoamFieldFile(case / time / name).internal_field, dtype=float)


def times(case: Path) -> list[str]:
    out = []
    for p in case.iterdir():
        try:
            float(p.name)
        except ValueError:
            continue
        if p.is_dir():
            out.append(p.name)
    return sorted(out, key=float)


def strain_rate(case: Path, time: str, n_cells: int) -> np.ndarray:
    """sqrt(2)|symm(grad U)| from the grad(U) written by ``postProcess -func 'grad(U)'``."""
    G = read_internal(case, time, "grad(U)")
    if G.ndim == 1:  # uniform
        G = np.broadcast_to(G, (n_cells, 9))
    G = G.reshape(-1, 3, 3)
    S = 0.5 * (G + np.transpose(G, (0, 2, 1)))
    return math.sqrt(2.0) * np.sqrt(np.einsum("nij,nij->n", S, S))


def field_or_uniform(case: Path, time: str, name: str, n_cells: int) -> np.ndarray:
    a = read_internal(case, time, name)
    return np.broadcast_to(a, (n_cells,)) if a.ndim == 0 else a


def rel_err(a: np.ndarray, b: np.ndarray) -> float:
    a = np.asarray(a, float)
    b = np.asarray(b, float)
    assert a.shape == b.shape, (a.shape, b.shape)
    assert np.all(np.isfinite(a)), "non-finite values in the OpenFOAM field"
    return float(np.max(np.abs(a - b) / np.abs(b)))


# --- ektEval ---------------------------------------------------------------------------------

def ekteval(case: Path, *args: str, check: bool = True) -> subprocess.CompletedProcess[str]:
    proc = subprocess.run(["ektEval", "-case", str(case), *args], capture_output=True, text=True,
                          env=env(), timeout=120)
    if check:
        assert proc.returncode == 0, proc.stdout + proc.stderr
    return proc


def parse_ekteval(stdout: str) -> tuple[list[str], list[str], np.ndarray]:
    """(header lines, column names, rows) of an ektEval output."""
    header = [line for line in stdout.splitlines() if line.startswith("#")]
    rows = [[float(x) for x in line.split()] for line in stdout.splitlines()
            if line.strip() and not line.startswith("#")]
    columns = header[-1].lstrip("#").split()
    return header, columns, np.array(rows, dtype=float)


def eval_case(dst: Path, model: Model, template: str = "cavity") -> Path:
    """A case folder holding only what ektEval reads (controlDict, transportProperties)."""
    (dst / "system").mkdir(parents=True)
    (dst / "constant").mkdir()
    shutil.copy(CASES / template / "system" / "controlDict", dst / "system" / "controlDict")
    write_transport(dst, model, template)
    return dst


def fmt_list(values) -> str:
    return "(" + " ".join(repr(float(v)) for v in values) + ")"
