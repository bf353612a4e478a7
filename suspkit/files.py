"""Reading user files and writing outputs, with every I/O problem turned into a
one-line input error; the one overwrite policy of every command's outputs."""

from __future__ import annotations

import contextlib
import ctypes
import errno
import hashlib
import json
import os
import re
import shutil
import stat
import tempfile
from pathlib import Path

from suspkit.errors import SuspkitInputError

#: the largest input file read (bytes): hardpoint, vehicle, study and case files
#: are a few kB, a SHARK report or road profile a few MB
MAX_INPUT_BYTES = 64 * 2**20


def read_text(path: Path, *, expected: str = "a file", errors: str = "strict") -> str:
    """The UTF-8 text of ``path`` (a leading byte-order mark dropped); missing,
    unreadable, directory, non-regular (a named pipe would block forever, a device
    never end) or (with ``errors="strict"``) non-text files raise
    :class:`SuspkitInputError`."""
    source = str(path)
    try:
        info = os.stat(path)
        mode = info.st_mode
        if not stat.S_ISREG(mode) and not stat.S_ISDIR(mode):
            kind = ("a named pipe" if stat.S_ISFIFO(mode) else "a socket" if stat.S_ISSOCK(mode)
                    else "a device")
            raise SuspkitInputError(f"is {kind}, not a regular file: expected {expected}",
                                    source=source)
        if stat.S_ISREG(mode) and info.st_size > MAX_INPUT_BYTES:
            raise SuspkitInputError(f"is {info.st_size / 2**20:.0f} MiB, over the cap of "
                                    f"{MAX_INPUT_BYTES // 2**20} MiB for an input file: "
                                    f"expected {expected}", source=source)
        return path.read_text(encoding="utf-8-sig", errors=errors)
    except FileNotFoundError:
        raise SuspkitInputError("file not found", source=source) from None
    except IsADirectoryError:
        raise SuspkitInputError(f"is a directory, expected {expected}", source=source) from None
    except PermissionError:
        raise SuspkitInputError("permission denied", source=source) from None
    except UnicodeDecodeError:
        raise SuspkitInputError(f"not a text file, expected {expected}", source=source) from None
    except OSError as err:
        raise SuspkitInputError(f"cannot read ({err.strerror})", source=source) from None


# -- writing outputs -----------------------------------------------------------
#
# One overwrite policy for every command (README "Output files"): suspkit replaces
# or deletes only files it wrote itself and that are unchanged since (recorded with
# their SHA-256 in the folder's MANIFEST); anything else is refused unless --force.
# A run's files are built in a hidden staging folder and put in place at the end,
# so a folder never holds half a file, a mix of two runs, or files of an older run.

MANIFEST = ".suspkit-outputs.json"
FORCE_HELP = ("Write even where the output exists and suspkit did not write it (or it "
              "changed since).")
_STAGE_MARK = ".suspkit-stage-"    # staging folders and temp files: .NAME.suspkit-stage-XXXXXXXX
_STAGE_NAME = re.compile(r"\..*\.suspkit-stage-[a-z0-9_]{8}")
_AT_FDCWD = -100
_RENAME_EXCHANGE = 2


def _fail(path: Path, message: str) -> SuspkitInputError:
    return SuspkitInputError(message, source=str(path))


def _os_error(path: Path, err: OSError) -> SuspkitInputError:
    """An OSError while writing ``path`` as a one-line input error."""
    reason = {errno.ENOTDIR: "a folder on the way is a file",
              errno.EISDIR: "is a directory"}.get(err.errno, err.strerror or str(err))
    return _fail(path, f"cannot write ({reason})")


def _sha256(path: Path) -> str:
    digest = hashlib.sha256()
    with path.open("rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def _read_manifest(folder: Path) -> dict:
    """The folder's manifest ``{"run": command or None, "files": {name: sha256}}``;
    empty when there is none or it is not one of ours."""
    try:
        data = json.loads((folder / MANIFEST).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return {"run": None, "files": {}}
    files = data.get("files") if isinstance(data, dict) else None
    if not isinstance(files, dict) or not all(isinstance(v, str) for v in files.values()):
        return {"run": None, "files": {}}
    run = data.get("run")
    return {"run": run if isinstance(run, str) else None, "files": files}


def _manifest_text(run: str | None, files: dict[str, str]) -> str:
    return json.dumps({"suspkit_outputs": 1, "run": run, "files": dict(sorted(files.items()))},
                      indent=1) + "\n"


def _is_own(folder: Path, name: str, manifest: dict) -> bool:
    """``folder/name`` is a regular file suspkit wrote and nobody changed since."""
    path = folder / name
    expected = manifest["files"].get(name)
    return (expected is not None and path.is_file() and not path.is_symlink()
            and _sha256(path) == expected)


def _foreign_entries(folder: Path, manifest: dict) -> list[str]:
    """Entries of ``folder`` that suspkit did not write or that changed since."""
    return sorted(name for name in os.listdir(folder)
                  if name != MANIFEST and not _STAGE_NAME.fullmatch(name)
                  and not _is_own(folder, name, manifest))


def _refusal(path: Path, foreign: list[str], option: str) -> SuspkitInputError:
    shown = ", ".join(foreign[:3]) + (", ..." if len(foreign) > 3 else "")
    return _fail(path, f"holds {len(foreign)} entr{'y' if len(foreign) == 1 else 'ies'} "
                       f"suspkit did not write or that changed since ({shown}): pass --force "
                       f"to write into it anyway, or choose another {option}")


def _write_atomic(path: Path, data: bytes) -> None:
    """``data`` to a temporary file beside ``path``, then renamed over it."""
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}{_STAGE_MARK}")
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
        os.chmod(tmp, 0o666 & ~_umask())
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise


def _umask() -> int:
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def check_output_file(path: Path, *, option: str, force: bool = False,
                      inputs: tuple[Path, ...] = ()) -> None:
    """Raise :class:`SuspkitInputError` unless ``path`` may be written under the
    overwrite policy: its folder exists and is writable; ``path`` is not one of
    ``inputs``, not a directory, and is absent or suspkit's own unchanged output
    (or ``force``)."""
    folder = path.parent
    if not folder.is_dir():
        reason = "is a file" if folder.exists() else "does not exist"
        raise _fail(path, f"cannot write: the folder {folder} {reason}")
    if any(path.resolve() == Path(p).resolve() for p in inputs):
        raise _fail(path, f"would overwrite the input file: choose another {option}")
    if path.is_dir():
        raise _fail(path, f"is a directory: {option} names the file to write")
    if path.exists() and not path.is_file():
        raise _fail(path, f"is not a regular file: choose another {option}")
    if not os.access(folder, os.W_OK | os.X_OK):
        raise _fail(path, "cannot write (Permission denied)")
    if path.exists() and not force and not _is_own(folder, path.name, _read_manifest(folder)):
        raise _fail(path, "exists and suspkit did not write it (or it changed since): pass "
                          f"--force to overwrite, or choose another {option}")


def write_output_file(path: Path, data: bytes | str, *, option: str, force: bool = False,
                      inputs: tuple[Path, ...] = ()) -> Path:
    """Write one output file atomically under the overwrite policy and record it in
    its folder's manifest (unless the folder holds a run's set of files)."""
    path = Path(path)
    check_output_file(path, option=option, force=force, inputs=inputs)
    payload = data.encode("utf-8") if isinstance(data, str) else data
    try:
        _write_atomic(path, payload)
        manifest = _read_manifest(path.parent)
        if manifest["run"] is None:
            manifest["files"][path.name] = hashlib.sha256(payload).hexdigest()
            _write_atomic(path.parent / MANIFEST,
                          _manifest_text(None, manifest["files"]).encode())
    except OSError as err:
        raise _os_error(path, err) from None
    return path


def _exchange(a: Path, b: Path) -> bool:
    """Atomically swap two directories (Linux renameat2 RENAME_EXCHANGE); False
    where the system cannot."""
    renameat2 = getattr(ctypes.CDLL(None, use_errno=True), "renameat2", None)
    if renameat2 is None:
        return False
    done = renameat2(_AT_FDCWD, os.fsencode(a), _AT_FDCWD, os.fsencode(b), _RENAME_EXCHANGE)
    return done == 0


def _missing_folders(path: Path, folders: list[Path]) -> list[Path]:
    """The ``folders`` (``path`` or its parents, innermost first) that do not
    exist yet, up to the first that does; one that is a file is an error."""
    missing = []
    for folder in folders:
        if folder.exists() or folder.is_symlink():
            if not folder.is_dir():
                raise _fail(path, f"cannot write: {folder} is a file")
            break
        missing.append(folder)
    return missing


def _make_folders(path: Path, folders: list[Path]) -> list[Path]:
    """Make the missing ``folders`` (outermost first); the ones made."""
    made = []
    for folder in reversed(_missing_folders(path, folders)):
        folder.mkdir()
        made.append(folder)
    return made


def _remove_folders(made: list[Path]) -> None:
    """Remove folders :func:`_make_folders` made, innermost first, if empty."""
    for folder in reversed(made):
        with contextlib.suppress(OSError):
            folder.rmdir()


class OutputFiles:
    """A run's output files written one by one into the folder ``path``, which
    must exist while the run works (a study keeps its live store in it):
    :meth:`check` applies the overwrite policy to every name the run may write
    before any work (nothing is created), :meth:`make` makes the folder and its
    missing parents, :meth:`write` writes one file atomically and records it in
    the folder's manifest, :meth:`discard` removes the folders :meth:`make` made
    when the run leaves nothing in them."""

    def __init__(self, path: Path, names: tuple[str, ...], *, option: str = "--out",
                 force: bool = False, inputs: tuple[Path, ...] = ()):
        self.path = Path(path)
        self.names = names
        self.option = option
        self.force = force
        self.inputs = inputs
        self._created: list[Path] = []

    def check(self) -> None:
        path = self.path
        if path.exists() or path.is_symlink():
            if not path.is_dir():
                raise _fail(path, f"exists and is not a folder: {self.option} names a folder")
            for name in self.names:
                check_output_file(path / name, option=self.option, force=self.force,
                                  inputs=self.inputs)
            return
        missing = _missing_folders(path, [path, *path.parents])
        parent = (missing[-1] if missing else path).parent
        if not os.access(parent, os.W_OK | os.X_OK):
            raise _fail(path, f"cannot write: the folder {parent} is not writable")

    def make(self) -> None:
        try:
            self._created += _make_folders(self.path, [self.path, *self.path.parents])
        except OSError as err:
            raise _os_error(self.path, err) from None

    def write(self, name: str, data: bytes | str) -> Path:
        if name not in self.names:
            raise ValueError(f"{name} is not one of this run's outputs")
        return write_output_file(self.path / name, data, option=self.option, force=self.force,
                                 inputs=self.inputs)

    def discard(self) -> None:
        _remove_folders(self._created)
        self._created = []


class OutputFolder:
    """A run's set of output files, written as one: ``with OutputFolder(out, ...) as
    stage:`` write every file into ``stage``; on a clean exit the set replaces the
    folder's previous contents at once (the staging folder is swapped in, or,
    where the folder also holds other files and ``force`` is given, each file is
    renamed into place and the previous run's leftovers removed); on an error or
    Ctrl-C nothing changes. Entering checks the policy and that the folder can be
    written, so a bad ``--out`` fails before any work."""

    def __init__(self, path: Path, *, run: str, option: str = "--out", force: bool = False):
        self.path = Path(path)
        self.run = run
        self.option = option
        self.force = force
        self.stage: Path | None = None
        self.files: list[Path] = []
        self._created: list[Path] = []
        self._swap = True

    def __enter__(self) -> Path:
        path = self.path
        try:
            if path.exists() or path.is_symlink():
                self._check_existing()
            else:
                self._make_parents()
            self.stage = self._make_stage()
        except OSError as err:
            self._remove_created()
            raise _os_error(path, err) from None
        return self.stage

    def _make_stage(self) -> Path:
        """The staging folder: beside the output folder (to be swapped in), or inside
        it where it exists but its parent cannot be written (files renamed in)."""
        prefix = f".{self.path.name}{_STAGE_MARK}"
        if self._swap:
            try:
                return Path(tempfile.mkdtemp(dir=self.path.parent, prefix=prefix))
            except OSError:
                if not self.path.is_dir():
                    raise
                self._swap = False
        return Path(tempfile.mkdtemp(dir=self.path, prefix=prefix))

    def _check_existing(self) -> None:
        path = self.path
        if not path.is_dir():
            raise _fail(path, f"exists and is not a folder: {self.option} names a folder")
        manifest = _read_manifest(path)
        if manifest["run"] is None:        # single files of other commands are not a set
            manifest = {"run": None, "files": {}}
        foreign = _foreign_entries(path, manifest)
        if foreign:
            if not self.force:
                raise _refusal(path, foreign, self.option)
            self._swap = False
        cwd = Path.cwd().resolve()
        if path.is_symlink() or os.path.ismount(path) or path.resolve() in (cwd, *cwd.parents):
            self._swap = False

    def _make_parents(self) -> None:
        self._created += _make_folders(self.path, list(self.path.parents))

    def _remove_created(self) -> None:
        _remove_folders(self._created)

    def __exit__(self, kind, error, trace) -> None:
        try:
            if kind is None:
                self._commit()
        except OSError as err:
            raise _os_error(self.path, err) from None
        finally:
            if self.stage is not None and self.stage.exists():
                shutil.rmtree(self.stage, ignore_errors=True)
            if kind is not None or not self.path.exists():
                self._remove_created()

    def _commit(self) -> None:
        stage, path = self.stage, self.path
        names = sorted(p.name for p in stage.iterdir())
        hashes = {name: _sha256(stage / name) for name in names}
        (stage / MANIFEST).write_text(_manifest_text(self.run, hashes), encoding="utf-8")
        self.files = [path / name for name in names]
        if self._swap:
            os.chmod(stage, 0o777 & ~_umask())
            if not path.exists():
                os.rename(stage, path)
            elif not _exchange(stage, path):
                old = Path(tempfile.mkdtemp(dir=path.parent, prefix=f".{path.name}{_STAGE_MARK}"))
                os.rename(path, old / "old")
                os.rename(stage, path)
                self.stage = old
            return
        for name in names:
            if (path / name).is_dir() and not (path / name).is_symlink():
                raise _fail(path / name, "cannot write (is a directory)")
        previous = _read_manifest(path)
        stale = [n for n in previous["files"] if previous["run"] is not None
                 and n not in hashes and _is_own(path, n, previous)]
        with contextlib.suppress(FileNotFoundError):
            os.unlink(path / MANIFEST)
        for name in names:
            os.replace(stage / name, path / name)
        for name in stale:
            with contextlib.suppress(FileNotFoundError):
                os.unlink(path / name)
        os.replace(stage / MANIFEST, path / MANIFEST)
