"""Issue 11 items 3 and 5: outputs are written atomically as a set under one
overwrite policy (suspkit replaces only its own unchanged outputs, recorded in
the folder's manifest; anything else needs --force), an interrupted run leaves
the previous results intact, and every bad output path is one line, exit 2."""

from __future__ import annotations

import json
import os
import shutil
import stat
from pathlib import Path

import pytest
from cli_run import run_cli
from unprivileged import ROOT, run_suspkit

MANIFEST = ".suspkit-outputs.json"        # suspkit.files.MANIFEST, spelt out: the contract
FRONT = ROOT / "hardpoints" / "ecoprt_front.toml"
VEHICLE = ROOT / "hardpoints" / "ghike_shim.toml"
SHORT = ["--bump=-10:10", "--steps=5"]
CSV = [*SHORT, "--format=csv"]          # no plots: fast


def _one_error_line(result) -> str:
    assert result.code == 2, result.output
    assert "Traceback" not in result.output
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1, result.stderr
    return lines[0]


def _corner_csv() -> str:
    """The seed-002 front corner as a name,x,y,z CSV."""
    from suspkit.hardpoints import load_corner

    corner = load_corner(FRONT)
    rows = {**corner.points, "wheel_center": corner.wheel_center_mm}
    return "".join(f"{k},{float(v[0])!r},{float(v[1])!r},{float(v[2])!r}\n"
                   for k, v in rows.items())


def _snapshot(folder: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in sorted(folder.iterdir())}


def _no_staging_left(parent: Path) -> None:
    left = [p.name for p in parent.rglob("*") if ".suspkit-stage-" in p.name]
    assert not left, left


# -- item 3: sets, reruns, interruption -------------------------------------------------

def test_a_rerun_with_fewer_sweeps_leaves_no_stale_files(tmp_path, capsys):
    out = tmp_path / "out"
    first = run_cli(capsys, "sweep", FRONT, *CSV, "--roll=-2:2", "--out", out)
    assert first.code == 0, first.output
    assert sorted(os.listdir(out)) == [MANIFEST, "bump.csv", "roll.csv"]
    second = run_cli(capsys, "sweep", FRONT, *SHORT, "--out", out, "--format", "json")
    assert second.code == 0, second.output
    assert sorted(os.listdir(out)) == [MANIFEST, "bump.json"]
    manifest = json.loads((out / MANIFEST).read_text())
    assert manifest["run"] == "sweep" and list(manifest["files"]) == ["bump.json"]
    _no_staging_left(tmp_path)


@pytest.mark.parametrize("victim", ["write_csv", "report_html"])
def test_ctrl_c_while_writing_leaves_the_previous_results(tmp_path, capsys, monkeypatch,
                                                          victim):
    out = tmp_path / "out"
    formats = "csv" if victim == "write_csv" else "csv,html"
    assert run_cli(capsys, "sweep", FRONT, *SHORT, "--roll=-2:2", "--format", formats,
                   "--out", out).code == 0
    before = _snapshot(out)

    from suspkit import report
    from suspkit.table import SweepTable

    def half_then_interrupt(*args, **kwargs):
        path = next(a for a in args if isinstance(a, Path)) if victim == "write_csv" else None
        if path is not None:
            path.write_text("travel_mm,camber_deg\n1.0,")     # half a file, then Ctrl-C
        raise KeyboardInterrupt

    if victim == "write_csv":
        monkeypatch.setattr(SweepTable, "write_csv", half_then_interrupt)
    else:
        monkeypatch.setattr(report, "report_html", half_then_interrupt)
    result = run_cli(capsys, "sweep", FRONT, *SHORT, "--format", formats, "--out", out)
    assert result.code == 130
    assert _snapshot(out) == before
    _no_staging_left(tmp_path)


def test_ctrl_c_in_a_first_run_leaves_no_folder(tmp_path, capsys, monkeypatch):
    from suspkit.table import SweepTable

    monkeypatch.setattr(SweepTable, "write_csv", lambda *a, **k: (_ for _ in ()).throw(
        KeyboardInterrupt))
    result = run_cli(capsys, "sweep", FRONT, *CSV, "--out", tmp_path / "new" / "out")
    assert result.code == 130
    assert not (tmp_path / "new").exists()


def test_a_single_file_is_replaced_atomically(tmp_path, monkeypatch):
    from suspkit.files import write_output_file

    target = tmp_path / "corner.toml"
    write_output_file(target, "old = 1\n", option="--out")
    real_fsync = os.fsync

    def interrupted(fd):
        real_fsync(fd)
        raise KeyboardInterrupt

    monkeypatch.setattr(os, "fsync", interrupted)
    with pytest.raises(KeyboardInterrupt):
        write_output_file(target, "new = 2\n", option="--out")
    assert target.read_text() == "old = 1\n"
    assert sorted(os.listdir(tmp_path)) == [MANIFEST, "corner.toml"]


def test_a_vary_batch_replaces_a_single_run(tmp_path, capsys):
    out = tmp_path / "sim"
    single = run_cli(capsys, "simulate", VEHICLE, "-m", "step-steer", "--duration-s", "0.3",
                     "--out", out)
    assert single.code == 0, single.output
    assert (out / "timeseries.csv").is_file()
    batch = run_cli(capsys, "simulate", VEHICLE, "-m", "step-steer", "--duration-s", "0.3",
                    "--vary", "sprung_mass_kg=1400:1500:2", "--out", out)
    assert batch.code == 0, batch.output
    assert sorted(os.listdir(out)) == [MANIFEST, "batch_summary.csv"]


def test_foreign_content_is_refused_without_force_and_kept_with_it(tmp_path, capsys):
    out = tmp_path / "results"
    out.mkdir()
    (out / "my_notes.txt").write_text("mine")
    line = _one_error_line(run_cli(capsys, "sweep", FRONT, *CSV, "--out", out))
    assert line == (f"error: {out}: holds 1 entry suspkit did not write or that changed since "
                    "(my_notes.txt): pass --force to write into it anyway, or choose another "
                    "--out")
    forced = run_cli(capsys, "sweep", FRONT, *CSV, "--roll=-1:1", "--out", out, "--force")
    assert forced.code == 0, forced.output
    again = run_cli(capsys, "sweep", FRONT, *CSV, "--out", out, "--force")
    assert again.code == 0
    names = set(os.listdir(out))
    assert "my_notes.txt" in names and "bump.csv" in names and "roll.csv" not in names
    assert (out / "my_notes.txt").read_text() == "mine"


def test_an_edited_output_is_not_overwritten(tmp_path, capsys):
    out = tmp_path / "out"
    assert run_cli(capsys, "sweep", FRONT, *CSV, "--out", out).code == 0
    (out / "bump.csv").write_text("edited by hand\n")
    line = _one_error_line(run_cli(capsys, "sweep", FRONT, *CSV, "--out", out))
    assert "(bump.csv): pass --force" in line


def test_view_export_and_design_out_follow_the_policy(tmp_path, capsys):
    glb = tmp_path / "pose.glb"
    assert run_cli(capsys, "view", FRONT, "--export", glb).code == 0
    assert run_cli(capsys, "view", FRONT, "--export", glb).code == 0     # own: replaced
    foreign = tmp_path / "other.glb"
    foreign.write_bytes(b"not ours")
    line = _one_error_line(run_cli(capsys, "view", FRONT, "--export", foreign))
    assert line.startswith(f"error: {foreign}: exists and suspkit did not write it")
    assert foreign.read_bytes() == b"not ours"
    design = tmp_path / "design.json"
    done = run_cli(capsys, "design", ROOT / "hardpoints" / "ecoprt.toml", "--out", design)
    assert done.code == 0, done.output
    assert "vehicle" in json.loads(design.read_text())
    design.write_text("{}")
    line = _one_error_line(run_cli(capsys, "design", ROOT / "hardpoints" / "ecoprt.toml",
                                   "--out", design))
    assert "--force" in line


def test_output_folder_api_swaps_the_whole_set(tmp_path):
    from suspkit.files import OutputFolder

    out = tmp_path / "set"
    with OutputFolder(out, run="test") as stage:
        (stage / "a.txt").write_text("1")
        (stage / "b.txt").write_text("1")
    with OutputFolder(out, run="test") as stage:
        assert not (out / "c.txt").exists()
        (stage / "c.txt").write_text("2")
        assert sorted(os.listdir(out)) == [MANIFEST, "a.txt", "b.txt"]   # untouched meanwhile
    assert sorted(os.listdir(out)) == [MANIFEST, "c.txt"]
    with pytest.raises(RuntimeError), OutputFolder(out, run="test") as stage:
        (stage / "d.txt").write_text("3")
        raise RuntimeError("a failing run")
    assert sorted(os.listdir(out)) == [MANIFEST, "c.txt"]
    _no_staging_left(tmp_path)


# -- item 5: bad output paths ---------------------------------------------------------

def test_out_under_a_file(tmp_path, capsys):
    blocker = tmp_path / "file.txt"
    blocker.write_text("x")
    line = _one_error_line(run_cli(capsys, "sweep", FRONT, *CSV, "--out", blocker / "sub"))
    assert line == f"error: {blocker / 'sub'}: cannot write: {blocker} is a file"
    line = _one_error_line(run_cli(capsys, "simulate", VEHICLE, "-m", "step-steer",
                                   "--out", blocker))
    assert line == f"error: {blocker}: exists and is not a folder: --out names a folder"
    assert blocker.read_text() == "x"


def test_out_in_proc(capsys):
    line = _one_error_line(run_cli(capsys, "sweep", FRONT, *CSV, "--out", "/proc/suspkit"))
    assert line.startswith("error: /proc/suspkit: cannot write (")


def test_a_directory_named_like_an_output(tmp_path, capsys):
    out = tmp_path / "out"
    (out / "bump.csv").mkdir(parents=True)
    line = _one_error_line(run_cli(capsys, "sweep", FRONT, *CSV, "--out", out))
    assert "(bump.csv): pass --force" in line
    line = _one_error_line(run_cli(capsys, "sweep", FRONT, *CSV, "--out", out, "--force"))
    assert line == f"error: {out / 'bump.csv'}: cannot write (is a directory)"
    assert (out / "bump.csv").is_dir() and not (out / "report.html").exists()
    _no_staging_left(tmp_path)


def test_simulate_validates_before_creating_out(tmp_path, capsys):
    out = tmp_path / "sim"
    line = _one_error_line(run_cli(capsys, "simulate", VEHICLE, "-m", "step-steer",
                                   "--speed-kmh", "1", "--out", out))
    assert line.startswith("error: --speed-kmh: ")
    assert not out.exists()


def test_import_out_paths(tmp_path, capsys):
    csv = tmp_path / "c.csv"
    csv.write_text(_corner_csv())
    missing = tmp_path / "nowhere" / "c.toml"
    line = _one_error_line(run_cli(capsys, "import", csv, "--out", missing))
    assert line == f"error: {missing}: cannot write: the folder {missing.parent} does not exist"
    folder = tmp_path / "folder"
    folder.mkdir()
    line = _one_error_line(run_cli(capsys, "import", csv, "--out", folder, "--force"))
    assert line == f"error: {folder}: is a directory: --out names the file to write"


@pytest.fixture
def locked(tmp_path):
    """A read-only folder (and its cleanup)."""
    folder = tmp_path / "locked"
    folder.mkdir()
    (folder / "own").mkdir()                  # writable, in a read-only folder
    shutil.copy(FRONT, folder / FRONT.name)
    (folder / "c.csv").write_text(_corner_csv())
    folder.chmod(0o555)
    yield folder
    folder.chmod(0o755)


def _env() -> dict:
    return {**os.environ, "PYTHONDONTWRITEBYTECODE": "1"}


def test_read_only_folders(locked):
    """As a user who cannot write there: --out into a read-only folder, the default
    out/ in a read-only working folder, import --out into a read-only folder."""
    cases = [
        (["sweep", FRONT, *CSV, "--out", locked / "out"], f"error: {locked / 'out'}: "
                                                            "cannot write (Permission denied)"),
        (["sweep", FRONT.name, *CSV], "error: out/ecoprt_front: cannot write "
                                        "(Permission denied)"),
        (["import", "c.csv", "--out", locked / "c.toml"], f"error: {locked / 'c.toml'}: "
                                                          "cannot write (Permission denied)"),
    ]
    for args, expected in cases:
        done = run_suspkit(args, cwd=locked, env=_env())
        assert done.returncode == 2, done.stderr
        assert done.stderr.strip() == expected, done.stderr
    assert sorted(os.listdir(locked)) == ["c.csv", FRONT.name, "own"]
    # a writable output folder in a read-only one: its files are renamed into it
    for extra in (["--roll=-1:1"], []):
        done = run_suspkit(["sweep", FRONT, *CSV, *extra, "--out", locked / "own"],
                           cwd=locked, env=_env())
        assert done.returncode == 0, done.stderr
    assert sorted(os.listdir(locked / "own")) == [MANIFEST, "bump.csv"]
    assert not stat.S_IMODE(locked.stat().st_mode) & 0o222


def test_a_run_forced_into_a_folder_keeps_single_outputs_there(tmp_path, capsys):
    """An imported TOML (a single output, recorded in the folder's manifest) is not
    a leftover of a run: a sweep forced into its folder keeps it."""
    folder = tmp_path / "work"
    folder.mkdir()
    csv = folder / "c.csv"
    csv.write_text(_corner_csv())
    assert run_cli(capsys, "import", csv).code == 0
    assert "holds" in _one_error_line(run_cli(capsys, "sweep", FRONT, *CSV, "--out", folder))
    assert run_cli(capsys, "sweep", FRONT, *CSV, "--out", folder, "--force").code == 0
    assert run_cli(capsys, "sweep", FRONT, *CSV, "--out", folder, "--force").code == 0
    assert sorted(os.listdir(folder)) == [MANIFEST, "bump.csv", "c.csv", "c.toml"]
