"""Certified mu(I), alpha(I) lookup tables (cubic Hermite in ln I), shared with the C++ model.

The structure and the interpolation formula are specified in ``docs/tables.md``; the C++
laws ``EKTtable`` (built in memory) and ``tableFile`` (read from a file written here)
evaluate exactly the same formula.
"""

from .build import build_ekt_table, build_user_table, certify
from .io import read_table, write_table
from .table import FORMAT_REVISION, Segment, Table, TableError

__all__ = [
    "FORMAT_REVISION",
    "Segment",
    "Table",
    "TableError",
    "build_ekt_table",
    "build_user_table",
    "certify",
    "read_table",
    "write_table",
]
