"""The guardian of a local Ray instance: it goes when the suite that started it goes.

``ray.init()`` starts a head node (GCS, raylet, agents, workers) as processes that outlive
a driver killed with SIGKILL, and some ignore SIGTERM. Before it starts Ray, the driver
marks the environment every Ray process inherits with a token, and starts this guardian
with a pipe on its stdin. When the pipe closes (the driver ended, however it ended), the
guardian kills every process whose environment holds the token, or that holds a file open
in Ray's temporary folder (agents that renamed themselves), and removes that folder (its
session files), then exits. Run as ``python -m antnav.runs.backends.guardian TOKEN DRIVER_PID
TEMP_DIR``.
"""

from __future__ import annotations

import os
import shutil
import signal
import sys
import time

#: The environment variable holding the token (its value is random per suite session).
TOKEN_VARIABLE = "ANTNAV_RAY_GUARD"
#: How long the guardian keeps sweeping for processes carrying the token (s).
SWEEP_SECONDS = 30.0
#: Consecutive empty looks (0.2 s apart) before the sweep ends: a child that a marked
#: process forked just before its kill can take a moment to show up, more so on a loaded
#: machine (its environ is unreadable while it execs).
QUIET_LOOKS = 10


def marked_processes(token: str, exclude: set[int], temp_dir: str | None = None) -> list[int]:
    """Pids of the processes (of this user) whose initial environment holds ``token``, or
    that hold a file open under ``temp_dir`` (Ray's session folder).

    The second test is needed because Ray's agents rename themselves with setproctitle,
    which may overwrite the memory /proc/PID/environ reads; their log files stay open in
    the session folder.
    """
    needle = f"{TOKEN_VARIABLE}={token}".encode()
    inside = None if temp_dir is None else os.path.realpath(temp_dir) + os.sep
    found = []
    for name in os.listdir("/proc"):
        if not name.isdigit() or int(name) in exclude:
            continue
        try:
            with open(f"/proc/{name}/environ", "rb") as environ:
                if needle in environ.read().split(b"\0"):
                    found.append(int(name))
                    continue
        except OSError:  # gone, or not ours
            continue
        if inside is not None and _holds_file_under(int(name), inside):
            found.append(int(name))
    return found


def _holds_file_under(pid: int, folder: str) -> bool:
    """Whether process ``pid`` has a file open (or its working folder) under ``folder``."""
    try:
        links = [f"/proc/{pid}/cwd"] + [
            f"/proc/{pid}/fd/{fd}" for fd in os.listdir(f"/proc/{pid}/fd")
        ]
    except OSError:
        return False
    for link in links:
        try:
            if os.readlink(link).startswith(folder):
                return True
        except OSError:
            continue
    return False


def sweep(
    token: str, exclude: set[int], seconds: float = SWEEP_SECONDS, temp_dir: str | None = None
) -> int:
    """SIGKILL every marked process until none is left (or ``seconds`` pass); returns how
    many were killed. Processes may still be spawning while it runs, hence the repeats."""
    killed: set[int] = set()
    quiet = 0
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline and quiet < QUIET_LOOKS:
        pids = marked_processes(token, exclude, temp_dir)
        for pid in pids:
            try:
                os.kill(pid, signal.SIGKILL)
                killed.add(pid)
            except OSError:
                pass
        quiet = 0 if pids else quiet + 1
        time.sleep(0.2)
    return len(killed)


def main(argv: list[str]) -> int:
    """Wait for stdin to close, then sweep and remove the temporary folder."""
    token, driver, temp_dir = argv[0], int(argv[1]), argv[2]
    # Terminal signals to the driver's group must not end the guardian before its sweep.
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGHUP, signal.SIG_IGN)
    while sys.stdin.buffer.read(65536):
        pass
    sweep(token, {os.getpid(), driver}, temp_dir=temp_dir)
    shutil.rmtree(temp_dir, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
