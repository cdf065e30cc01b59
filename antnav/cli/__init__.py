"""The ``antnav`` console script: demo, run, suite, report, calibrate, sensitivity, view, scene.

One module per command, its words, its arguments and its handler side by side (``NAME``,
``HELP``, ``DESCRIPTION``, ``add_arguments(parser)``, ``handle(args) -> exit code``); the
flags several commands share are declared once in :mod:`antnav.cli.common`.

Exit codes: 0 done; 1 some runs failed, or a write failed for want of space (a full disk:
one message naming the file, no traceback); 2 bad input (a suite file, a flag, a world); 130
interrupted, 143 terminated.
"""

from __future__ import annotations

import argparse
import os
import signal
import sys
import threading

from antnav import __version__
from antnav.cli import calibrate, demo, report, run, scene, sensitivity, suite, view
from antnav.cli.common import (
    EXIT_FAILED,
    EXIT_INTERRUPTED,
    EXIT_OK,
    EXIT_TERMINATED,
    EXIT_USAGE,
    UsageError,
    no_space,
    parse_set,
)

#: A reader closed stdout before the command had written all (128 + SIGPIPE, as a shell says).
EXIT_BROKEN_PIPE = 128 + int(signal.SIGPIPE)

__all__ = [
    "EXIT_FAILED",
    "EXIT_INTERRUPTED",
    "EXIT_OK",
    "EXIT_TERMINATED",
    "EXIT_USAGE",
    "UsageError",
    "build_parser",
    "main",
    "parse_set",
]

#: The commands in the order of ``antnav --help``.
COMMANDS = (demo, run, suite, report, calibrate, sensitivity, view, scene)


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of every subcommand (each documents all its flags in --help)."""
    parser = argparse.ArgumentParser(
        prog="antnav",
        description=(
            "A wheeled robot learns, reward-free, to avoid walls and seek targets with a "
            "modular neural network and classical reinforcement (Antonelo et al., IJCNN 2006), "
            "under MuJoCo."
        ),
    )
    parser.add_argument("--version", action="version", version=f"antnav {__version__}")
    commands = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for command in COMMANDS:
        sub = commands.add_parser(command.NAME, help=command.HELP, description=command.DESCRIPTION)
        command.add_arguments(sub)
        sub.set_defaults(func=command.handle)
    return parser


class Terminated(KeyboardInterrupt):
    """SIGTERM (``kill PID``), raised in the main thread like Ctrl-C."""


def _terminate(signum, frame) -> None:
    # One clean stop: a second SIGTERM during the cleanup kills at once (as kill -9 would,
    # which every output survives).
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    raise Terminated()


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``antnav`` console script; returns the exit code.

    SIGTERM stops a command as Ctrl-C does, so that a study or suite stopped by ``kill``
    still closes its workers and records its session (exit code 143, 130 for Ctrl-C).
    """
    parser = build_parser()
    args = parser.parse_args(argv)
    in_main_thread = threading.current_thread() is threading.main_thread()
    previous = signal.signal(signal.SIGTERM, _terminate) if in_main_thread else None
    try:
        code = _dispatch(args)
        sys.stdout.flush()  # inside the try: a reader gone (`| head`) is EPIPE here, not at exit
        return code
    except BrokenPipeError:
        # The reader closed the pipe (`antnav suite --list | head -1`): nothing left to say to
        # it. Python's own flush at exit would fail again and print a traceback, so stdout
        # goes to /dev/null first (the recipe of the signal module's docs, "Note on SIGPIPE").
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return EXIT_BROKEN_PIPE
    except OSError as error:
        # stdout itself full (`antnav suite --list > /dev/full`) at the last flush
        if no_space(error) is None:
            raise
        print(
            f"antnav {args.command}: error: cannot write standard output: {error.strerror}",
            file=sys.stderr,
        )
        devnull = os.open(os.devnull, os.O_WRONLY)  # as above: no second failure at exit
        os.dup2(devnull, sys.stdout.fileno())
        return EXIT_FAILED
    finally:
        if previous is not None:
            signal.signal(signal.SIGTERM, previous)


def _dispatch(args) -> int:
    from antnav.errors import AntnavError
    from antnav.runs.single import RunFailed

    try:
        return args.func(args)
    except AntnavError as error:  # bad input, named in the message (a flag, file, key)
        print(f"antnav {args.command}: error: {error}", file=sys.stderr)
        return EXIT_USAGE
    except RunFailed as error:
        print(f"antnav {args.command}: error: {error}", file=sys.stderr)
        return EXIT_FAILED
    except Terminated:
        print(f"antnav {args.command}: terminated (SIGTERM){_resume_hint(args)}", file=sys.stderr)
        return EXIT_TERMINATED
    except KeyboardInterrupt:
        print(f"antnav {args.command}: interrupted{_resume_hint(args)}", file=sys.stderr)
        return EXIT_INTERRUPTED
    except OSError as error:
        full = no_space(error)
        if full is None:
            raise  # any other OSError is a bug to see, not a message to hide it behind
        if full.filename is None and getattr(args, "list", False):
            raise  # a listing's print to a full stdout: main's handler says so
        where = f": cannot write {full.filename}" if full.filename else ""
        print(
            f"antnav {args.command}: error: {full.strerror or 'no space left'}{where}; free "
            f"some space and run the command again{_resume_hint(args)}",
            file=sys.stderr,
        )
        return EXIT_FAILED


def _resume_hint(args) -> str:
    """How to continue a stopped command that can be resumed (suite, calibrate, sensitivity)."""
    if args.command not in ("suite", "calibrate", "sensitivity") or getattr(args, "list", False):
        return ""
    out = f" --out {args.out}" if getattr(args, "out", None) else ""
    return (
        f"; the finished work is kept: continue with `antnav {args.command} {args.file} "
        f"--resume{out}`"
    )
