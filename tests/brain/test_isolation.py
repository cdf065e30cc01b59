"""The brain is numpy only: importing it loads neither MuJoCo nor dm_control."""

from __future__ import annotations

import json
import subprocess
import sys


def test_importing_the_brain_loads_no_physics():
    code = (
        "import json, sys, antnav.brain, antnav; antnav.make_brain('system2').step("
        "{k: [0.0] * 67 for k in antnav.brain.OBSERVATION_KEYS});"
        "print(json.dumps(sorted(m for m in sys.modules if m.split('.')[0] in "
        "('mujoco', 'dm_control', 'antnav'))))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    modules = json.loads(out.stdout)
    assert "antnav.brain" in modules
    assert not [m for m in modules if m.startswith(("mujoco", "dm_control", "antnav.world"))]
