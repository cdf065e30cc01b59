"""Opening the rerun viewer on a recording (``antnav view``)."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

from antnav.recording.analytics import analytics_off_env

#: The file a run directory holds its recording in (``antnav run DIR --record``).
RUN_RECORDING_NAME = "run.rrd"


def resolve_recording(target: Path) -> Path:
    """The ``.rrd`` file ``target`` names: the file itself, or ``DIR/run.rrd`` for a run directory.

    Raises FileNotFoundError naming the path when there is no recording there.
    """
    target = Path(target)
    path = target / RUN_RECORDING_NAME if target.is_dir() else target
    if not path.is_file():
        where = f"{target} holds no {RUN_RECORDING_NAME}" if target.is_dir() else f"{path}"
        raise FileNotFoundError(
            f"no recording: {where} (record one with `antnav run ... --record`)"
        )
    return path


def rerun_executable() -> str | None:
    """Path of the ``rerun`` command-line viewer, or None when it is not installed."""
    found = shutil.which("rerun")
    if found:
        return found
    # rerun-sdk ships the binary inside its wheel; the console script may be off PATH (venvs).
    try:
        import rerun_cli
    except ImportError:
        return None
    bundled = Path(rerun_cli.__file__).parent / "rerun"
    return str(bundled) if bundled.is_file() else None


def has_display(environ: dict[str, str] | None = None) -> bool:
    """Whether a native (windowed) viewer can open here: macOS/Windows, or X11/Wayland on Linux."""
    env = os.environ if environ is None else environ
    if sys.platform in ("darwin", "win32"):
        return True
    return bool(env.get("DISPLAY") or env.get("WAYLAND_DISPLAY"))


#: Where the web viewer listens unless asked otherwise: this machine only, so nobody else on
#: the network can read a user's run.
DEFAULT_BIND = "127.0.0.1"
#: rerun's default ports: the web viewer over HTTP, and the recording's data over gRPC.
WEB_PORT, DATA_PORT = 9090, 9876


def viewer_command(path: Path, web: bool, executable: str, bind: str = DEFAULT_BIND) -> list[str]:
    """The command line that opens ``path`` in the native viewer, or serves the web viewer
    (HTTP on WEB_PORT, data on DATA_PORT) on the address ``bind`` only."""
    if not web:
        return [executable, str(path)]
    # --serve-web, not --web-viewer: that one also opens this machine's browser, which
    # writes its profile into the user's home (~/.config/chromium) and on a server opens
    # nothing anyone sees; the user opens the address listening_note prints.
    return [
        executable,
        "--serve-web",
        "--bind",
        bind,
        "--web-viewer-port",
        str(WEB_PORT),
        "--port",
        str(DATA_PORT),
        str(path),
    ]


def listening_note(bind: str) -> str:
    """Where the web viewer listens, said before it starts."""
    host = f"[{bind}]" if ":" in bind else bind
    shown = "localhost" if bind in ("127.0.0.1", "::1") else host
    data = f"rerun%2Bhttp%3A%2F%2F{host if shown == host else shown}%3A{DATA_PORT}%2Fproxy"
    note = (
        f"antnav view: serving the web viewer on http://{shown}:{WEB_PORT}/?url={data} (open "
        f"it in a browser; recording data on {host}:{DATA_PORT})"
    )
    if bind in ("127.0.0.1", "::1", "localhost"):
        return note + "; only this machine can open it (--bind 0.0.0.0 to share it)"
    return note + f"; anyone who can reach {bind} can open it"


def open_viewer(target: Path, web: bool = False, bind: str = DEFAULT_BIND) -> int:
    """Open the rerun viewer on a recording and wait for it; returns the exit code.

    ``target`` is a ``.rrd`` file or a run directory holding ``run.rrd``. The native
    viewer needs a display; ``web=True`` serves the web viewer over HTTP instead
    (``rerun --serve-web``) on ``bind`` only (default 127.0.0.1, this machine), and says
    where it listens; open that address in a browser. Without a
    recording, a viewer, or a display, prints why on stderr and returns non-zero
    (2: no recording, 3: no viewer or no display). The viewer runs with rerun's
    analytics off.
    """
    try:
        path = resolve_recording(Path(target))
    except FileNotFoundError as err:
        print(f"antnav view: {err}", file=sys.stderr)
        return 2
    executable = rerun_executable()
    if executable is None:
        print(
            "antnav view: the `rerun` viewer is not installed (pip install rerun-sdk); "
            f"the recording is {path}",
            file=sys.stderr,
        )
        return 3
    if not web and not has_display():
        print(
            "antnav view: no display here (neither DISPLAY nor WAYLAND_DISPLAY is set), so the "
            f"native viewer cannot open. Use `antnav view {target} --web` to serve the web "
            f"viewer, or copy {path} to a machine with a display and run `rerun {path.name}`.",
            file=sys.stderr,
        )
        return 3
    command = viewer_command(path, web, executable, bind)
    if web:
        print(listening_note(bind), file=sys.stderr, flush=True)
    try:
        return subprocess.call(command, env=analytics_off_env())
    except OSError as err:
        print(f"antnav view: cannot start {command[0]}: {err}", file=sys.stderr)
        return 3
    except KeyboardInterrupt:
        return 130
