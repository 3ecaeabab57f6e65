"""Validation of ``tutorials/nonLocal/inclinedPlane``: the granularEKT column against the steady
non-local reference ``ektfoam.non_local.incline(..., density="constant")``.

The reference uses the incompressible solver's momentum balance (constant bulk density rho of
granularMuICoeffs, ``p = rho g cos(theta) (h - y)``), the same material (d, rho_p, e_n, mu_p),
angle (constant/slope) and depth (the mesh), and the base condition of the case: the
Johnson-Jackson pair (``JohnsonJacksonEKTSlip`` on U, ``JohnsonJacksonEKTTheta`` on Theta, same
specularity and restitution) or no-slip and zero flux (``noSlip``, ``zeroGradient``).

Checks (tolerances in system/ektValidation):

- ``profileRms``: RMS of (u - u_ref) over the cells, relative to u_ref(h);
- ``ThetaRms``: RMS of (Theta - Theta_ref) over the cells, relative to max Theta_ref;
- ``nuRms``: RMS of nu - nu_ref (absolute) over the cells deeper than ``nuSkin`` grain
  diameters below the surface (the reference has a free-surface layer a fraction of a grain
  thick where nu falls to 0; the top cell cannot carry it);
- ``steadyChange``: relative change of the mean velocity over the last 10 % of the run.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np

from ..cases.read import as_float, cell_centres, dictionary, latest_time, scalar_field, vector_field
from .inclined_plane import mean_velocity_history
from .report import Check
from .spec import tolerances

DEFAULTS = {"profileRms": 0.01, "ThetaRms": 0.02, "nuRms": 0.01, "nuSkin": 1.0, "steadyChange": 1e-4}


def base_wall(case: Path, time: str) -> Any:
    """The reference wall of the case's base patch, from the U and Theta conditions of ``time``."""
    from foamlib import FoamFile

    from ..non_local import JohnsonJackson, NoSlipAdiabatic

    bu: Any = FoamFile(case / time / "U")["boundaryField"]
    bt: Any = FoamFile(case / time / "Theta")["boundaryField"]
    u, t = dict(bu["base"]), dict(bt["base"])
    ut, tt = str(u["type"]), str(t["type"])
    if ut == "JohnsonJacksonEKTSlip" and tt == "JohnsonJacksonEKTTheta":
        if float(u["specularity"]) != float(t["specularity"]):
            raise ValueError(f"{case}: base specularity differs between U and Theta")
        nm = t.get("nu_max")
        return JohnsonJackson(float(t["specularity"]), float(t["restitution"]), None if nm is None else float(nm))
    if ut == "noSlip" and tt == "zeroGradient":
        return NoSlipAdiabatic()
    raise ValueError(
        f"{case}: base conditions U {ut}, Theta {tt}: the reference knows JohnsonJacksonEKTSlip + "
        "JohnsonJacksonEKTTheta or noSlip + zeroGradient"
    )


def read_case(case: str | Path, time: str | None = None) -> dict[str, Any]:
    """Slope, material, base, depth and the sorted profiles of ``time`` (default: the latest)."""
    from foamlib import FoamFile

    case = Path(case)
    transport = dictionary(case / "constant" / "transportProperties")
    if str(transport.get("transportModel")) != "granularEKT":
        raise ValueError(f"{case}: transportModel must be granularEKT for kind nonLocalIncline")
    co = dict(transport["granularMuICoeffs"])
    slope = dictionary(case / "constant" / "slope")
    time = time or latest_time(case)
    if float(time) <= 0:
        raise FileNotFoundError(f"{case}: no result time directory; run the solver")
    points = np.asarray(FoamFile(case / "constant" / "polyMesh" / "points")[None], float)
    y0, y1 = float(points[:, 1].min()), float(points[:, 1].max())
    C = cell_centres(case, "0" if (case / "0" / "C").is_file() else time)
    n = C.shape[1]
    order = np.argsort(C[1])
    return {
        "case": case,
        "time": time,
        "theta": as_float(slope["theta"], "theta"),
        "g": as_float(slope["g"], "g"),
        "h": y1 - y0,
        "y": C[1][order] - y0,
        "u": vector_field(case, time, "U", n)[0][order],
        "T": scalar_field(case, time, "Theta", n)[order],
        "nu": scalar_field(case, time, "nuEKT", n)[order],
        "d": as_float(co["d"], "d"),
        "rho_p": as_float(co["rho_p"], "rho_p"),
        "rho": as_float(co["rho"], "rho"),
        "e_n": as_float(co["e_n"], "e_n"),
        "mu_p": as_float(co["mu_p"], "mu_p"),
        "base": base_wall(case, time),
    }


def reference(c: dict[str, Any]):
    """The non-local reference Profile of the case (constant density)."""
    from ..non_local import Grains, incline

    return incline(
        Grains(c["e_n"], c["mu_p"], c["d"], c["rho_p"]),
        c["theta"],
        c["h"],
        c["base"],
        g=c["g"],
        density="constant",
        rho=c["rho"],
    )


def errors(c: dict[str, Any], ref, nu_skin: float = 1.0) -> dict[str, float]:
    """The RMS errors of the checks (see the module docstring)."""
    ur = np.interp(c["y"], ref.y, ref.u)
    Tr = np.interp(c["y"], ref.y, ref.T)
    nr = np.interp(c["y"], ref.y, ref.nu)
    deep = c["y"] < c["h"] - nu_skin * c["d"]
    return {
        "u": float(np.sqrt(np.mean((c["u"] - ur) ** 2)) / ref.u_surface),
        "T": float(np.sqrt(np.mean((c["T"] - Tr) ** 2)) / np.max(ref.T)),
        "nu": float(np.sqrt(np.mean((c["nu"][deep] - nr[deep]) ** 2))),
        "u_top": float(c["u"][-1]),
        "u_top_ref": float(ur[-1]),
    }


def _plot(c: dict[str, Any], ref, outdir: Path) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(1, 3, figsize=(11.5, 4.0), constrained_layout=True)
    for a, key, ref_v, label in (
        (ax[0], "u", ref.u, "u [m/s]"),
        (ax[1], "T", ref.T, r"$\Theta$ [m$^2$/s$^2$]"),
        (ax[2], "nu", ref.nu, r"$\nu$"),
    ):
        a.plot(ref_v, ref.y / c["h"], "k-", label="ektfoam nonlocal-incline")
        a.plot(c[key], c["y"] / c["h"], "o", ms=3, mfc="none", label=f"granularEKT ({c['y'].size} cells)")
        a.set_xlabel(label)
        a.set_ylabel("y / h")
    ax[0].legend(loc="upper left")
    ax[0].set_title(rf"$\theta$ = {c['theta']:g}$^\circ$, h = {c['h'] / c['d']:g} d, {c['base'].describe()}")
    path = outdir / "nonLocalIncline_profile.png"
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def validate(case: Path, spec: dict[str, Any], outdir: Path) -> list[Check]:
    tol = tolerances(spec, DEFAULTS)
    c = read_case(case)
    ref = reference(c)
    e = errors(c, ref, tol["nuSkin"])
    _plot(c, ref, outdir)
    checks = [
        Check(
            "velocity profile RMS / u_ref(h)",
            e["u_top"],
            e["u_top_ref"],
            e["u"],
            tol["profileRms"],
            note=f"{c['y'].size} cells, theta {c['theta']:g} deg, h {c['h'] / c['d']:g} d",
        ),
        Check(
            "Theta profile RMS / max Theta_ref", float(np.max(c["T"])), float(np.max(ref.T)), e["T"], tol["ThetaRms"]
        ),
        Check(
            "nu RMS (deeper than nuSkin d)",
            float(np.mean(c["nu"])),
            float(np.mean(ref.nu)),
            e["nu"],
            tol["nuRms"],
            unit="abs",
        ),
    ]
    logs = sorted(Path(case).glob("log.pimpleFoam*")) + sorted(Path(case).glob("log.*Foam"))
    if logs:
        t, um = mean_velocity_history(logs[0])
        if t.size > 10:
            k = int(0.9 * t.size)
            change = abs(um[-1] - um[k]) / max(abs(um[-1]), 1e-300)
            checks.append(
                Check("mean velocity change, last 10 %", float(um[-1]), float(um[k]), change, tol["steadyChange"])
            )
    if not math.isfinite(e["u"]):
        raise ValueError(f"{case}: non-finite velocity error")
    return checks
