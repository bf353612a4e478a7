"""The study's evaluations in an embedded SQLite database (WAL mode), one row
per finished evaluation written as it arrives, so a killed worker or a killed
study loses nothing and a resumed study continues from what is stored.

Table ``evaluations``: ``index`` (primary key), ``status``, ``message``,
``cost``, ``x``, ``residual`` and ``values`` (JSON lists), the names of
``history.csv`` and ``history.parquet`` (a store of an older suspkit, with
``idx`` / ``vals``, is renamed on opening). Table ``meta``: the study's
fingerprint, so a store is never resumed by a different study.
"""

from __future__ import annotations

import csv
import io
import json
import sqlite3
from pathlib import Path

import numpy as np

from suspkit.errors import SuspkitInputError
from suspkit.study.evaluate import Evaluation


def _floats(data) -> np.ndarray:
    """A 1-D float array from a stored JSON list (anything else: ValueError)."""
    if not isinstance(data, list) or not all(
            isinstance(v, int | float) and not isinstance(v, bool) for v in data):
        raise ValueError("not a list of numbers")
    return np.array(data, dtype=float)


def parquet_modules():
    """(pyarrow, pyarrow.parquet), or the one-line error naming the package."""
    try:
        import pyarrow
        import pyarrow.parquet
    except ImportError:
        raise SuspkitInputError("Parquet export needs the pyarrow package: pip install "
                                "'suspkit[parquet]' (or pyarrow)", key="--parquet") from None
    return pyarrow, pyarrow.parquet


class Store:
    """Evaluations of one study in ``path`` (created when missing)."""

    def __init__(self, path: Path, fingerprint: str, resume: bool,
                 shape: tuple[int, tuple[int, ...]] | None = None):
        """``shape`` (variables, states per target), when given, is what every
        stored row must hold (a store damaged on disk is refused, not read)."""
        self.path = Path(path)
        self.shape = shape
        existed = self.path.exists()
        if existed and not resume:
            raise SuspkitInputError("holds a study already: pass --resume to continue it, "
                                    "--force to start it over, or choose another --out",
                                    source=str(self.path))
        try:
            self.db = sqlite3.connect(self.path)
            self.db.execute("PRAGMA journal_mode=WAL")
            self.db.execute("PRAGMA synchronous=NORMAL")
            self.db.execute("CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT)")
            self.db.execute(
                'CREATE TABLE IF NOT EXISTS evaluations ("index" INTEGER PRIMARY KEY, '
                'status TEXT, message TEXT, cost REAL, x TEXT, residual TEXT, "values" TEXT)')
            columns = {r[1] for r in self.db.execute("PRAGMA table_info(evaluations)")}
            for old, new in (("idx", "index"), ("vals", "values")):
                if old in columns:
                    self.db.execute(f'ALTER TABLE evaluations RENAME COLUMN {old} TO "{new}"')
            row = self.db.execute("SELECT value FROM meta WHERE key='fingerprint'").fetchone()
            if existed and self.db.execute("PRAGMA quick_check").fetchone()[0] != "ok":
                raise sqlite3.DatabaseError("damaged: the integrity check fails")
        except sqlite3.DatabaseError as err:
            self.db.close()
            raise SuspkitInputError(f"not a study store ({err})", source=str(self.path)) from None
        if row is None:
            self.db.execute("INSERT INTO meta VALUES ('fingerprint', ?)", (fingerprint,))
            self.db.commit()
        elif row[0] != fingerprint:
            self.db.close()
            raise SuspkitInputError("holds another study (its file or corner changed): "
                                    "--force starts this one over, or choose another --out",
                                    source=str(self.path))

    @staticmethod
    def remove(path: Path) -> None:
        """Delete a store and its WAL side files."""
        for name in (path.name, f"{path.name}-wal", f"{path.name}-shm", f"{path.name}-journal"):
            Path(path.parent / name).unlink(missing_ok=True)

    def close(self) -> None:
        self.db.close()

    def add(self, evaluations: list[Evaluation]) -> None:
        """Store finished evaluations (one transaction)."""
        rows = [(e.index, e.status, e.message, None if e.status != "ok" else e.cost,
                 json.dumps(e.x.tolist()), json.dumps(e.residual.tolist()),
                 json.dumps([v.tolist() for v in e.values])) for e in evaluations]
        with self.db:
            self.db.executemany("INSERT OR REPLACE INTO evaluations VALUES (?,?,?,?,?,?,?)",
                                rows)

    def _rows(self, query: str) -> list[tuple]:
        """The rows of ``query``; a store damaged on disk is one input error."""
        try:
            return self.db.execute(query).fetchall()
        except sqlite3.Error as err:
            raise SuspkitInputError(f"not a readable study store ({err}): --force starts the "
                                    "study over", source=str(self.path)) from None

    def indices(self) -> set[int]:
        return {r[0] for r in self._rows('SELECT "index" FROM evaluations')}

    def evaluations(self) -> list[Evaluation]:
        """Every stored evaluation, by index."""
        return [self._evaluation(row)
                for row in self._rows('SELECT * FROM evaluations ORDER BY "index"')]

    def _evaluation(self, row: tuple) -> Evaluation:
        idx, status, message, _, x, residual, vals = row
        try:
            if not isinstance(idx, int) or status not in ("ok", "infeasible") or not isinstance(
                    message, str):
                raise ValueError("index, status or message")
            e = Evaluation(idx, _floats(json.loads(x)), status, message,
                           _floats(json.loads(residual)),
                           tuple(_floats(v) for v in json.loads(vals)))
            if self.shape is not None:
                n, states = self.shape
                sizes = tuple(v.size for v in e.values)
                if e.x.size != n or e.residual.size != sum(states) or (
                        sizes != states and not (status == "infeasible" and not sizes)):
                    raise ValueError("sizes differ from the study's")
        except (TypeError, ValueError) as err:
            raise SuspkitInputError(f"row {idx!r} is damaged ({err}): --force starts the study "
                                    "over", source=str(self.path)) from None
        return e

    def export_parquet(self, variable_names: list[str]) -> bytes:
        """The evaluation history as Parquet bytes: index, status, cost (null
        when infeasible), one column per variable, message, residual (list)
        and values (per target, a list)."""
        pa, pq = parquet_modules()
        evals = self.evaluations()
        columns = {"index": pa.array([e.index for e in evals], pa.int64()),
                   "status": pa.array([e.status for e in evals], pa.string()),
                   "cost": pa.array([e.cost if e.status == "ok" else None for e in evals],
                                    pa.float64())}
        for k, name in enumerate(variable_names):
            columns[name] = pa.array([float(e.x[k]) for e in evals], pa.float64())
        columns["message"] = pa.array([e.message for e in evals], pa.string())
        columns["residual"] = pa.array([e.residual.tolist() for e in evals],
                                       pa.list_(pa.float64()))
        columns["values"] = pa.array([[v.tolist() for v in e.values] for e in evals],
                                     pa.list_(pa.list_(pa.float64())))
        sink = pa.BufferOutputStream()
        pq.write_table(pa.table(columns), sink)
        return sink.getvalue().to_pybytes()

    def export_csv(self, variable_names: list[str]) -> str:
        """The evaluation history as CSV text: index, status, cost, variables, message."""
        handle = io.StringIO(newline="")
        writer = csv.writer(handle)
        writer.writerow(["index", "status", "cost", *variable_names, "message"])
        for e in self.evaluations():
            cost = "" if e.status != "ok" else f"{e.cost:.10g}"
            writer.writerow([e.index, e.status, cost, *(f"{v:.10g}" for v in e.x), e.message])
        return handle.getvalue()
