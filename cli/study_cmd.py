"""``suspkit study STUDY.toml``: inverse design (optimize), tolerance yield or
DOE over hardpoint variables. Evaluations run in this process, or with
``--workers N`` (N > 1) / ``--scheduler tcp://host:port`` as batched Dask
tasks; every finished batch is stored in ``<out>/study.sqlite`` (WAL) so
``--resume`` continues a killed or interrupted study.

Outputs follow the one overwrite policy (:class:`suspkit.files.OutputFiles`):
every output name is checked before any work, each file is written atomically
and recorded in the folder's manifest. Exit codes: 0 targets met, 2 bad input
(nothing written), 3 the study ran but its targets are not met (outputs
written, the summary says which), 130 interrupted (the store kept, the line
says how to resume)."""

from __future__ import annotations

import hashlib
import importlib
import os
import sys
from contextlib import ExitStack, contextmanager
from pathlib import Path

import typer

from suspkit.errors import SuspkitInputError
from suspkit.files import FORCE_HELP, OutputFiles
from suspkit.limits import MAX_STUDY_EVALUATIONS, check_cap, parse_cap

STUDY_EXTRA = 'pip install "suspkit[study]"'
#: everything a study may write beside its store
OUTPUTS = ("history.csv", "history.parquet", "best.toml", "before_after.png", "summary.txt",
           "report.html")
EXIT_NOT_MET = 3
EXIT_INTERRUPTED = 130


def register(app: typer.Typer) -> None:
    app.command("study")(study)


def fingerprint(path: Path, *sources: str) -> str:
    """The study file's and its corner's (and vehicle's) bytes, hashed."""
    digest = hashlib.sha256(path.read_bytes())
    for source in sources:
        digest.update(Path(source).read_bytes())
    return digest.hexdigest()


def require_extra(modules: tuple[str, ...], what: str, *, key: str,
                  source: str | None = None) -> None:
    """One line naming the missing extra unless every module imports."""
    for module in modules:
        try:
            importlib.import_module(module)
        except ImportError:
            raise SuspkitInputError(f"{what} needs the {module.split('.')[0]} package of the "
                                    f"study extra, not installed: {STUDY_EXTRA}",
                                    source=source, key=key) from None


def study(
    file: Path = typer.Argument(..., metavar="STUDY", help="Study TOML file."),
    out: Path | None = typer.Option(None, "--out", metavar="DIR",
                                    help="Output folder (default out/<study stem>)."),
    resume: bool = typer.Option(False, "--resume", help="Continue the study stored in --out."),
    scheduler: str | None = typer.Option(None, "--scheduler", metavar="tcp://HOST:PORT",
                                         help="Run on a running Dask scheduler."),
    workers: str | None = typer.Option(None, "--workers", metavar="N",
                                       help="N > 1: a Dask LocalCluster of N worker processes "
                                            "(default 1: in this process)."),
    batch: str = typer.Option("50", "--batch", metavar="N", help="Evaluations per task."),
    max_evaluations: str | None = typer.Option(
        None, "--max-evaluations", metavar="N",
        help=f"Cap on the evaluations the study file asks for (default "
             f"{MAX_STUDY_EVALUATIONS})."),
    force: bool = typer.Option(False, "--force", help=FORCE_HELP + " Without --resume, "
                               "a stored study is started over."),
    parquet: bool = typer.Option(False, "--parquet",
                                 help="Also write history.parquet (needs pyarrow)."),
) -> None:
    """Run a design study (optimize, tolerance or doe)."""
    from suspkit.study.runner import planned_evaluations
    from suspkit.study.spec import load_study
    from suspkit.study.store import Store, parquet_modules

    if parquet:
        parquet_modules()          # a missing pyarrow is named before any work
    spec = load_study(file)
    batch_size = _count(batch, "--batch", "evaluations per task")
    n_workers = 1 if workers is None else _count(workers, "--workers", "workers", low=0)
    cap = parse_cap(max_evaluations, MAX_STUDY_EVALUATIONS, "--max-evaluations")
    planned, key, what = planned_evaluations(spec)
    check_cap(planned, cap, what=f"{what} are up to {planned} evaluations", key=key,
              option="--max-evaluations", source=str(file))
    dask = scheduler is not None or n_workers > 1
    if dask:
        require_extra(("distributed",), "a Dask executor",
                      key="--scheduler" if scheduler is not None else "--workers")
    if spec.mode == "doe":
        require_extra(("SALib.sample.sobol", "SALib.analyze.rbd_fast", "SALib.analyze.sobol"),
                      'mode = "doe"', key="mode", source=str(file))
    folder = out or Path("out") / file.stem
    names = tuple(n for n in OUTPUTS if (parquet or n != "history.parquet") and (
        spec.mode != "tolerance" or n not in ("best.toml", "before_after.png")))
    outputs = OutputFiles(folder, names, force=force, inputs=(file,))
    outputs.check()                 # a refused folder: nothing created, no work done
    store_path = folder / "study.sqlite"
    if store_path.is_dir() or (store_path.exists() and not store_path.is_file()):
        raise SuspkitInputError("is not a study store (not a regular file)",
                                source=str(store_path))
    sources = [spec.corner.source] + ([spec.vehicle.source] if spec.vehicle else [])
    key_of_study = fingerprint(file, *sources)
    shape = (len(spec.variables), tuple(t.states.size for t in spec.targets))
    store = None
    if store_path.exists() and (resume or not force):
        store = Store(store_path, key_of_study, resume, shape)     # refuses another study
    with ExitStack() as stack:
        executor, name = _executor(stack, scheduler, n_workers)
        print(f"study {spec.name}: {spec.mode}, up to {planned} evaluations, {name}")
        fresh = store is None
        try:
            if fresh:
                outputs.make()
                Store.remove(store_path)        # --force: the stored study started over
                store = Store(store_path, key_of_study, resume=False, shape=shape)
            met = _run_and_write(spec, store, executor, batch_size, outputs, parquet)
        except KeyboardInterrupt:
            if store is None:           # before the new store existed
                Store.remove(store_path)
                outputs.discard()
                raise
            done = len(store.indices())
            store.close()
            print(f"interrupted: {done} evaluations kept in {store_path}; continue with: "
                  f"suspkit study {file} --out {folder} --resume", file=sys.stderr)
            sys.exit(EXIT_INTERRUPTED)      # its own line said it: no second "aborted"
        except BaseException:
            if store is not None:
                store.close()
            if fresh:                   # a failed new study leaves no output set
                Store.remove(store_path)
                outputs.discard()
            raise
    if not met:
        raise typer.Exit(EXIT_NOT_MET)


def _run_and_write(spec, store, executor, batch_size: int, outputs: OutputFiles,
                   parquet: bool) -> bool:
    """Run (or continue) the study, write its outputs one by one; whether its
    targets are met (:func:`~suspkit.study.study_report.targets_met`)."""
    from rich.console import Console
    from rich.progress import (
        BarColumn,
        MofNCompleteColumn,
        Progress,
        TextColumn,
        TimeElapsedColumn,
        TimeRemainingColumn,
    )

    from suspkit.study import study_report
    from suspkit.study.runner import run_study

    columns = (TextColumn(f"study {spec.name}"), BarColumn(), MofNCompleteColumn(),
               TimeElapsedColumn(), TextColumn("left"), TimeRemainingColumn())
    with Progress(*columns, console=Console(stderr=True), transient=True) as bar:
        task = bar.add_task("study", total=None)
        result = run_study(spec, store, executor, batch_size,
                           lambda done, total: bar.update(task, completed=done, total=total))
    names = [v.name for v in spec.variables]
    files = {"history.csv": store.export_csv(names)}      # every file built, then written
    if parquet:
        files["history.parquet"] = store.export_parquet(names)
    store.close()
    figures = {}
    if result.best is not None and spec.mode != "tolerance":
        files["best.toml"] = study_report.best_file_text(spec, result)
        figures["before_after.png"] = files["before_after.png"] = (
            study_report.before_after_png(spec, result))
    lines = study_report.summary_lines(spec, result)
    files["summary.txt"] = "\n".join(lines) + "\n"
    files["report.html"] = study_report.report_html(
        spec, result, lines, figures, [store.path.name, *files])
    written = [store.path] + [outputs.write(name, data) for name, data in files.items()]
    for line in lines:
        print(line)
    print("wrote:")
    for path in written:
        print(f"  {path}")
    warning = study_report.doe_sample_warning(spec)
    if warning is not None:
        print(f"warning: {spec.source}: {warning}", file=sys.stderr)
    return study_report.targets_met(spec, result)


def _count(text: str, option: str, what: str, low: int = 1) -> int:
    """A whole number >= ``low`` given to ``option``."""
    try:
        n = int(text)
    except ValueError:
        raise SuspkitInputError(f"expected a whole number of {what}, got {text!r}",
                                key=option) from None
    if n < low:
        raise SuspkitInputError(f"must be at least {low}, got {n}", key=option)
    return n


def _executor(stack: ExitStack, scheduler: str | None, n_workers: int):
    """(the executor, its one-line description): in process unless a scheduler
    or more than one worker is asked for."""
    from suspkit.study.runner import DaskExecutor, LocalExecutor

    if scheduler is None and n_workers <= 1:
        return LocalExecutor(), "in process (--workers N > 1 for a Dask LocalCluster)"
    client = stack.enter_context(_client(scheduler, n_workers))
    where = (f"Dask scheduler {scheduler}" if scheduler is not None
             else f"Dask LocalCluster of {n_workers} workers")
    return DaskExecutor(client), where


SCHEDULER_TIMEOUT = "10s"
"""How long a study waits for its ``--scheduler`` to answer before the one-line error."""


@contextmanager
def _client(scheduler: str | None, n_workers: int):
    """A Dask client: to ``scheduler``, or to a LocalCluster of ``n_workers``
    single-threaded worker processes."""
    from distributed import Client, LocalCluster

    if scheduler is not None:
        try:
            client = Client(scheduler, timeout=SCHEDULER_TIMEOUT)
        except (OSError, ValueError, TypeError) as err:
            raise SuspkitInputError(f"cannot reach the scheduler ({err})",
                                    key="--scheduler") from None
        with client:
            yield client
        return
    with LocalCluster(n_workers=n_workers or os.cpu_count() or 1, threads_per_worker=1,
                      processes=True, dashboard_address=None) as cluster, Client(cluster) as client:
        yield client
