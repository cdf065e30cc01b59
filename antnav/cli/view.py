"""``antnav view``: the rerun viewer on a run's recording (``antnav run --record``)."""

from __future__ import annotations

import argparse
from pathlib import Path

from antnav.cli import common

NAME = "view"
HELP = "open the rerun viewer on a recording"
DESCRIPTION = (
    "Open the rerun viewer on a run's recording: FILE.rrd, or DIR/run.rrd for a run "
    "directory. The native viewer needs a display; --web serves the web viewer."
)


def port(text: str) -> int:
    """A TCP port N with N + 1 one too (the web viewer's two ports)."""
    value = common.positive(text)
    if value > 65534:
        raise argparse.ArgumentTypeError(f"expected a port from 1 to 65534, got {value}")
    return value


def add_arguments(parser) -> None:
    """The command's flags, added to its parser."""
    from antnav.recording.viewer import DATA_PORT, DEFAULT_BIND, WEB_PORT

    parser.add_argument("target", metavar="DIR|FILE.rrd", help="a recording or a run directory")
    parser.add_argument("--web", action="store_true", help="serve the web viewer instead")
    parser.add_argument(
        "--bind",
        default=None,
        metavar="ADDR",
        help=f"with --web: the address to listen on (default {DEFAULT_BIND}, this machine "
        "only; 0.0.0.0 shares the recording with the whole network)",
    )
    parser.add_argument(
        "--port",
        type=port,
        default=None,
        metavar="N",
        help=f"with --web: serve the viewer on port N and the recording's data on N+1 "
        f"(default {WEB_PORT} and {DATA_PORT})",
    )


def handle(args) -> int:
    from antnav.recording.viewer import DEFAULT_BIND, open_viewer

    if args.bind is not None and not args.web:
        raise common.UsageError(f"--bind {args.bind}: only the web viewer (--web) listens")
    if args.bind is not None:
        import ipaddress

        try:
            ipaddress.ip_address(args.bind)
        except ValueError:
            raise common.UsageError(
                f"--bind {args.bind!r}: not an IP address (e.g. 127.0.0.1, 0.0.0.0, ::)"
            ) from None
    if args.port is not None and not args.web:
        raise common.UsageError(f"--port {args.port}: only the web viewer (--web) listens")
    return open_viewer(
        Path(args.target), web=args.web, bind=args.bind or DEFAULT_BIND, port=args.port
    )
