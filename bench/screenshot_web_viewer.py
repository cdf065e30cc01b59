"""A screenshot of rerun's web viewer in headless Chromium (how docs/figures/recording_3d.png
was made).

Serve a recording first (``antnav view DIR --web``: the web viewer on 127.0.0.1:9090, its
data on 127.0.0.1:9876), then::

    python bench/screenshot_web_viewer.py OUT.png [--wait 45] [--url URL]

Chromium (Debian's ``chromium``) runs headless with SwiftShader's software WebGL, with its
profile, HOME and caches in a temporary folder that is removed afterwards, and is driven
over the DevTools protocol on 127.0.0.1 (the ``websockets`` package): ``--screenshot`` on
the command line fires before the viewer's WebAssembly has loaded (the page still says
"Loading Application Bundle"), so the page is opened, left ``--wait`` seconds to load and
draw, and captured then.
"""

from __future__ import annotations

import argparse
import asyncio
import base64
import json
import os
import shutil
import subprocess
import tempfile
import time
import urllib.request
from pathlib import Path

import websockets

VIEWER_URL = "http://127.0.0.1:9090/?url=rerun%2Bhttp%3A%2F%2F127.0.0.1%3A9876%2Fproxy"
DEVTOOLS_PORT = 9333
WIDTH, HEIGHT = 1600, 1000


def chromium_command(profile: Path) -> list[str]:
    """Headless Chromium with software WebGL, nothing fetched, DevTools on 127.0.0.1."""
    return [
        "chromium",
        "--headless",
        "--no-sandbox",
        "--disable-gpu",
        "--disable-quic",
        "--no-first-run",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
        f"--user-data-dir={profile}",
        "--use-angle=swiftshader",
        "--enable-unsafe-swiftshader",
        f"--window-size={WIDTH},{HEIGHT}",
        "--remote-debugging-address=127.0.0.1",
        f"--remote-debugging-port={DEVTOOLS_PORT}",
        "about:blank",
    ]


def page_socket(deadline_s: float = 20.0) -> str:
    """The DevTools WebSocket address of Chromium's first page, once it answers."""
    started = time.monotonic()
    while True:
        try:
            with urllib.request.urlopen(f"http://127.0.0.1:{DEVTOOLS_PORT}/json") as answer:
                targets = json.load(answer)
            return next(t for t in targets if t["type"] == "page")["webSocketDebuggerUrl"]
        except (OSError, StopIteration):
            if time.monotonic() - started > deadline_s:
                raise SystemExit("screenshot: Chromium's DevTools did not answer") from None
            time.sleep(0.2)


async def capture(socket: str, url: str, wait_s: float) -> tuple[str, bytes]:
    """(the page's title, a PNG of it) after ``wait_s`` seconds on ``url``."""
    async with websockets.connect(socket, max_size=2**28) as ws:
        ids = iter(range(1, 1_000_000))

        async def call(method: str, **params):
            my = next(ids)
            await ws.send(json.dumps({"id": my, "method": method, "params": params}))
            while True:
                message = json.loads(await ws.recv())
                if message.get("id") == my:
                    return message.get("result", {})

        await call(
            "Emulation.setDeviceMetricsOverride",
            width=WIDTH,
            height=HEIGHT,
            deviceScaleFactor=1,
            mobile=False,
        )
        await call("Page.navigate", url=url)
        await asyncio.sleep(wait_s)
        title = await call("Runtime.evaluate", expression="document.title")
        shot = await call("Page.captureScreenshot", format="png")
        return title.get("result", {}).get("value", ""), base64.b64decode(shot["data"])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out", type=Path, help="the PNG to write")
    parser.add_argument("--url", default=VIEWER_URL, help="the page (default: antnav view --web)")
    parser.add_argument("--wait", type=float, default=45.0, help="seconds to let it load")
    args = parser.parse_args()
    home = Path(tempfile.mkdtemp(prefix="antnav-chromium-"))
    env = dict(os.environ, HOME=str(home), XDG_CONFIG_HOME=str(home), XDG_CACHE_HOME=str(home))
    browser = subprocess.Popen(
        chromium_command(home / "profile"),
        env=env,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    try:
        title, png = asyncio.run(capture(page_socket(), args.url, args.wait))
    finally:
        browser.terminate()
        browser.wait(timeout=30)
        shutil.rmtree(home, ignore_errors=True)
    args.out.write_bytes(png)
    print(f"screenshot: {args.out} ({len(png)} bytes) of {args.url!r}, titled {title!r}")


if __name__ == "__main__":
    main()
