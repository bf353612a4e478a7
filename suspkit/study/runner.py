"""Running a study: the mode's evaluations as batched tasks on an executor (a
plain loop, or Dask distributed), each finished batch stored as it arrives,
stored work skipped on resume, and the mode's result computed from the store
alone (so a resumed or a re-scheduled run gives the same result).

- ``optimize``: bounded least squares (scipy ``least_squares``, trust region)
  with the exact Jacobian from each start: the file's design and the points of
  a scrambled Sobol sample of the bounds; one task per start, its whole
  history stored.
- ``tolerance``: Monte Carlo through the full nonlinear solve (normal,
  3 sigma = each variable's tolerance; scrambled-Sobol normal quasi-random
  samples), the yield against every target's band with its Wilson 95 %
  interval, and the variance of each target value linearised from the exact
  sensitivities at the nominal, attributed per variable.
- ``doe``: Latin hypercube (global indices by SALib RBD-FAST) or Saltelli-Sobol
  samples (SALib Sobol' first and total indices) of the cost and of each
  target's RMS error.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass
from functools import partial

import numpy as np
from scipy.optimize import least_squares, minimize
from scipy.stats import norm, qmc

from suspkit.study.evaluate import Evaluation, evaluate, evaluate_batch
from suspkit.study.spec import Study
from suspkit.study.store import Store

START_STRIDE = 1_000_000      # optimize: index = start * START_STRIDE + evaluation
NUDGE_BASE = 10 ** 9          # tolerance: the nudged nominal's samples from here
FINAL = START_STRIDE - 1      # the start's result
OPTIMIZE_BUDGET = 60          # least-squares evaluations per start, at most
Z95 = 1.959963984540054


class LocalExecutor:
    """Batches run in this process, in order."""

    def map(self, function: Callable, batches: list) -> Iterator:
        for batch in batches:
            yield function(batch)


class DaskExecutor:
    """Batches as Dask tasks on ``client``; results as they complete. A task
    lost with a worker is re-run by the scheduler (the evaluations are pure)."""

    def __init__(self, client):
        self.client = client

    def map(self, function: Callable, batches: list) -> Iterator:
        from distributed import as_completed

        futures = self.client.map(function, batches, pure=False)
        for future in as_completed(futures):
            yield future.result()


@dataclass(frozen=True)
class Nudge:
    """The nominal shift (per variable, mm or deg) that maximises the
    linearised yield, the linearised yield at the file's nominal and at the
    nudged one, and the yield sampled through the full solve at the nudged
    nominal (same samples, shifted) with its Wilson 95 % interval."""

    x: np.ndarray
    linear_yield_before: float
    linear_yield_after: float
    yield_fraction: float
    yield_ci: tuple[float, float]


@dataclass(frozen=True)
class StudyResult:
    """What a study found (fields by mode; None where not applicable)."""

    mode: str
    evaluations: int
    infeasible: int
    best: Evaluation | None = None
    starts: tuple[Evaluation, ...] = ()
    yield_fraction: float | None = None
    yield_ci: tuple[float, float] | None = None
    mc_variance: tuple[np.ndarray, ...] = ()
    linear_variance: tuple[np.ndarray, ...] = ()
    attribution: tuple[np.ndarray, ...] = ()      # per target: (states, variables) shares
    nudge: Nudge | None = None                     # tolerance with nudge = true
    indices: dict | None = None     # doe: per output SALib's {"S1", "ST"}, or why none (str)


def _scaled_sobol(study: Study, n: int, seed: int) -> np.ndarray:
    """n quasi-random points in the unit cube: scrambled Sobol when n is a
    power of two (its balance needs that), scrambled Halton otherwise."""
    d = len(study.variables)
    if n & (n - 1) == 0:
        return qmc.Sobol(d, scramble=True, seed=seed).random(n)
    return qmc.Halton(d, scramble=True, seed=seed).random(n)


def start_points(study: Study) -> np.ndarray:
    """The file's design (all zeros) and starts-1 Sobol points in the bounds."""
    points = [np.zeros(len(study.variables))]
    if study.starts > 1:
        unit = _scaled_sobol(study, study.starts - 1, study.seed)
        points += list(qmc.scale(unit, study.lower, study.upper))
    return np.array(points)


def tolerance_samples(study: Study) -> np.ndarray:
    """Normal samples, sigma = tolerance / 3, from scrambled Sobol points."""
    unit = _scaled_sobol(study, study.samples, study.seed)
    sigma = np.array([v.tolerance for v in study.variables]) / 3.0
    return norm.ppf(np.clip(unit, 1e-12, 1 - 1e-12)) * sigma


def doe_problem(study: Study) -> dict:
    return {"num_vars": len(study.variables), "names": [v.name for v in study.variables],
            "bounds": [list(v.bounds) for v in study.variables]}


def doe_samples(study: Study) -> np.ndarray:
    if study.doe_method == "lhs":
        unit = qmc.LatinHypercube(len(study.variables), seed=study.seed).random(study.samples)
        return qmc.scale(unit, study.lower, study.upper)
    from SALib.sample import sobol as saltelli

    return saltelli.sample(doe_problem(study), study.samples, calc_second_order=False,
                           seed=study.seed)


def optimize_start(study: Study, start: tuple[int, list[float]]) -> list[Evaluation]:
    """One start's least-squares run: its evaluation history and (index FINAL)
    the result."""
    number, x0 = start
    history: list[Evaluation] = []
    cache: dict[bytes, Evaluation] = {}

    def at(x):
        key = np.asarray(x, float).tobytes()
        if key not in cache:
            e = evaluate(study, number * START_STRIDE + len(history), x, jacobian=True)
            history.append(e)
            cache[key] = e
        return cache[key]

    fit = least_squares(lambda x: at(x).residual, np.asarray(x0, float),
                        jac=lambda x: at(x).jacobian, bounds=(study.lower, study.upper),
                        method="trf", x_scale="jac", ftol=1e-14, xtol=1e-14, gtol=1e-14,
                        max_nfev=OPTIMIZE_BUDGET)
    final = at(fit.x)
    result = Evaluation(number * START_STRIDE + FINAL, final.x, final.status,
                        final.message or f"least_squares: {fit.message}", final.residual,
                        final.values)
    return [*history, result]


def planned_evaluations(study: Study) -> tuple[int, str, str]:
    """(the most evaluations the study can take, the file key that sets it, what
    it is): optimize starts x :data:`OPTIMIZE_BUDGET`, tolerance samples (twice
    with a nudge), doe samples (Saltelli-Sobol: N (d + 2))."""
    if study.mode == "optimize":
        return (study.starts * OPTIMIZE_BUDGET, "optimize.starts",
                f"{study.starts} starts of up to {OPTIMIZE_BUDGET} evaluations")
    if study.mode == "tolerance":
        n = study.samples * (2 if study.nudge else 1)
        return n, "tolerance.samples", f"{study.samples} samples" + (
            " about two nominals (nudge)" if study.nudge else "")
    if study.doe_method == "sobol":
        d = len(study.variables)
        return (study.samples * (d + 2), "doe.samples",
                f"Saltelli-Sobol of {study.samples} x ({d} variables + 2)")
    return study.samples, "doe.samples", f"{study.samples} samples"


def _batches(items: list, size: int) -> list[list]:
    return [items[i:i + size] for i in range(0, len(items), size)]


def run_study(study: Study, store: Store, executor=None, batch_size: int = 50,
              progress: Callable[[int, int], None] | None = None) -> StudyResult:
    """Run (or continue) the study's evaluations, storing each finished batch;
    ``progress(done, total)`` after each."""
    executor = executor or LocalExecutor()
    done = store.indices()
    if study.mode == "optimize":
        starts = [(i, x.tolist()) for i, x in enumerate(start_points(study))]
        pending = [s for s in starts if s[0] * START_STRIDE + FINAL not in done]
        _run(executor, partial(optimize_start, study), [[s] for s in pending], store,
             len(starts), len(starts) - len(pending), progress, per_item=True)
        return _optimize_result(study, store)
    samples = tolerance_samples(study) if study.mode == "tolerance" else doe_samples(study)
    if study.mode == "tolerance":   # the nominal with its exact Jacobian, index -1
        if -1 not in done:
            store.add([evaluate(study, -1, np.zeros(len(study.variables)))])
    tasks = [(i, x.tolist()) for i, x in enumerate(samples) if i not in done]
    if study.mode == "tolerance" and study.nudge:   # the same samples about the nudged nominal
        shift = nudge_x(study, _nominal(study))
        tasks += [(NUDGE_BASE + i, (shift + x).tolist()) for i, x in enumerate(samples)
                  if NUDGE_BASE + i not in done]
    total = len(samples) * (2 if study.mode == "tolerance" and study.nudge else 1)
    _run(executor, partial(evaluate_batch, study), _batches(tasks, batch_size), store,
         total, total - len(tasks), progress)
    if study.mode == "tolerance":
        return _tolerance_result(study, store)
    return _doe_result(study, store, samples)


def _run(executor, function, batches: list, store: Store, total: int, done: int,
         progress, per_item: bool = False) -> None:
    if progress is not None:
        progress(done, total)
    for result in executor.map(_flatten(function) if per_item else function, batches):
        store.add(result)
        done += 1 if per_item else sum(1 for e in result if e.index >= 0)
        if progress is not None:
            progress(done, total)


def _flatten(function):
    """A per-item task function applied to a one-item batch."""
    return partial(_apply_first, function)


def _apply_first(function, batch):
    return function(batch[0])


def _optimize_result(study: Study, store: Store) -> StudyResult:
    evaluations = store.evaluations()
    finals = tuple(e for e in evaluations if e.index % START_STRIDE == FINAL)
    feasible = [e for e in finals if e.status == "ok"]
    best = min(feasible, key=lambda e: (e.cost, e.index)) if feasible else None
    history = [e for e in evaluations if e.index % START_STRIDE != FINAL]
    return StudyResult("optimize", len(history), sum(e.status != "ok" for e in history),
                       best=best, starts=finals)


def wilson_interval(successes: int, n: int) -> tuple[float, float]:
    """Wilson score 95 % interval of a proportion."""
    p = successes / n
    centre = (p + Z95 ** 2 / (2 * n)) / (1 + Z95 ** 2 / n)
    half = Z95 * np.sqrt(p * (1 - p) / n + Z95 ** 2 / (4 * n * n)) / (1 + Z95 ** 2 / n)
    return float(centre - half), float(centre + half)


def _nominal(study: Study) -> Evaluation:
    """The file's nominal with its exact Jacobian."""
    return evaluate(study, -1, np.zeros(len(study.variables)), jacobian=True)


def _passes(study: Study, e: Evaluation) -> bool:
    return e.status == "ok" and all(np.all(np.abs(v - t.values) <= t.tolerance)
                                    for v, t in zip(e.values, study.targets, strict=True))


def _linear_rows(study: Study, nominal: Evaluation) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Every target row's offset value - target, d value / d x and band
    half-width (column units) at the nominal."""
    scale = np.concatenate([np.full(t.states.size, t.tolerance / t.weight)
                            for t in study.targets])
    band = np.concatenate([np.full(t.states.size, t.tolerance) for t in study.targets])
    return nominal.residual * scale, nominal.jacobian * scale[:, None], band


def linear_yield(study: Study, nominal: Evaluation, shift: np.ndarray) -> float:
    """The yield of the nominal shifted by ``shift`` on the linearised model,
    each row's band probability multiplied (rows taken as independent)."""
    return float(np.exp(_log_yield(study, *_linear_rows(study, nominal), shift)))


def _log_yield(study: Study, offset, slope, band, shift) -> float:
    """log of :func:`linear_yield` from the rows of :func:`_linear_rows`."""
    sigma = np.array([v.tolerance for v in study.variables]) / 3.0
    spread = np.maximum(np.sqrt(((slope * sigma) ** 2).sum(axis=1)), 1e-300)
    mean = offset + slope @ shift
    p = norm.cdf((band - mean) / spread) - norm.cdf((-band - mean) / spread)
    return float(np.sum(np.log(np.maximum(p, 1e-300))))


def nudge_x(study: Study, nominal: Evaluation) -> np.ndarray:
    """The shift of the nominal (within the variables' bounds) that maximises
    the linearised yield (L-BFGS-B on its logarithm)."""
    rows = _linear_rows(study, nominal)
    fit = minimize(lambda s: -_log_yield(study, *rows, s), np.zeros(len(study.variables)),
                   method="L-BFGS-B", bounds=list(zip(study.lower, study.upper, strict=True)))
    return fit.x


def _tolerance_result(study: Study, store: Store) -> StudyResult:
    stored = store.evaluations()
    samples = [e for e in stored if 0 <= e.index < NUDGE_BASE]
    ok = [e for e in samples if e.status == "ok"]
    passed = sum(_passes(study, e) for e in ok)
    nominal = _nominal(study)
    nudge = None
    if study.nudge:
        nudged = [e for e in stored if e.index >= NUDGE_BASE]
        shift = nudge_x(study, nominal)
        hits = sum(_passes(study, e) for e in nudged)
        nudge = Nudge(shift, linear_yield(study, nominal, np.zeros_like(shift)),
                      linear_yield(study, nominal, shift), hits / len(nudged),
                      wilson_interval(hits, len(nudged)))
    sigma = np.array([v.tolerance for v in study.variables]) / 3.0
    slope = _linear_rows(study, nominal)[1]
    mc, linear, shares = [], [], []
    row = 0
    for k, t in enumerate(study.targets):
        n_states = t.states.size
        values = np.array([e.values[k] for e in ok])
        mc.append(values.var(axis=0, ddof=1) if len(ok) > 1 else np.full(n_states, np.nan))
        parts = (slope[row:row + n_states] * sigma) ** 2
        linear.append(parts.sum(axis=1))
        shares.append(parts / np.where(parts.sum(axis=1, keepdims=True) > 0,
                                       parts.sum(axis=1, keepdims=True), 1.0))
        row += n_states
    return StudyResult("tolerance", len(samples), len(samples) - len(ok),
                       yield_fraction=passed / len(samples),
                       yield_ci=wilson_interval(passed, len(samples)), mc_variance=tuple(mc),
                       linear_variance=tuple(linear), attribution=tuple(shares),
                       nudge=nudge)


def _doe_outputs(study: Study, evaluations: Iterable[Evaluation]) -> dict[str, np.ndarray]:
    evals = list(evaluations)
    outputs = {"cost": np.array([e.cost if e.status == "ok" else np.nan for e in evals])}
    for k, t in enumerate(study.targets):
        outputs[f"rms_{t.column}"] = np.array(
            [np.sqrt(np.mean((e.values[k] - t.values) ** 2)) if e.status == "ok" else np.nan
             for e in evals])
    return outputs


def _doe_result(study: Study, store: Store, samples: np.ndarray) -> StudyResult:
    from SALib.analyze import rbd_fast
    from SALib.analyze import sobol as sobol_analyze

    evals = [e for e in store.evaluations() if e.index >= 0]
    problem = doe_problem(study)
    indices = {}
    for name, y in _doe_outputs(study, evals).items():
        if not np.all(np.isfinite(y)):
            indices[name] = "infeasible samples"
            continue
        if np.ptp(y) <= 1e-12 * max(1.0, float(np.max(np.abs(y)))):
            indices[name] = "the output does not vary over the samples"
            continue
        try:
            with np.errstate(all="ignore"):
                if study.doe_method == "lhs":
                    harmonics = max(1, min(10, len(y) // 8))
                    found = rbd_fast.analyze(problem, samples, y, M=harmonics, seed=study.seed)
                    found = {"S1": np.asarray(found["S1"])}
                else:
                    found = sobol_analyze.analyze(problem, y, calc_second_order=False,
                                                  seed=study.seed)
                    found = {"S1": np.asarray(found["S1"]), "ST": np.asarray(found["ST"])}
        except (ZeroDivisionError, ValueError, IndexError, np.linalg.LinAlgError):
            found = None
        if found is None or not all(np.all(np.isfinite(v)) for v in found.values()):
            indices[name] = f"too few samples ({len(y)}) for the estimator"
            continue
        indices[name] = found
    ok = [e for e in evals if e.status == "ok"]
    best = min(ok, key=lambda e: (e.cost, e.index)) if ok else None
    return StudyResult("doe", len(evals), len(evals) - len(ok), best=best, indices=indices)
