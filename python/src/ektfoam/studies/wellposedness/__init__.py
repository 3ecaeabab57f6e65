"""The well-posedness experiment: does a small perturbation of a steady granular flow converge
under mesh refinement?

A steady uniform (Bagnold) flow down a plane inclined at ``theta``, periodic along the slope
(``tutorials/wellPosedness``: buoyantBoussinesqPimpleFoam with a passive temperature, i.e.
pimpleFoam with the normal gravity in the pressure, and the ``granularMuI`` viscosity), is
started from the exact steady solution of the case's mu(I) curve plus a small perturbation
(smooth modes and grid-scale noise), and the perturbation is followed in time on several
meshes. Where the mu(I) equations are ill-posed (Barker, Schaeffer, Bohorquez & Gray 2015,
J. Fluid Mech. 779, 794-818, doi:10.1017/jfm.2015.412) short waves grow at a rate that
increases without bound with the wavenumber, so the measured growth rate increases with the
resolution; where they are well posed it stays bounded. Results and discussion:
``docs/wellposedness-experiment.md``.

Frozen-coefficient growth rate (the short-wave limit of the linearised incompressible mu(I)
equations around simple shear, derived in ``docs/wellposedness-experiment.md``): a plane
wave of wavenumber ``k`` whose wave vector makes the angle ``phi`` with the flow direction
grows at

.. math::

    \\sigma = \\nu k^2 \\lambda(s), \\qquad
    \\lambda(s) = -\\frac{n - \\beta s + (1 - n) s^2}{1 - \\beta s}, \\qquad
    s = \\sin 2\\phi, \\quad \\beta = \\mu (1 - n/2),

with ``nu = mu p / (rho gammaDot)`` the local kinematic viscosity and ``n = I mu'/mu``.
``max_s lambda > 0`` exactly where Barker et al.'s ``C = 4n^2 - 4n + mu^2 (1 - n/2)^2 > 0``.

Modules: :mod:`.case` (parameters, base state, the files written before a run),
:mod:`.analysis` (growth rate and mode of a finished run), :mod:`.plots` (figures),
:mod:`.experiment` (the run plan and the runs), :mod:`.command` (the command line); the
short-wave theory is in :mod:`ektfoam.wellposedness`.

Command line (``ektfoam wellposedness-experiment``):

``setup CASE``
    read ``constant/experiment`` and ``constant/transportProperties``, write
    ``constant/derived`` (mesh sizes, slope, time step; read by blockMeshDict, controlDict,
    fvOptions, fvSolution);
``perturb CASE``
    after blockMesh and writeCellCentres: write ``0/U`` (Bagnold + perturbation) and
    ``0/p_rgh`` (uniform: the pressure is hydrostatic);
``analyse CASE``
    the perturbation history, its growth rate, ``CASE/wellPosedness/summary.json`` and a plot;
``run`` (default)
    the whole experiment: clones of the tutorial at several resolutions, raw and with
    ``lowIRegularisation BarkerGray``, and a time-step check, run one after the other
    through the tutorial's Allrun; figures, a JSON summary and a table into
    ``OUTPUT/figures``.
"""

from __future__ import annotations

from . import analysis, case, experiment, plots
from .analysis import *  # noqa: F403 - the public names of each module, listed once in its __all__
from .case import *  # noqa: F403
from .experiment import *  # noqa: F403
from .plots import *  # noqa: F403

__all__ = [*case.__all__, *analysis.__all__, *plots.__all__, *experiment.__all__]
