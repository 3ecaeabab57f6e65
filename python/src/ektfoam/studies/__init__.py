"""Studies and experiments: runs whose results are written into ``docs/``.

Each study imports the library (theory, tables, cases, validation) and is reached through
the one ``ektfoam`` command (see :data:`ektfoam.cli.COMMANDS`); nothing in the library
imports a study (an import-linter ``layers`` contract in ``python/pyproject.toml`` checks it).

==================================  =========================================================
``ektfoam sweep``                   :mod:`~ektfoam.studies.sweep`: numerical rheometer
``ektfoam collapse-sweep``          :mod:`~ektfoam.studies.collapse_sweep`: column collapse
``ektfoam rest-study``              :mod:`~ektfoam.studies.rest_study`: deposits at rest
``ektfoam bench``                   :mod:`~ektfoam.studies.bench`: whole-case trade study
``ektfoam table-study``             :mod:`~ektfoam.studies.table_sizes`: table size vs error
``ektfoam extremes``                :mod:`~ektfoam.studies.extremes`: solver runs at extremes
``ektfoam wellposedness-experiment``  :mod:`~ektfoam.studies.wellposedness`: growth vs mesh
``ektfoam wellposedness-table``     :mod:`~ektfoam.studies.wellposedness_table`: docs table
``ektfoam nonlocal-study``          :mod:`~ektfoam.studies.non_local`: h_stop, flow rule
``ektfoam nonlocal-tutorials``      :mod:`~ektfoam.studies.non_local_tutorials`: tutorial runs
==================================  =========================================================
"""

from __future__ import annotations

from pathlib import Path

__all__ = ["REPO", "TUTORIALS"]

#: the source checkout the studies run the tutorials of (python/src/ektfoam/studies -> root)
REPO = Path(__file__).resolve().parents[4]
#: its tutorials folder
TUTORIALS = REPO / "tutorials"
