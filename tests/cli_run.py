"""Run the ``suspkit`` console script in-process, exactly as the installed entry
point does (``suspkit.cli.main:main``), capturing exit code, stdout and stderr."""

from __future__ import annotations

import sys
from dataclasses import dataclass


@dataclass
class CliResult:
    code: int
    stdout: str
    stderr: str

    @property
    def output(self) -> str:
        return self.stdout + self.stderr


def run_cli(capsys, *args) -> CliResult:
    """``suspkit *args`` through ``main()``."""
    from suspkit.cli import main as cli_main

    argv = sys.argv
    sys.argv = ["suspkit", *map(str, args)]
    code = 0
    try:
        cli_main.main()
    except SystemExit as stop:
        code = stop.code if isinstance(stop.code, int) else (0 if stop.code is None else 1)
    finally:
        sys.argv = argv
    captured = capsys.readouterr()
    return CliResult(code, captured.out, captured.err)


def serve_and_stop(*args) -> tuple[str, str]:
    """Start ``suspkit view *args --port P`` as a subprocess, wait for its URL line
    (checked to name the port), fetch the page (HTTP 200, an HTML document),
    stop it with Ctrl-C (SIGINT) and return its (stdout, stderr) after checking
    it exited 0."""
    import signal
    import subprocess
    import urllib.request

    from suspkit.web.export import free_port

    port = free_port()
    proc = subprocess.Popen(["suspkit", "view", *map(str, args), "--port", str(port)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        url = f"http://127.0.0.1:{port}"
        for line in proc.stdout:
            if "Ctrl-C" in line:
                assert url in line
                break
        with urllib.request.urlopen(url, timeout=10) as page:
            assert page.status == 200 and b"<html" in page.read().lower()
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=20)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 0, err
    return out, err
