"""Outputs of a finished study: the best design as a hardpoint file, a
before/after figure (targeted curves of the start and the best design, target
bands shaded), the moved points in mm, whether the variables are
identifiable, a text summary per mode that says whether the targets are met,
and the report page.

Targets met (the exit code, ``suspkit study``: 0 met, 3 not met): optimize and
doe: a feasible candidate exists and the best one is within every target's
tolerance at every state; tolerance: a feasible sample exists (the yield is
the answer, whatever its value)."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from suspkit.hardpoints import corner_to_dict
from suspkit.report import figure_png, page_html, png_img_html
from suspkit.study.evaluate import candidate, evaluate
from suspkit.study.runner import StudyResult
from suspkit.study.spec import Study
from suspkit.study.sweeps import INPUTS, columns_of
from suspkit.toml_writer import format_hardpoint_toml

IDENTIFIABLE_RATIO = 1e-6     # smallest / largest singular value of the scaled Jacobian
#: doe: fewer samples than max(this, DOE_SAMPLES_PER_VARIABLE x variables) give
#: indices too rough to rank the variables (RBD-FAST's harmonics, Sobol's
#: estimators): the summary and stderr say so
DOE_MIN_SAMPLES = 32
DOE_SAMPLES_PER_VARIABLE = 8


def doe_sample_warning(study: Study) -> str | None:
    """The sample-size warning of a doe study with too few samples (None otherwise)."""
    needed = max(DOE_MIN_SAMPLES, DOE_SAMPLES_PER_VARIABLE * len(study.variables))
    if study.mode != "doe" or study.samples >= needed:
        return None
    return (f"doe.samples: global indices from {study.samples} samples are rough (noise of "
            f"the order of the indices themselves): use at least {needed} for "
            f"{len(study.variables)} variables")


def best_file_text(study: Study, result: StudyResult) -> str:
    corner = candidate(study, result.best.x)
    header = [f"{study.name}: best design of suspkit study {study.source} (cost "
              f"{result.best.cost:.6g})"]
    return format_hardpoint_toml(corner_to_dict(corner), header)


def moved_points(study: Study, x: np.ndarray) -> dict[str, np.ndarray]:
    """Each moved point's displacement from the study's corner (mm)."""
    corner = candidate(study, x)
    return {p: corner.points[p] - study.corner.points[p]
            for v in study.variables for p in v.points}


def identifiability(study: Study, x: np.ndarray) -> tuple[bool, np.ndarray]:
    """(identifiable, singular values of the residual Jacobian at x): the
    variables are locally identifiable from the targets when the Jacobian
    has full column rank."""
    jac = evaluate(study, 0, x, jacobian=True).jacobian
    singular = np.linalg.svd(jac, compute_uv=False)
    return bool(singular[-1] > IDENTIFIABLE_RATIO * singular[0]), singular


#: before/after figure: panels per row and the size of one (in)
PANELS_PER_ROW = 3
PANEL_IN = (3.4, 2.7)


def before_after_png(study: Study, result: StudyResult) -> bytes:
    """One panel per targeted column (of each sweep): the start's and the best
    design's curves, every target on it as markers with its tolerance as error
    bars (design and load targets are in the summary)."""
    curves = [t for t in study.targets if t.kind == "curve"]
    panels = list(dict.fromkeys((t.sweep, t.column) for t in curves))
    best = candidate(study, result.best.x)
    sweeps = {kind: [columns_of(kind, c, study.inputs(kind), study.wheelbase_mm)
                     for c in (study.corner, best)] for kind in {t.sweep for t in curves}}
    ncols = min(PANELS_PER_ROW, max(len(panels), 1))
    nrows = max(1, -(-len(panels) // PANELS_PER_ROW))
    fig = Figure(figsize=(PANEL_IN[0] * ncols, PANEL_IN[1] * nrows), dpi=100)
    if not panels:
        fig.add_subplot(1, 1, 1).set_title("no curve targets", fontsize=9)
    for k, (kind, column) in enumerate(panels):
        ax = fig.add_subplot(nrows, ncols, k + 1)
        inputs = study.inputs(kind)
        before, after = sweeps[kind]
        ax.plot(inputs, before[column], color="0.5", lw=1.2, label="start")
        ax.plot(inputs, after[column], color="tab:blue", lw=1.2, label="best")
        for t in curves:
            if (t.sweep, t.column) == (kind, column):
                ax.errorbar(inputs[t.states], t.values, yerr=t.tolerance, fmt="o", ms=3,
                            color="tab:green", ecolor="tab:green", elinewidth=0.8, capsize=2,
                            label="target +- tolerance")
        ax.set_xlabel(f"{INPUTS[kind][0]}", fontsize=8)
        ax.set_title(column, fontsize=9)
        ax.tick_params(labelsize=7)
        ax.grid(alpha=0.3)
    if panels:
        handles, labels = fig.axes[0].get_legend_handles_labels()
        unique = dict(zip(labels, handles, strict=True))
        fig.axes[0].legend(unique.values(), unique.keys(), fontsize=7)
    fig.subplots_adjust(left=0.09, right=0.98, top=1 - 0.35 / (PANEL_IN[1] * nrows),
                        bottom=0.5 / (PANEL_IN[1] * nrows), wspace=0.35, hspace=0.6)
    return figure_png(fig)


def targets_met(study: Study, result: StudyResult) -> bool:
    """Whether the study's answer meets its targets (module docstring)."""
    if result.mode == "tolerance":
        return result.evaluations > result.infeasible
    return result.best is not None and not _missed(study, result.best)


def _missed(study: Study, best) -> list[str]:
    """The columns of the targets the evaluation ``best`` misses."""
    return [t.column for t, v in zip(study.targets, best.values, strict=True)
            if not np.all(np.abs(v - t.values) <= t.tolerance)]


def _state(study: Study, t, i: int) -> str:
    """Where state ``i`` of target ``t`` is: " at travel +20 mm" ('' for a scalar)."""
    if t.kind != "curve":
        return ""
    name, unit = INPUTS[t.sweep]
    return f" at {name.rsplit('_', 1)[0]} {study.inputs(t.sweep)[t.states[i]]:+g} {unit}"


def summary_lines(study: Study, result: StudyResult) -> list[str]:
    lines = [f"{study.name}: {study.mode}, {len(study.variables)} variables, "
             f"{result.evaluations} evaluations ({result.infeasible} infeasible)"]
    if result.mode == "tolerance":
        lo, hi = result.yield_ci
        lines.append(f"yield {100 * result.yield_fraction:.1f} % (95 % CI {100 * lo:.1f}.."
                     f"{100 * hi:.1f} %)")
        if result.evaluations == result.infeasible:
            lines.append("no feasible sample: targets not met")
        for t, mc, lin, share in zip(study.targets, result.mc_variance, result.linear_variance,
                                     result.attribution, strict=True):
            i = int(np.argmax(lin))
            top = int(np.argmax(share[i]))
            sampled = (f"std MC {np.sqrt(mc[i]):.4g}" if np.isfinite(mc[i])
                       else "std MC - (fewer than 2 feasible samples)")
            source = (f"{100 * share[i, top]:.0f} % from {study.variables[top].name}"
                      if lin[i] > 0 else "no variable moves it")
            lines.append(f"  {t.column}: {sampled}, linearised {np.sqrt(lin[i]):.4g}"
                         f"{_state(study, t, i)}; {source}")
        if result.nudge is not None:
            n = result.nudge
            lo, hi = n.yield_ci
            lines.append(f"nudged nominal: yield {100 * n.yield_fraction:.1f} % (95 % CI "
                         f"{100 * lo:.1f}..{100 * hi:.1f} %); linearised "
                         f"{100 * n.linear_yield_before:.1f} % -> "
                         f"{100 * n.linear_yield_after:.1f} %")
            for v, value in zip(study.variables, n.x, strict=True):
                if abs(value) > 1e-9:
                    lines.append(f"  nudge {v.name}: {value:+.4f} {v.unit}")
        return lines
    if result.best is None:
        lines.append("no feasible candidate: targets not met")
        return lines
    lines.append(f"best cost {result.best.cost:.6g} at index {result.best.index}")
    for t, v in zip(study.targets, result.best.values, strict=True):
        error = np.abs(v - t.values)
        i = int(np.argmax(error))
        lines.append(f"  {t.column}: max |error| {error[i]:.4g}{_state(study, t, i)} "
                     f"(tolerance {t.tolerance:g}){'' if error[i] <= t.tolerance else ': not met'}")
    missed = _missed(study, result.best)
    lines.append("targets met" if not missed else
                 f"targets not met: {', '.join(missed)} outside the tolerance")
    for point, d in moved_points(study, result.best.x).items():
        lines.append(f"  moved {point}: [{d[0]:+.3f}, {d[1]:+.3f}, {d[2]:+.3f}] mm")
    if result.mode == "optimize":
        ok, singular = identifiability(study, result.best.x)
        lines.append(f"variables {'identifiable' if ok else 'NOT identifiable'} from the "
                     f"targets (Jacobian singular values {singular[-1]:.3g}..{singular[0]:.3g})")
    if result.indices:
        warning = doe_sample_warning(study)
        if warning is not None:
            lines.append(f"warning: {warning}")
        for output, found in result.indices.items():
            if isinstance(found, str):
                lines.append(f"  {output}: no global indices ({found})")
                continue
            text = ", ".join(f"{v.name} S1 {s:.2f}" for v, s in zip(study.variables,
                                                                    found["S1"], strict=True))
            lines.append(f"  {output}: {text}")
    return lines


def report_html(study: Study, result: StudyResult, lines: list[str],
                figures: dict[str, bytes], links: list[str]) -> str:
    """The study's report page: the summary, the figures, the data files."""
    import html

    meta = {"study": study.source, "corner": study.corner.source, "mode": study.mode,
            "variables": len(study.variables), "targets": len(study.targets),
            "targets met": "yes" if targets_met(study, result) else "no"}
    body = ["<h2>Summary</h2><pre>" + html.escape("\n".join(lines)) + "</pre>"]
    body += [f"<h2>{html.escape(name)}</h2>{png_img_html(png, name)}"
             for name, png in figures.items()]
    return page_html(f"{study.name}: {study.mode} study", meta, body, links)
