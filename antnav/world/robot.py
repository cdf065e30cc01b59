"""The robot as a dm-control composer Entity, built from ``antnav/models/robot.xml`` (MODEL R2).

A disc of radius r = 1 u (0.1 m at the scale of MODEL R1) on two driven wheels and a rear
caster. The 67 sensor positions are bearings on the rim (antnav.world.sensors), not geoms.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path

from dm_control import composer, mjcf


def _models_dir() -> Path:
    """The package's MJCF models as a directory on disk (package data, ``antnav/models``).

    MuJoCo reads files by path, so the package must be installed as files (a wheel or an
    editable install), not imported from a zip archive.
    """
    models = resources.files("antnav") / "models"
    if not isinstance(models, Path):
        raise RuntimeError(
            f"antnav's models ({models}) are not files on disk; install antnav unzipped"
        )
    return models


MODELS_DIR = _models_dir()
"""The package's MJCF models: ``robot.xml`` and ``worlds/*.xml`` (package data)."""

ROBOT_XML = MODELS_DIR / "robot.xml"

CHASSIS_BODY = "chassis"
CHASSIS_GEOM = "disc"
"""The disc that touches objects and from whose centre the rays are cast (MODEL R2, R3)."""
SENSOR_SITE = "sensor_plane"
"""Site at the height of the sensor rays (MODEL R3)."""
WHEEL_JOINTS = ("left_wheel", "right_wheel")
WHEEL_ACTUATORS = ("left_wheel", "right_wheel")
ROBOT_GEOM_GROUP = 3
"""Geom group of every robot geom; the sensor rays mask it out (MODEL R3)."""


class Robot(composer.Entity):
    """The paper's wheeled robot (MODEL R2) as a composer Entity.

    Its MJCF is ``antnav/models/robot.xml``; once attached to a world its elements are prefixed
    ``robot/``. The attachment frame carries a free joint (``Arena.add_free_entity``).
    """

    def _build(self, xml_path: Path | str = ROBOT_XML, name: str = "robot") -> None:
        self._mjcf_root = mjcf.from_path(str(xml_path))
        self._mjcf_root.model = name

    @property
    def mjcf_model(self):
        return self._mjcf_root

    @property
    def chassis(self):
        """The chassis body element."""
        return self._mjcf_root.find("body", CHASSIS_BODY)

    @property
    def disc(self):
        """The chassis disc geom element (MODEL R2)."""
        return self._mjcf_root.find("geom", CHASSIS_GEOM)

    @property
    def radius_m(self) -> float:
        """r, the disc radius in metres (MODEL R2)."""
        return float(self.disc.size[0])

    @property
    def wheel_geoms(self) -> list:
        """Every robot geom other than the disc (wheels, caster): floor contacts only."""
        return [g for g in self._mjcf_root.find_all("geom") if g is not self.disc]
