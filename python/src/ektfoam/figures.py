"""``ektfoam figures``: PNG figures of the seed theory's curves (Berzi & Vescovi 2015, Figs. 2-8).

Lines only (the theory); the paper's symbols are DEM data not reproduced here. Also the
well-posedness figures of ``docs/wellposedness.md``. Every file is written atomically (to a
temporary name in the same folder, then renamed), so an error never leaves half a PNG.

Uses matplotlib's object-oriented API with the Agg canvas (no pyplot, no display).
"""

from __future__ import annotations

import argparse
import os
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np

from . import theory
from .model import EKT
from .outputs import staged_file
from .wellposedness import ill_posed_ranges, regularisation, well_posedness

__all__ = ["add_arguments", "run", "make_figures", "FIGURES", "DEFAULT_MU_P"]

#: interparticle frictions of the figures (the paper's Figs. 3-5, 7, 8 use e_n = 0.7)
DEFAULT_MU_P: tuple[float, ...] = (0.0, 0.1, 0.5, 1.0)
_STYLES = ("-", "--", "-.", ":", (0, (5, 1, 1, 1)), (0, (1, 1)))


def _figure(width: float = 5.6, height: float = 4.0):
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(width, height), layout="constrained")
    FigureCanvasAgg(fig)
    return fig, fig.add_subplot()


def save_atomic(fig, path: Path, dpi: int) -> Path:
    """Write ``fig`` as PNG to ``path`` through a temporary file in the same folder."""
    path = Path(path)
    with staged_file(path) as tmp:  # an OS error names path, not the temporary
        fig.savefig(tmp, format="png", dpi=dpi)
    return path


def _nu_axis(nu_s: float, lo: float = 0.4, n: int = 600) -> np.ndarray:
    """nu from lo to just below nu_s, dense near the singularity (geometric in the gap)."""
    gaps = np.geomspace(nu_s - lo, 1e-5, n)
    return nu_s - gaps


def fig_shear_rigidity(e_n: float, mu_ps: Sequence[float]):
    fig, ax = _figure()
    mp = np.geomspace(1e-3, 10.0, 400)
    ax.semilogx(mp, theory.shear_rigidity(mp), "k-", label=r"$\nu_s = 0.58 + 0.056\,e^{-4.5\mu_p}$")
    for m, _st in zip(mu_ps, _STYLES):
        if m > 0:
            ax.semilogx([m], [theory.shear_rigidity(m)], "o", ms=5, label=rf"$\mu_p = {m:g}$")
    ax.axhline(theory.NU_S_FRICTIONLESS, color="0.6", lw=0.8, ls=":")
    ax.axhline(theory.NU_S_FRICTIONAL, color="0.6", lw=0.8, ls=":")
    ax.set_xlabel(r"interparticle friction $\mu_p$ [-]")
    ax.set_ylabel(r"shear rigidity $\nu_s$ [-]")
    ax.set_title("Fig. 2: shear rigidity (fit to Chialvo, Sun & Sundaresan 2012)", fontsize=9)
    ax.legend(fontsize=8)
    return fig


def _fig_f(which: str, e_n: float, mu_ps: Sequence[float]):
    fig, ax = _figure()
    func = {"f1": theory.f1, "f2": theory.f2}[which]
    for m, st in zip(mu_ps, _STYLES):
        nu = _nu_axis(float(theory.shear_rigidity(m)))
        ax.semilogy(nu, func(nu, e_n, m), ls=st, label=rf"$\mu_p = {m:g}$")
    ax.set_xlim(0.4, 0.65)
    ax.set_xlabel(r"volume fraction $\nu$ [-]")
    if which == "f1":
        ax.set_ylabel(r"$f_1 = p / (\rho_p T)$ [-]")
        ax.set_title(rf"Fig. 3: $f_1$ (Table I), $e_n = {e_n:g}$", fontsize=9)
    else:
        ax.set_ylabel(r"$f_2 = s / (\rho_p d\, T^{1/2} \dot\gamma)$ [-]")
        ax.set_title(rf"Fig. 4: $f_2$ (Table I), $e_n = {e_n:g}$", fontsize=9)
    ax.legend(fontsize=8)
    return fig


def fig_f1(e_n: float, mu_ps: Sequence[float]):
    return _fig_f("f1", e_n, mu_ps)


def fig_f2(e_n: float, mu_ps: Sequence[float]):
    return _fig_f("f2", e_n, mu_ps)


def fig_correlation_length(e_n: float, mu_ps: Sequence[float]):
    fig, ax = _figure()
    for m, st in zip(mu_ps, _STYLES):
        model = EKT(e_n, m)
        nu = np.linspace(0.4, model.nu_s, 500)
        ax.semilogy(nu, model.correlation_length(nu), ls=st, label=rf"$\mu_p = {m:g}$ (ends at $\nu_s$)")
    ax.axvline(theory.NU_FREEZE, color="0.6", lw=0.8, ls=":")
    ax.set_xlim(0.4, 0.65)
    ax.set_xlabel(r"volume fraction $\nu$ [-]")
    ax.set_ylabel(r"correlation length $L / d$ [-]")
    ax.set_title(rf"Fig. 5: $L$ in simple shear (Eq. 8, $L = 1$ for $\nu \leq 0.49$), $e_n = {e_n:g}$", fontsize=9)
    ax.legend(fontsize=8)
    return fig


def fig_yield_stress_ratio(e_n: float, mu_ps: Sequence[float]):
    fig, ax = _figure()
    mp = np.geomspace(1e-3, 10.0, 300)
    for en, st in zip(sorted({e_n, 0.5, 0.9}), _STYLES):
        mus = [EKT(en, m).mu_s for m in mp]
        ax.semilogx(mp, mus, ls=st, color="k" if en == e_n else None, label=rf"$e_n = {en:g}$")
    ax.set_xlabel(r"interparticle friction $\mu_p$ [-]")
    ax.set_ylabel(r"yield stress ratio $\mu_s$ [-]")
    ax.set_title(r"Fig. 6: $\mu_s$ = Eq. 7 at $\nu = \nu_s$", fontsize=9)
    ax.legend(fontsize=8)
    return fig


def _fig_of_I(quantity: str, e_n: float, mu_ps: Sequence[float]):
    fig, ax = _figure()
    I = np.geomspace(1e-5, 10.0, 600)
    for m, st in zip(mu_ps, _STYLES):
        model = EKT(e_n, m)
        y = model.mu(I) if quantity == "mu" else model.volume_fraction(I)
        (line,) = ax.semilogx(I, y, ls=st, label=rf"$\mu_p = {m:g}$")
        ax.axvline(model.I_dense, color=line.get_color(), lw=0.6, ls=":")
    ax.set_xlabel(r"inertial number $I = \dot\gamma d / (p/\rho_p)^{1/2}$ [-]")
    if quantity == "mu":
        ax.set_ylabel(r"stress ratio $\mu = s/p$ [-]")
        ax.set_title(rf"Fig. 7: $\mu(I)$, $e_n = {e_n:g}$ (dotted: $I(\nu = 0.4)$, end of the dense limit)", fontsize=9)
    else:
        ax.set_ylabel(r"volume fraction $\nu$ [-]")
        ax.set_title(rf"Fig. 8: $\nu(I)$, $e_n = {e_n:g}$ (dotted: $I(\nu = 0.4)$, end of the dense limit)", fontsize=9)
    ax.legend(fontsize=8)
    return fig


def fig_mu_of_I(e_n: float, mu_ps: Sequence[float]):
    return _fig_of_I("mu", e_n, mu_ps)


def fig_nu_of_I(e_n: float, mu_ps: Sequence[float]):
    return _fig_of_I("nu", e_n, mu_ps)


def fig_wellposedness_band(e_n: float, mu_ps: Sequence[float]):
    fig, ax = _figure()
    mp = np.concatenate([[0.0], np.geomspace(1e-3, 3.0, 45)])
    for en, st in zip(sorted({e_n, 0.5, 0.9}), _STYLES):
        top, freeze = [], []
        for m in mp:
            model = EKT(en, m)
            top.append(ill_posed_ranges(model, 1e-12, model.I_freeze)[0][1])
            freeze.append(model.I_freeze)
        x = np.where(mp == 0.0, 5e-4, mp)  # mu_p = 0 drawn at the left edge
        (line,) = ax.loglog(x, top, ls=st, lw=2.0, label=rf"$e_n = {en:g}$: top of the low-$I$ band")
        ax.loglog(
            x, freeze, ls=st, color=line.get_color(), lw=0.8, label=rf"$e_n = {en:g}$: $I(\nu = 0.49)$, ill-posed above"
        )
        if en == e_n:
            ax.fill_between(x, 1e-12, top, color=line.get_color(), alpha=0.15, lw=0)
            ax.fill_between(x, freeze, 10.0, color=line.get_color(), alpha=0.15, lw=0)
    ax.set_ylim(1e-5, 5.0)
    ax.set_xlim(5e-4, 3.0)
    ax.set_xlabel(r"interparticle friction $\mu_p$ [-] ($\mu_p = 0$ at the left edge)")
    ax.set_ylabel(r"inertial number $I$ [-]")
    ax.set_title(rf"Ill-posed bands of EKT $\mu(I)$ ($C > 0$; shaded for $e_n = {e_n:g}$)", fontsize=9)
    ax.legend(fontsize=7, loc="lower right", ncol=2)
    return fig


def fig_wellposedness_C(e_n: float, mu_ps: Sequence[float]):
    fig, ax = _figure()
    I = np.geomspace(1e-6, 1.5, 800)
    for m, st in zip(mu_ps, _STYLES):
        model = EKT(e_n, m)
        C = well_posedness(model, I).C
        ax.semilogx(I, C, ls=st, label=rf"$\mu_p = {m:g}$")
    ax.axhline(0.0, color="k", lw=0.8)
    ax.set_xlabel(r"inertial number $I$ [-]")
    ax.set_ylabel(r"$C = 4n^2 - 4n + \mu^2 (1 - n/2)^2$ [-]  (ill-posed where $C > 0$)")
    ax.set_title(rf"Well-posedness of the EKT $\mu(I)$ (Barker et al. 2015), $e_n = {e_n:g}$", fontsize=9)
    ax.legend(fontsize=8)
    return fig


def fig_regularised_mu(e_n: float, mu_ps: Sequence[float]):
    fig, ax = _figure()
    I = np.geomspace(1e-12, 1.0, 800)
    for m, st in zip([v for v in mu_ps if v in (0.0, 0.5)] or list(mu_ps[:2]), _STYLES):
        model = EKT(e_n, m)
        reg = regularisation(model)
        (line,) = ax.semilogx(I, model.mu(I), ls=st, lw=1.0, label=rf"EKT, $\mu_p = {m:g}$")
        ax.semilogx(
            I,
            reg.mu(I),
            ls=st,
            lw=2.2,
            alpha=0.6,
            color=line.get_color(),
            label=rf"regularised ($\alpha = {reg.alpha:.2g}$, $I_j = {reg.I_join:.3g}$)",
        )
        ax.semilogx([reg.I_join], [reg.mu_join], "o", color=line.get_color(), ms=4)
    ax.set_xlabel(r"inertial number $I$ [-]")
    ax.set_ylabel(r"stress ratio $\mu$ [-]")
    ax.set_title(rf"C1 Barker-Gray (2017) low-$I$ branch on EKT, $e_n = {e_n:g}$", fontsize=9)
    ax.legend(fontsize=7)
    return fig


#: file name -> figure builder (e_n, mu_p list) -> matplotlib Figure
FIGURES: dict[str, Callable] = {
    "fig2_shear_rigidity.png": fig_shear_rigidity,
    "fig3_f1.png": fig_f1,
    "fig4_f2.png": fig_f2,
    "fig5_correlation_length.png": fig_correlation_length,
    "fig6_yield_stress_ratio.png": fig_yield_stress_ratio,
    "fig7_mu_of_I.png": fig_mu_of_I,
    "fig8_nu_of_I.png": fig_nu_of_I,
    "wellposedness_band.png": fig_wellposedness_band,
    "wellposedness_C.png": fig_wellposedness_C,
    "regularised_mu.png": fig_regularised_mu,
}


def make_figures(
    output: str | os.PathLike[str],
    *,
    e_n: float = 0.7,
    mu_p: Sequence[float] = DEFAULT_MU_P,
    dpi: int = 120,
    only: Sequence[str] | None = None,
) -> list[Path]:
    """Write the figures into ``output`` (created if missing) and return their paths.

    Parameters
    ----------
    output : path
        Folder for the PNG files.
    e_n : float
        Normal restitution [-] of the figures (the paper: 0.7).
    mu_p : sequence of float
        Interparticle frictions [-] of the curves.
    dpi : int
        Resolution.
    only : sequence of str, optional
        Subset of :data:`FIGURES` names.

    Raises
    ------
    ValueError
        Bad material, unknown figure name, or output that is not a folder.
    """
    for m in mu_p:
        theory.check_material(e_n, m)
    names = list(FIGURES) if only is None else list(only)
    unknown = [n for n in names if n not in FIGURES]
    if unknown:
        raise ValueError(f"unknown figure(s) {unknown}; known: {', '.join(FIGURES)}")
    out = Path(output)
    if out.exists() and not out.is_dir():
        raise ValueError(f"--output {str(out)!r} exists and is not a folder")
    out.mkdir(parents=True, exist_ok=True)
    written = []
    for name in names:
        fig = FIGURES[name](e_n, list(mu_p))
        written.append(save_atomic(fig, out / name, dpi))
    return written


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--output",
        "-o",
        required=True,
        metavar="DIR",
        help="folder for the PNG files (created if missing), e.g. docs/figures",
    )
    parser.add_argument(
        "--e-n",
        type=float,
        default=0.7,
        dest="e_n",
        help="normal restitution e_n [-] in (0, 1] (default 0.7, as in the paper)",
    )
    parser.add_argument(
        "--mu-p",
        type=float,
        nargs="+",
        default=list(DEFAULT_MU_P),
        dest="mu_p",
        metavar="MU_P",
        help="interparticle frictions mu_p [-] >= 0 (default 0 0.1 0.5 1)",
    )
    parser.add_argument("--dpi", type=int, default=120, help="resolution [dots per inch] (default 120)")
    parser.add_argument("--only", nargs="+", metavar="NAME", choices=list(FIGURES), help="write only these figures")


def run(args: argparse.Namespace) -> int:
    if args.dpi < 20 or args.dpi > 1200:
        raise ValueError(f"--dpi {args.dpi} is outside the legal range [20, 1200]")
    for path in make_figures(args.output, e_n=args.e_n, mu_p=args.mu_p, dpi=args.dpi, only=args.only):
        print(path)
    return 0
