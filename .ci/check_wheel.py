"""CI: the wheel is a working install on its own (issue 13).

Builds antnav's wheel from a copy of the checkout, installs it into a fresh venv and runs
``antnav run`` (short), ``antnav demo`` (short), ``antnav suite --list``, the shipped
``smoke`` suite by name and ``antnav run --from`` a shipped suite from a folder outside the
checkout, so the models and suites must come from the wheel (issue 22: the suites, copied
from tasks/ by setup.py, and the LICENSE). The fresh venv reuses the third-party
dependencies of the venv running this script (one ``.pth`` line, no second download); the
checkout itself is not importable there. Everything is written into one temporary folder,
removed at the end. Run it with the CI venv's Python: ``.venv/bin/python .ci/check_wheel.py``.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import sysconfig
import tempfile
import time
import zipfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
NOT_COPIED = shutil.ignore_patterns(
    ".git", ".venv", "logs", "build", "*.egg-info", "__pycache__", ".*_cache", "*.rrd"
)


def _run(cmd: list[str], cwd: Path, env: dict[str, str]) -> str:
    print("$", " ".join(str(c) for c in cmd), flush=True)
    done = subprocess.run(cmd, cwd=cwd, env=env, text=True, capture_output=True)
    print(done.stdout, end="")
    if done.returncode != 0:
        print(done.stderr, end="", file=sys.stderr)
        raise SystemExit(f"check_wheel: {cmd[0]} failed with exit code {done.returncode}")
    return done.stdout


def main() -> int:
    started = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="antnav-wheel-") as tmp_name:
        tmp = Path(tmp_name)
        # Anything a tool would cache (matplotlib's font list, ...) stays in tmp too.
        env = {**os.environ, "MPLCONFIGDIR": str(tmp / "mpl"), "XDG_CACHE_HOME": str(tmp)}
        env.pop("PYTHONPATH", None)
        # A copy, because setuptools writes build/ and *.egg-info/ next to the sources.
        src = tmp / "src"
        shutil.copytree(REPO, src, ignore=NOT_COPIED)
        dist = tmp / "dist"
        _run([sys.executable, "-m", "pip", "wheel", "-q", "--no-deps", "-w", dist, src], tmp, env)
        (wheel,) = dist.glob("antnav-*.whl")
        names = set(zipfile.ZipFile(wheel).namelist())
        # py.typed and every model file of the checkout, whatever worlds it holds; every
        # suite of tasks/ (and tasks/physics/) as antnav/suites/.
        expected = ["antnav/py.typed"] + [
            p.relative_to(src).as_posix() for p in (src / "antnav" / "models").rglob("*.xml")
        ]
        suites = [p.relative_to(src / "tasks") for p in (src / "tasks").glob("*.toml")]
        suites += [p.relative_to(src / "tasks") for p in (src / "tasks").glob("physics/*.toml")]
        expected += [f"antnav/suites/{p.as_posix()}" for p in suites]
        licences = [n for n in names if n.split("/")[0].endswith(".dist-info")]
        if not any(n.endswith("/LICENSE") for n in licences):
            raise SystemExit(f"check_wheel: {wheel.name} has no LICENSE in its dist-info")
        missing = [n for n in expected if n not in names]
        if missing:
            raise SystemExit(f"check_wheel: {wheel.name} lacks {', '.join(missing)}")

        venv = tmp / "venv"
        _run([sys.executable, "-m", "venv", "--without-pip", venv], tmp, env)
        py = venv / "bin" / "python"
        purelib = subprocess.check_output(
            [py, "-c", "import sysconfig; print(sysconfig.get_path('purelib'))"], text=True
        ).strip()
        # Dependencies from this venv, appended after the fresh site-packages; this venv's
        # editable antnav is a .pth hook, which a path line does not run.
        deps = sysconfig.get_path("purelib")
        Path(purelib, "_antnav_ci_deps.pth").write_text(deps + "\n")
        _run(
            [sys.executable, "-m", "pip", "--python", py, "install", "-q", "--no-deps", wheel],
            tmp,
            env,
        )
        work = tmp / "elsewhere"
        work.mkdir()
        where = _run([py, "-c", "import antnav; print(antnav.__file__)"], work, env).strip()
        if not where.startswith(str(venv)):
            raise SystemExit(f"check_wheel: antnav was imported from {where}, not the wheel")
        antnav = str(venv / "bin" / "antnav")
        _run([antnav, "--version"], work, env)
        run = ["--world", "risky", "--iterations", "300", "--seed", "1", "--out", tmp / "run"]
        _run([antnav, "run", *run], work, env)
        _run([antnav, "demo", "--iterations", "1000", "--out", tmp / "demo"], work, env)
        listed = _run([antnav, "suite", "--list"], work, env).splitlines()
        shipped = sorted(p.with_suffix("").as_posix() for p in suites)
        if sorted(line.split()[0] for line in listed) != shipped:
            raise SystemExit(f"check_wheel: antnav suite --list does not list {shipped}")
        smoke = ["suite", "smoke", "--workers", "2", "--no-progress", "--out", tmp / "smoke"]
        if "9 runs done" not in _run([antnav, *smoke], work, env):
            raise SystemExit("check_wheel: the shipped smoke suite did not run its 9 runs")
        one = ["--from", "table1_calibrated", "--system", "system1", "--iterations", "300"]
        _run([antnav, "run", *one, "--out", tmp / "from"], work, env)
        if sorted(p.name for p in work.iterdir()):
            raise SystemExit(f"check_wheel: antnav wrote into the working folder: {work}")
    print(f"check_wheel: ok in {time.perf_counter() - started:.1f} s", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
