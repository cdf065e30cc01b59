"""A world's drawing as plain data: what figures need of a world, saved once per suite (MODEL R9).

Plain JSON-ready data, no plotting library: a suite writes it to ``<world>/world.json`` so
figures can be redrawn from saved results without loading MuJoCo.
"""

from __future__ import annotations

import numpy as np


def world_drawing(world_spec) -> dict:
    """The JSON-ready drawing of an antnav.world.WorldSpec.

    Returns {"name", "params", "bounds": [xmin, xmax, ymin, ymax] u, "objects": [{"name",
    "cls", "footprint": [[x, y], ...] u}, ...]}: the world from above, drawn from the built
    world, as :func:`antnav.report.figures.draw_world` draws it; "params" is a family world's
    parameters (MODEL R25), None for a world file.
    """
    return {
        "name": world_spec.name,
        "params": None if world_spec.params is None else world_spec.params.to_dict(),
        "bounds": [float(b) for b in world_spec.bounds],
        "objects": [
            {
                "name": obj.name,
                "cls": obj.cls,
                "footprint": np.asarray(obj.footprint, dtype=float).tolist(),
            }
            for obj in world_spec.objects
        ],
    }
