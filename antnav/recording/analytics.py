"""Keeping rerun's usage analytics off, without writing anything to the user's home.

Measured on rerun-sdk 0.41.0: the Python SDK writing a file or streaming over gRPC
creates no analytics state at all (no ``~/.config/rerun``, no ``~/.local/share/rerun``).
The ``rerun`` viewer binary does: on first start it writes
``~/.config/rerun/analytics.json`` (``analytics_enabled: true``) and queues events in
``~/.local/share/rerun/analytics/``. ``rerun analytics disable`` would itself write that
config file. The viewer's analytics (re_analytics) stay off, and it writes neither
file, when the ``CI`` environment variable is set, so every viewer antnav starts gets it.
"""

from __future__ import annotations

import os
from collections.abc import Mapping

#: Environment that rerun 0.41's analytics reads to stay off (re_analytics: "on CI").
ANALYTICS_OFF = {"CI": "1"}


def analytics_off_env(base: Mapping[str, str] | None = None) -> dict[str, str]:
    """A copy of ``base`` (default: this process's environment) with rerun's analytics off."""
    env = dict(os.environ if base is None else base)
    env.update(ANALYTICS_OFF)
    return env
