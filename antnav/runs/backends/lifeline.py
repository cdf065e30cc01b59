"""Child processes that end when the process that started them dies, however it dies.

A suite's driver can be killed with SIGKILL, which runs no cleanup: its worker processes
would keep computing (or block forever writing to a pipe nobody reads). Each worker calls
:func:`die_with_parent` first: on Linux the kernel sends it SIGKILL when its parent ends
(``prctl(PR_SET_PDEATHSIG)``), and everywhere a watchdog thread polls the parent's pid
and exits when the worker has been re-parented.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import os
import signal
import sys
import threading
import time

#: prctl option: the signal this process receives when its parent thread ends (linux/prctl.h).
PR_SET_PDEATHSIG = 1
#: How often the watchdog looks at the parent's pid (s).
WATCH_SECONDS = 0.5


def _set_parent_death_signal(sig: int) -> bool:
    """Ask Linux to send ``sig`` to this process when its parent ends; False elsewhere."""
    if not sys.platform.startswith("linux"):
        return False
    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6", use_errno=True)
        return libc.prctl(PR_SET_PDEATHSIG, int(sig), 0, 0, 0) == 0
    except (OSError, AttributeError):
        return False


def _watch(parent_pid: int) -> None:
    while True:
        time.sleep(WATCH_SECONDS)
        if os.getppid() != parent_pid:
            os._exit(1)  # no cleanup: the parent that wanted the results is gone


def die_with_parent(parent_pid: int) -> None:
    """Make this process end when ``parent_pid`` (its parent) ends (see the module docstring).

    If the parent is already gone (it died before this call), exits at once.
    """
    _set_parent_death_signal(signal.SIGKILL)
    if os.getppid() != parent_pid:
        os._exit(1)
    threading.Thread(target=_watch, args=(parent_pid,), name="antnav-lifeline", daemon=True).start()
