"""``suspkit view FILE``: the browser 3-D viewer (viser) of a corner file (shown
as a mirrored axle), an axle file (a dependent axle, bump and roll sliders) or
a vehicle file (both axles), or ``--export`` of the bump
sweep as a self-contained HTML playback / of one pose as GLB."""

from __future__ import annotations

import ipaddress
import socket
import sys
import time
from pathlib import Path

import numpy as np
import typer

from suspkit.cli.options import (
    DEFAULT_BUMP,
    DEFAULT_STEPS,
    parse_number,
    parse_range,
    parse_steps,
)
from suspkit.errors import SuspkitInputError
from suspkit.file_kinds import is_vehicle_table
from suspkit.files import FORCE_HELP
from suspkit.hardpoints import read_toml
from suspkit.vehicle import vehicle_from_dict


def register(app: typer.Typer) -> None:
    app.command("view")(view)


def parse_port(text: str) -> int:
    """A TCP port 1..65535."""
    try:
        port = int(text)
    except ValueError:
        raise SuspkitInputError(f"expected a port number, got {text!r}", key="--port") from None
    if not 1 <= port <= 65535:
        raise SuspkitInputError(f"must be between 1 and 65535, got {port}", key="--port")
    return port


def check_host(host: str) -> str:
    """``host`` if it is an address of this machine the viewer can listen on: an IP
    address or a name that resolves, and that a socket can bind."""
    if host.replace(".", "").isdigit() and not _is_ip(host):
        raise SuspkitInputError(f"not a valid IPv4 address: {host!r}", key="--host")
    try:
        infos = socket.getaddrinfo(host, None, type=socket.SOCK_STREAM)
    except (socket.gaierror, UnicodeError, ValueError) as err:
        reason = getattr(err, "strerror", None) or str(err)
        raise SuspkitInputError(f"not an address of this machine: {host!r} ({reason})",
                                key="--host") from None
    family, _, _, _, address = infos[0]
    try:
        with socket.socket(family, socket.SOCK_STREAM) as sock:
            sock.bind((address[0], 0))
    except OSError as err:
        raise SuspkitInputError(f"cannot listen on {host!r} ({err.strerror})",
                                key="--host") from None
    return host


def _is_ip(host: str) -> bool:
    try:
        ipaddress.ip_address(host)
    except ValueError:
        return False
    return True


def is_loopback(host: str) -> bool:
    """True for ``localhost`` and loopback IP addresses (127.0.0.0/8, ::1): only this
    machine can reach the viewer there."""
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


def _vehicle_cases(file: Path) -> dict:
    """The built-in load cases of a vehicle file for the viewer's selector ({}
    for a corner file, whose loads need a vehicle)."""
    from suspkit.loads.cases import vehicle_case_loads
    from suspkit.vehicle_design import design

    data = read_toml(file)
    if not is_vehicle_table(data):
        return {}
    vehicle = vehicle_from_dict(data, source=str(file), base_dir=file.parent)
    return vehicle_case_loads(design(vehicle, size=False))


def view(
    file: Path = typer.Argument(..., metavar="FILE",
                                help="Hardpoint (corner), axle or vehicle TOML file."),
    host: str = typer.Option("127.0.0.1", "--host", metavar="ADDRESS",
                             help="Address to serve on (0.0.0.0 exposes it to the network)."),
    port: str = typer.Option("8080", "--port", metavar="PORT", help="TCP port."),
    bump: str = typer.Option(DEFAULT_BUMP, "--bump", metavar="MIN:MAX",
                             help="Travel slider and sweep range MIN:MAX, mm."),
    steps: str = typer.Option(str(DEFAULT_STEPS), "--steps", metavar="N",
                              help="States in the sweep."),
    export: Path | None = typer.Option(None, "--export", metavar="FILE",
                                       help="Write NAME.html (sweep playback) or NAME.glb "
                                            "(one pose) instead of serving."),
    travel: str = typer.Option("0", "--travel", metavar="MM",
                               help="Pose of a .glb export: travel mm."),
    force: bool = typer.Option(False, "--force", help=FORCE_HELP),
) -> None:
    """Open the 3-D viewer in the browser, or export it."""
    from suspkit.web.app import Ranges, Viewer
    from suspkit.web.axle_app import AxleFileViewer
    from suspkit.web.export import check_export, write_export
    from suspkit.web.model import DependentAxleModel, axles_from_file

    low, high = parse_range(bump, "--bump", "mm")
    ranges = Ranges(travel_mm=(low, high), steps=parse_steps(steps))
    if export is not None:
        pose = (parse_number(travel, "--travel", "mm"), 0.0, 0.0)
        check_export(export, force=force, inputs=(file,))
    else:
        port_number = parse_port(port)
        host = check_host(host)
    title, axles = axles_from_file(file)
    dependent = [isinstance(m, DependentAxleModel) for m in axles]
    if export is None and any(dependent) and len(axles) > 1:
        raise SuspkitInputError("the live viewer shows one dependent axle at a time, this "
                                "vehicle has two axles (view its axle file, or --export)",
                                source=str(file), key="rear" if dependent[1] else "front")
    if export is not None:
        path = write_export(export, axles, np.linspace(low, high, ranges.steps), pose,
                            force=force)
        print(f"wrote {path}")
        return
    if not is_loopback(host):
        print(f"warning: serving on {host}: anyone who can reach this address can use the "
              "viewer and write files through its 'save as'", file=sys.stderr)
    if any(dependent):
        viewer = AxleFileViewer(axles[0], title, host=host, port=port_number, ranges=ranges)
    else:
        viewer = Viewer(axles, title, host=host, port=port_number, ranges=ranges,
                        load_cases=_vehicle_cases(file))
    shown = "127.0.0.1" if host in ("0.0.0.0", "::") else host
    print(f"suspkit viewer of {title}: http://{shown}:{viewer.server.get_port()}  "
          "(Ctrl-C to stop)", flush=True)
    try:
        while True:
            time.sleep(1.0)
    except KeyboardInterrupt:
        pass
    finally:
        viewer.stop()
        print("viewer stopped")
