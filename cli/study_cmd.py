"""``suspkit study STUDY.toml``: inverse design (optimize), tolerance yield or
DOE over hardpoint variables, evaluations as batched Dask tasks (a
LocalCluster sized to the machine, or ``--scheduler tcp://host:port``), every
finished batch stored in ``<out>/study.sqlite`` (WAL) so ``--resume``
continues a killed study."""

from __future__ import annotations

import hashlib
import os
from contextlib import ExitStack, contextmanager
from pathlib import Path

import typer
from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

from suspkit.errors import SuspkitInputError
from suspkit.files import FORCE_HELP, write_output_file
from suspkit.limits import parse_cap
from suspkit.study import study_report
from suspkit.study.runner import DaskExecutor, LocalExecutor, run_study
from suspkit.study.spec import load_study
from suspkit.study.store import Store, parquet_modules


def register(app: typer.Typer) -> None:
    app.command("study")(study)


def fingerprint(path: Path, *sources: str) -> str:
    """The study file's and its corner's (and vehicle's) bytes, hashed."""
    digest = hashlib.sha256(path.read_bytes())
    for source in sources:
        digest.update(Path(source).read_bytes())
    return digest.hexdigest()


def study(
    file: Path = typer.Argument(..., metavar="STUDY.toml", help="Study file."),
    out: Path | None = typer.Option(None, "--out", metavar="DIR",
                                    help="Output folder (default out/<study stem>)."),
    resume: bool = typer.Option(False, "--resume", help="Continue the study stored in --out."),
    scheduler: str | None = typer.Option(None, "--scheduler", metavar="tcp://HOST:PORT",
                                         help="Use a running Dask scheduler."),
    workers: str | None = typer.Option(None, "--workers", metavar="N",
                                       help="LocalCluster workers (default: the CPU count; "
                                            "0 = no Dask, a plain loop)."),
    batch: str = typer.Option("50", "--batch", metavar="N", help="Evaluations per task."),
    force: bool = typer.Option(False, "--force", help=FORCE_HELP),
    parquet: bool = typer.Option(False, "--parquet",
                                 help="Also write history.parquet (needs pyarrow)."),
) -> None:
    """Run a design study (optimize, tolerance or doe)."""
    if parquet:
        parquet_modules()          # a missing pyarrow is named before any work
    spec = load_study(file)
    batch_size = int(parse_cap(batch, 50, "--batch"))     # evaluations per task, >= 1
    n_workers = _workers(workers)
    folder = out or Path("out") / file.stem
    if folder.exists() and not folder.is_dir():
        raise SuspkitInputError("exists and is not a folder", source=str(folder), key="--out")
    folder.mkdir(parents=True, exist_ok=True)
    sources = [spec.corner.source] + ([spec.vehicle.source] if spec.vehicle else [])
    store = Store(folder / "study.sqlite", fingerprint(file, *sources), resume)
    with ExitStack() as stack:
        executor = LocalExecutor()
        if scheduler is not None or n_workers != 0:
            executor = DaskExecutor(stack.enter_context(_client(scheduler, n_workers)))
        columns = (TextColumn(f"study {spec.name}"), BarColumn(), MofNCompleteColumn(),
                   TimeElapsedColumn())
        with Progress(*columns, console=Console(stderr=True), transient=True) as bar:
            task = bar.add_task("study", total=None)
            result = run_study(spec, store, executor, batch_size,
                               lambda done, total: bar.update(task, completed=done, total=total))
    written = [folder / "study.sqlite"]
    history = folder / "history.csv"
    store.export_csv(history, [v.name for v in spec.variables])
    written.append(history)
    if parquet:
        written.append(write_output_file(folder / "history.parquet",
                                         store.export_parquet([v.name for v in spec.variables]),
                                         option="--out", force=force, inputs=(file,)))
    store.close()
    if result.best is not None and spec.mode != "tolerance":
        for name, data in (("best.toml", study_report.best_file_text(spec, result)),
                           ("before_after.png", study_report.before_after_png(spec, result))):
            written.append(write_output_file(folder / name, data, option="--out", force=force,
                                             inputs=(file,)))
    lines = study_report.summary_lines(spec, result)
    written.append(write_output_file(folder / "summary.txt", "\n".join(lines) + "\n",
                                     option="--out", force=force, inputs=(file,)))
    for line in lines:
        print(line)
    print("wrote:")
    for path in written:
        print(f"  {path}")


def _workers(text: str | None) -> int | None:
    if text is None:
        return None
    try:
        n = int(text)
    except ValueError:
        n = -1
    if n < 0:
        raise SuspkitInputError(f"expected a whole number of workers, got {text!r}",
                                key="--workers")
    return n


@contextmanager
def _client(scheduler: str | None, n_workers: int | None):
    """A Dask client: to ``scheduler``, or to a LocalCluster of ``n_workers``
    single-threaded worker processes (default: the CPU count)."""
    from distributed import Client, LocalCluster

    if scheduler is not None:
        try:
            client = Client(scheduler, timeout="10s")
        except OSError as err:
            raise SuspkitInputError(f"cannot reach the scheduler ({err})",
                                    key="--scheduler") from None
        with client:
            yield client
        return
    with LocalCluster(n_workers=n_workers or os.cpu_count() or 1, threads_per_worker=1,
                      processes=True, dashboard_address=None) as cluster, Client(cluster) as client:
        yield client
