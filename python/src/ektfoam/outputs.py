"""What an ``ektfoam`` command may remove, replace or write through a temporary: the one guard.

Every place that deletes or replaces a folder goes through :func:`clear_for` (issue 25, class 1:
``convert-muI parent/in1 --output parent --force`` deleted ``parent/``, the input case and an
unrelated file with it). The rule, checked before anything is removed:

- the target is not the command's input, does not contain it and does not lie inside it;
- the target does not exist, is an empty folder, or is the command's own earlier output: a
  folder carrying the marker file :data:`MARKER` that :func:`mark` wrote into it when the same
  command (the ``owner``) made it. A folder without the marker -- the user's, or another
  command's -- is refused with a one-line reason; nothing is removed.

A command that makes a folder a later run may replace calls :func:`mark` on it. The marker is
a small text file that says so; deleting it protects the folder.

Files and folders written through a hidden temporary (:func:`staged_file`,
:func:`staged_folder`) report an error under the user's path, never the temporary's
(issue 25: ``/proc/.nonlocal-incline-ue8qshkz``).

A leaf module: it imports nothing of ektfoam but :mod:`ektfoam.errors`, so every layer can use it.
"""

from __future__ import annotations

import contextlib
import os
import shutil
import tempfile
import uuid
from collections.abc import Iterable, Iterator
from pathlib import Path

from .errors import CommandError

__all__ = ["MARKER", "OutputRefused", "mark", "owner", "check_replaceable", "clear_for", "staged_file", "staged_folder"]

#: the marker file an ektfoam command writes into a folder it made and may replace later
MARKER = ".ektfoam-output"


class OutputRefused(CommandError):
    """A folder a command would remove or replace is not its own to remove (one line, exit 2)."""


def mark(folder: str | os.PathLike[str], owner: str) -> Path:
    """Mark ``folder`` as made by ``owner`` (a command name): that command may replace it later."""
    path = Path(folder) / MARKER
    path.write_text(
        f"{owner}\n"
        f"# Made by ektfoam ({owner}). ektfoam {owner} may remove and rewrite this folder when it\n"
        "# writes here again; delete this file to keep the folder from being replaced.\n"
    )
    return path


def owner(folder: str | os.PathLike[str]) -> str | None:
    """The command that marked ``folder`` (:func:`mark`), or None."""
    try:
        text = (Path(folder) / MARKER).read_text(errors="replace")
    except OSError:
        return None
    first = text.splitlines()[0].strip() if text.strip() else ""
    return first or None


def _label(option: str | None, target: str | os.PathLike[str]) -> str:
    return f"{option} {os.fspath(target)}" if option else os.fspath(target)


def check_replaceable(
    target: str | os.PathLike[str],
    owner_name: str,
    *,
    inputs: Iterable[str | os.PathLike[str]] = (),
    option: str | None = None,
) -> None:
    """Refuse (:class:`OutputRefused`) to remove or replace ``target`` unless the module's rule allows it.

    Parameters
    ----------
    target : path
        The folder the caller would delete (and write again).
    owner_name : str
        The command (or helper) that writes it; its marker must name the same owner.
    inputs : paths
        What the command reads: the target must not be, contain or lie inside any of them.
    option : str, optional
        The command-line option that named the target (``--output``), for the message.
    """
    shown = _label(option, target)
    t = Path(target).absolute()
    tr = Path(os.path.realpath(t))
    for given in inputs:
        src = Path(os.path.realpath(Path(given).absolute()))
        if tr == src:
            raise OutputRefused(f"{shown}: is the input {given}; choose another folder")
        if tr in src.parents:
            raise OutputRefused(
                f"{shown}: contains the input {given}; replacing it would delete the input: choose a folder outside it"
            )
        if src in tr.parents:
            raise OutputRefused(f"{shown}: lies inside the input {given}; choose a folder outside it")
    try:
        if t.is_symlink():
            raise OutputRefused(
                f"{shown}: is a symbolic link; ektfoam replaces only a folder it made itself: "
                "remove the link or choose another folder"
            )
        if not t.exists():
            return
        if not t.is_dir():
            raise OutputRefused(f"{shown}: exists and is not a folder; remove it yourself or choose another name")
        if owner(t) == owner_name:
            return
        if not any(t.iterdir()):
            return
    except OSError as exc:
        raise OutputRefused(f"{shown}: cannot check it ({exc.strerror or exc})") from None
    raise OutputRefused(
        f"{shown}: exists and is not an earlier output of ektfoam {owner_name} (no {MARKER} in it); "
        "replacing it would delete what it holds: remove it yourself or choose another folder"
    )


def clear_for(
    target: str | os.PathLike[str],
    owner_name: str,
    *,
    inputs: Iterable[str | os.PathLike[str]] = (),
    option: str | None = None,
) -> Path:
    """Remove ``target`` so that ``owner_name`` can write it again, after :func:`check_replaceable`."""
    check_replaceable(target, owner_name, inputs=inputs, option=option)
    path = Path(target)
    if path.is_dir():
        shutil.rmtree(path)
    return path


def _named(exc: OSError, path: Path, prefix: str) -> OSError:
    """``exc`` re-told under ``path`` when it names the hidden temporary (or no file at all)."""
    name = exc.filename
    if name is not None and prefix not in str(name) and Path(str(name)) != path.parent:
        return exc
    why = exc.strerror or str(exc)
    return OSError(exc.errno, f"cannot write it ({why})", str(path))


def _umask() -> int:
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


@contextlib.contextmanager
def staged_file(path: str | os.PathLike[str]) -> Iterator[Path]:
    """A hidden temporary name beside ``path`` (its folder created), moved onto ``path`` at the end.

    The caller creates the file under that name (with the usual permissions); on an error it is
    removed and ``path`` is left as it was. An OS error is reported under ``path``.
    """
    path = Path(path)
    prefix = f".{path.name}."
    tmp: Path | None = None
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_name(f"{prefix}{os.getpid()}.{uuid.uuid4().hex[:8]}.tmp")
        yield tmp
        os.replace(tmp, path)
        tmp = None
    except OSError as exc:
        raise _named(exc, path, prefix) from None
    finally:
        if tmp is not None:
            tmp.unlink(missing_ok=True)


@contextlib.contextmanager
def staged_folder(path: str | os.PathLike[str]) -> Iterator[Path]:
    """A hidden temporary folder beside ``path``, renamed to ``path`` at the end (``path`` absent or empty).

    On an error the temporary goes and ``path`` is left as it was; an OS error is reported under ``path``.
    """
    path = Path(path)
    prefix = f".{path.name}."
    tmp: Path | None = None
    try:
        tmp = Path(tempfile.mkdtemp(prefix=prefix, dir=path.absolute().parent))
        tmp.chmod(0o777 & ~_umask())  # mkdtemp's 0700 would stay on the output
        yield tmp
        if path.is_dir():
            path.rmdir()  # empty, or the rename below could not take its place
        tmp.rename(path)
        tmp = None
    except OSError as exc:
        raise _named(exc, path, prefix) from None
    finally:
        if tmp is not None:
            shutil.rmtree(tmp, ignore_errors=True)
