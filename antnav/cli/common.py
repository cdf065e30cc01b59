"""What every command shares: the usage error, exit codes, flag types and flag groups.

A flag group is declared once here and added by each command that takes it, so the flags
of ``suite``, ``calibrate`` and ``sensitivity`` are spelled, typed and checked alike.
"""

from __future__ import annotations

import argparse
import errno
import signal
import tomllib
from collections.abc import Callable
from pathlib import Path

from antnav.errors import AntnavError

EXIT_OK, EXIT_FAILED, EXIT_USAGE, EXIT_INTERRUPTED = 0, 1, 2, 130
EXIT_TERMINATED = 128 + signal.SIGTERM  # 143, the shell's code for a SIGTERM death

#: The errno values of a write refused for want of space: a full disk, a user's quota.
NO_SPACE = frozenset({errno.ENOSPC, errno.EDQUOT})


def whole_number(minimum: int) -> Callable[[str], int]:
    """An argparse ``type`` accepting whole numbers >= ``minimum``, naming the bad value."""

    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(
                f"expected a whole number >= {minimum}, got {text!r}"
            ) from None
        if value < minimum:
            raise argparse.ArgumentTypeError(f"expected a whole number >= {minimum}, got {value}")
        return value

    return parse


positive = whole_number(1)
non_negative = whole_number(0)


class UsageError(AntnavError):
    """Bad input from the command line; the message names the flag and value.

    ``key``: the flag, config key or path at fault, when there is one.
    """

    def __init__(self, message: str, key: str | None = None):
        self.key = key
        super().__init__(message)


def no_space(error: BaseException) -> OSError | None:
    """The first write that failed for want of space (:data:`NO_SPACE`) in the chain of
    ``error`` and the errors it was raised during, or None. The first one is the one to
    name (on a full disk the cleanup's own writes, the session line, fail after it), and
    among the errors of one failure the one that names its file."""
    found, seen = [], set()
    while error is not None and id(error) not in seen:
        seen.add(id(error))
        if isinstance(error, OSError) and error.errno in NO_SPACE:
            found.append(error)
        error = error.__cause__ or error.__context__
    named = [e for e in found if e.filename]
    return (named or found or [None])[-1]


def parse_set(items: list[str], flag: str = "--set") -> dict:
    """``--set KEY=VALUE`` pairs as overrides; VALUE is read as a TOML value (0.4, true, 3),
    else kept as a string."""
    overrides = {}
    for item in items or []:
        key, sep, text = item.partition("=")
        key = key.strip()
        if not sep or not key:
            raise UsageError(f"{flag} {item!r}: expected KEY=VALUE")
        try:
            value = tomllib.loads(f"v = {text.strip()}")["v"]
        except tomllib.TOMLDecodeError:
            value = text.strip()
        overrides[key] = value
    return overrides


def hours(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number of hours > 0, got {text!r}") from None
    if not (value > 0 and value < float("inf")):
        raise argparse.ArgumentTypeError(f"expected a number of hours > 0, got {text!r}")
    return value


def checked_out_dir(text, default: Path, marker: str | None = None) -> Path:
    """The checked output folder: ``--out`` if given (even ''), else ``default``; ``marker``:
    the file marking the command's kind of folder (a folder of another kind is refused)."""
    from antnav.runs.outdir import OutputDirError, check_out_dir

    try:
        return check_out_dir(default if text is None else text, marker=marker)
    except OutputDirError as error:
        raise UsageError(str(error), key="--out") from None


def check_run_memory(spec) -> None:
    """UsageError with the estimate when one run of ``spec``'s sizes (a RunSpec: its
    iterations, its brain_config's neurons) cannot fit in memory here."""
    from antnav.runs.checks import RunValueError
    from antnav.runs.checks import check_run_memory as check

    try:
        check(spec)
    except RunValueError as error:
        key = "--iterations" if error.key == "iterations" else "--set n_neurons"
        raise UsageError(f"{key}: {error}", key=key) from None


def add_backend_flags(parser: argparse.ArgumentParser, out_help: str) -> None:
    """Where and how runs go (suite, calibrate, sensitivity): backend, address, workers, the
    output folder (``out_help`` names its default) and the progress bar."""
    parser.add_argument(
        "--backend",
        default="local",
        choices=("local", "ray"),
        help="local processes (default) or Ray (pip install 'antnav[ray]')",
    )
    parser.add_argument(
        "--address",
        default=None,
        metavar="ADDR",
        help="join this Ray cluster (with --backend ray; default: start a local Ray instance)",
    )
    parser.add_argument(
        "--workers",
        type=positive,
        default=None,
        metavar="N",
        help="worker processes (local) or CPUs of a local Ray instance "
        "(default: the number of cores)",
    )
    parser.add_argument("--out", default=None, metavar="DIR", help=out_help)
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")


def check_backend_flags(args) -> None:
    """UsageError, before anything is written, for flags that the backend would ignore, or
    a backend that is not installed."""
    from antnav.runs.backends import check_backend

    if args.address is not None and args.backend != "ray":
        raise UsageError(
            f"--address {args.address}: joins a Ray cluster, so it needs --backend ray "
            f"(the {args.backend} backend would ignore it)",
            key="--address",
        )
    if args.address is not None and args.workers is not None:
        raise UsageError(
            f"--workers {args.workers}: sizes a local Ray instance; a cluster joined with "
            "--address uses its own CPUs",
            key="--workers",
        )
    check_backend(args.backend)


def show_progress(args) -> bool | None:
    """The progress bar: None (on a terminal) unless --no-progress."""
    return None if not args.no_progress else False


def backend_options(args) -> dict:
    """The keyword arguments of a run_suite / run_study / run_sensitivity call that say
    where runs go, from the backend flags."""
    return {
        "backend": args.backend,
        "workers": args.workers,
        "address": args.address,
        "show_progress": show_progress(args),
    }


def add_study_flags(parser: argparse.ArgumentParser, what: str, hours_help: str) -> None:
    """The flags of a study (calibrate, sensitivity): its file (``what`` names it), --resume,
    --hours, and the backend flags with the study folder as --out."""
    parser.add_argument("file", metavar="STUDY.toml", help=what)
    parser.add_argument(
        "--resume", action="store_true", help="continue the study in --out (after a stop or kill)"
    )
    parser.add_argument("--hours", type=hours, default=None, metavar="H", help=hours_help)
    add_backend_flags(parser, "the study folder (default logs/STUDY_NAME)")


def study_folder(args, name: str, marker: str) -> Path:
    """A study's folder, checked: --out, else logs/<the study's name>; ``marker``: the file
    marking that kind of study's folder (a folder of another kind is refused)."""
    return checked_out_dir(args.out or None, Path("logs") / name, marker)


def add_size_flags(
    parser: argparse.ArgumentParser,
    iterations: int | None,
    seed: int | None,
    iterations_help: str,
    seed_help: str,
) -> None:
    """A run's --iterations and --seed (``antnav run``, ``antnav demo``) with their defaults;
    None where the command fills them in itself (``antnav run`` from ``--from SUITE``)."""
    for flag, kind, default, metavar, help_text in (
        ("--iterations", positive, iterations, "N", iterations_help),
        ("--seed", non_negative, seed, "S", seed_help),
    ):
        parser.add_argument(flag, type=kind, default=default, metavar=metavar, help=help_text)


def add_key_value_flag(parser: argparse.ArgumentParser, flag: str, help_text: str) -> None:
    """A repeatable ``FLAG KEY=VALUE`` (--set, --world-set, --world-param), read by
    :func:`parse_set`."""
    parser.add_argument(flag, action="append", default=[], metavar="KEY=VALUE", help=help_text)


def default_run_dir(spec, world_name: str, from_suite: str | None = None) -> Path:
    """``antnav run``'s folder when no ``--out`` is given: ``logs/run-WORLD-SYSTEM-seedS-iN``,
    then ``-startK`` (K > 0), ``-dynamic``, ``-from-SUITE`` and a 6-hex digest of the brain
    overrides, world config and world parameters when any is set.

    Everything that makes two runs differ is in the name, so consecutive runs that differ
    only by a flag no longer overwrite each other's files; the same command gives the same
    folder (and the same files, bit for bit).
    """
    import hashlib
    import json

    parts = ["run", world_name, spec.system, f"seed{spec.seed}", f"i{spec.iterations}"]
    if spec.start:
        parts.append(f"start{spec.start}")
    if spec.drive != "kinematic":
        parts.append(spec.drive)
    if from_suite is not None:
        parts.append(f"from-{Path(from_suite).stem}")
    values = {
        "overrides": spec.overrides,
        "world_config": spec.world_config,
        "world_params": spec.world_params,
    }
    if any(values.values()):
        text = json.dumps(values, sort_keys=True, default=str)
        parts.append(hashlib.sha256(text.encode()).hexdigest()[:6])
    return Path("logs") / "-".join(parts)
