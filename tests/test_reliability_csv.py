"""Issue 11 item 2: a CSV row that is not exactly ``name,x,y,z`` with three plain
numbers is one error line naming the line number (exit 2), never read as the
first three numbers."""

from __future__ import annotations

import pytest
from cli_run import run_cli

GOOD = "name,x,y,z\nwheel_center,0,385,207\n"


@pytest.mark.parametrize(("row", "fragment"), [
    ("lca_front,1,000.5,160.55,156.35", "line 3: expected name,x,y,z, got 5 field(s) "
                                        "(a thousands separator or an extra column?)"),
    ("lca_front,1.5,160.55,156.35,extra", "line 3: expected name,x,y,z, got 5"),
    ("lca_front,1.5,160.55,156.35,", "line 3: expected name,x,y,z, got 5"),
    ('lca_front,"1,000.5",160.55,156.35', "line 3: coordinates must be plain decimal numbers, "
                                          "got '1,000.5'"),
    ("lca_front,1_000.5,160.55,156.35", "line 3: coordinates must be plain decimal"),
    ("lca_front,0x10,160.55,156.35", "line 3: coordinates must be plain decimal"),
    ("lca_front,inf,160.55,156.35", "line 3: coordinates must be finite"),
    ("lca_front,1e308,160.55,156.35", "line 3: coordinates must be finite and within"),
    ("lca_front;1;2;3", "line 3: expected name,x,y,z, got 1 field(s)"),
])
def test_a_malformed_row_is_one_line_naming_it(row, fragment, tmp_path, capsys):
    source = tmp_path / "c.csv"
    source.write_text(GOOD + row + "\n")
    result = run_cli(capsys, "import", source, "--out", tmp_path / "c.toml")
    assert result.code == 2, result.output
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1, result.stderr
    assert lines[0].startswith(f"error: {source}") and fragment in lines[0], lines[0]
    assert not (tmp_path / "c.toml").exists()


def test_a_header_must_have_four_fields_too(tmp_path, capsys):
    source = tmp_path / "c.csv"
    source.write_text("name,x,y,z,comment\nwheel_center,0,385,207\n")
    result = run_cli(capsys, "import", source)
    assert result.code == 2
    assert "line 1: expected name,x,y,z, got 5" in result.stderr
