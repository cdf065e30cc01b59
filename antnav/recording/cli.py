"""Command-line wiring of recordings: ``antnav run ... --record`` and ``antnav view``.

The runs layer's ``antnav/cli.py`` calls the three functions here; they own every
recording option, so the run command stays unaware of rerun.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from antnav.argtypes import whole_number
from antnav.recording.recorder import DEFAULT_CONNECT_URL, Recorder
from antnav.recording.viewer import (
    DATA_PORT,
    DEFAULT_BIND,
    RUN_RECORDING_NAME,
    WEB_PORT,
    open_viewer,
)

#: Sentinel for ``--record`` given without a file: record to ``DIR/run.rrd``.
_BESIDE_RESULTS = ""


_positive_int = whole_number(1)


def _port(text: str) -> int:
    """A TCP port N with N + 1 one too (the web viewer's two ports)."""
    value = whole_number(1)(text)
    if value > 65534:
        raise argparse.ArgumentTypeError(f"expected a port from 1 to 65534, got {value}")
    return value


def add_record_arguments(run_parser: argparse.ArgumentParser) -> None:
    """Add ``--record [FILE.rrd]``, ``--record-every N``, ``--connect [ADDR]`` to ``antnav run``."""
    group = run_parser.add_argument_group("recording (rerun)")
    group.add_argument(
        "--record",
        nargs="?",
        const=_BESIDE_RESULTS,
        default=None,
        metavar="FILE.rrd",
        help=f"write a rerun recording of the run (default: DIR/{RUN_RECORDING_NAME})",
    )
    group.add_argument(
        "--record-every",
        type=_positive_int,
        default=1,
        metavar="N",
        help="record the per-iteration data every N iterations, the 67 rays every 10·N and the "
        "RR and AR weights every 500·N (events are always kept; default 1)",
    )
    group.add_argument(
        "--connect",
        nargs="?",
        const=DEFAULT_CONNECT_URL,
        default=None,
        metavar="ADDR",
        help=f"stream the recording to a running rerun viewer (default {DEFAULT_CONNECT_URL})",
    )


def recorder_from_args(args: argparse.Namespace, run_dir: Path) -> Recorder | None:
    """The Recorder that ``antnav run``'s options ask for, or None when they ask for none.

    ``--record`` alone writes ``run_dir/run.rrd``; ``--record FILE`` writes FILE
    (relative to the working directory); ``--connect`` streams to a viewer, and
    may be combined with ``--record``. The Recorder is checked (writable path,
    viewer listening) before it is returned, so a bad path fails before the run
    starts, with a RecordingError naming it.
    """
    record = getattr(args, "record", None)
    connect = getattr(args, "connect", None)
    every = getattr(args, "record_every", 1)
    if record is None and connect is None:
        if every != 1:
            from antnav.recording.errors import RecordingError

            raise RecordingError(
                f"--record-every {every} needs --record or --connect (nothing is being recorded)"
            )
        return None
    path = None
    if record is not None:
        path = Path(run_dir) / RUN_RECORDING_NAME if record == _BESIDE_RESULTS else Path(record)
    name = f"antnav {Path(run_dir).name}"
    recorder = Recorder(path=path, connect=connect, every=every, recording_name=name)
    recorder.check()
    return recorder


def _view_main(args: argparse.Namespace) -> int:
    if args.bind is not None and not args.web:
        from antnav.recording.errors import RecordingError

        raise RecordingError(f"--bind {args.bind}: only the web viewer (--web) listens")
    if args.bind is not None:
        import ipaddress

        try:
            ipaddress.ip_address(args.bind)
        except ValueError:
            from antnav.recording.errors import RecordingError

            raise RecordingError(
                f"--bind {args.bind!r}: not an IP address (e.g. 127.0.0.1, 0.0.0.0, ::)"
            ) from None
    if args.port is not None and not args.web:
        from antnav.recording.errors import RecordingError

        raise RecordingError(f"--port {args.port}: only the web viewer (--web) listens")
    return open_viewer(
        Path(args.target), web=args.web, bind=args.bind or DEFAULT_BIND, port=args.port
    )


def add_view_command(subparsers) -> argparse.ArgumentParser:
    """Add ``antnav view DIR|FILE.rrd [--web]``; its parser's ``func(args)`` gives the exit code."""
    parser = subparsers.add_parser(
        "view",
        help="open the rerun viewer on a recording",
        description=(
            "Open the rerun viewer on a run's recording: FILE.rrd, or DIR/run.rrd for a run "
            "directory. The native viewer needs a display; --web serves the web viewer."
        ),
    )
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
        type=_port,
        default=None,
        metavar="N",
        help=f"with --web: serve the viewer on port N and the recording's data on N+1 "
        f"(default {WEB_PORT} and {DATA_PORT})",
    )
    parser.set_defaults(func=_view_main)
    return parser
