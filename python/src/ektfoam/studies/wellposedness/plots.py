"""Figures of the well-posedness experiment (amplitude histories, rates against the mesh,
perturbation fields, the time-step check).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from .case import BARKER_GRAY

__all__ = ["plot_amplitude", "plot_rates", "plot_fields", "plot_timestep"]

# --------------------------------------------------------------------------------------
# Figures
# --------------------------------------------------------------------------------------


def _figure(width: float = 5.6, height: float = 4.0, nrows: int = 1, ncols: int = 1, grid: bool = False):
    """A figure and its axes: one Axes, or (``grid`` or several) a 2-D array of them."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(width, height), layout="constrained")
    FigureCanvasAgg(fig)
    if nrows == 1 and ncols == 1 and not grid:
        return fig, fig.add_subplot()
    return fig, fig.subplots(nrows, ncols, squeeze=False)


def _save(fig: Any, path: Path, dpi: int = 130) -> Path:
    from ektfoam.figures import save_atomic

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
        ax.semilogy(
            h[:, 0] * 1e3,
            h[:, 1],
            "-" if raw else "--",
            color=_colour(r["ny"], all_ny),
            lw=1.6 if raw else 1.2,
            label=f"{r['ny']} cells, {'raw EKT' if raw else 'Barker-Gray'}: {r['measured_rate']:+.3g} 1/s",
        )
    ax.set_xlabel("t [ms]")
    ax.set_ylabel(r"RMS($v$) / $u_{surface}$")
    ax.set_title("Perturbation of the Bagnold flow (rates: steepest 10 % window of each run)", fontsize=9)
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
    raw = sorted(
        (r for r in results if r["lowIRegularisation"] == "none" and r["measured_rate"] > 0), key=lambda r: r["ny"]
    )
    if raw:
        ref = raw[-1]
        n = np.array(sorted({r["ny"] for r in results}), float)
        ax.plot(
            n,
            ref["measured_rate"] * (n / ref["ny"]) ** 2,
            "k:",
            lw=1,
            label=rf"$\propto N^2$ (through {ref['ny']} cells)",
        )
        ax.plot(
            [r["ny"] for r in raw],
            [r["mode"]["frozen_coefficient_rate"] for r in raw],
            "o",
            mfc="none",
            color="C0",
            label=r"continuum $\nu k^2 \lambda(s)$ of the wave seen",
        )
    est = sorted(
        (
            r
            for r in results
            if r["lowIRegularisation"] == "none" and (r.get("second_order_estimate") or {}).get("rate_mid_depth")
        ),
        key=lambda r: r["ny"],
    )
    if est:
        ax.plot(
            [r["ny"] for r in est],
            [r["second_order_estimate"]["rate_mid_depth"] for r in est],
            "x--",
            color="0.4",
            lw=0.8,
            label="second-order scheme estimate (mid-depth nu)",
        )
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
        im = ax.imshow(v, origin="lower", cmap="RdBu_r", vmin=-lim, vmax=lim, aspect="auto", extent=(0, L / h, 0, 1))
        fig.colorbar(im, ax=ax, label=r"$v/u_{surface}$", fraction=0.04)
        raw = r["lowIRegularisation"] == "none"
        title = (
            f"{r['ny']} cells across, {'raw EKT' if raw else 'Barker-Gray branch'}, t = {float(f['time']) * 1e3:.0f} ms"
        )
        if raw:
            # crests of the fastest growing plane wave: k.x = const, tan(phi) = ky/kx from s_max
            phi = 0.5 * (math.pi - math.asin(r["s_max"]))  # the branch with ky >> kx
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
        axes[0, 0].semilogy(
            h[:, 0] * 1e3,
            h[:, 1],
            color=_COLOURS[k % len(_COLOURS)],
            label=f"D = {r['diffusionNumber']:g}: {r['measured_rate']:+.3g} 1/s",
        )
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
