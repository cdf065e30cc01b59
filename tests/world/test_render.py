"""The offscreen renderer: what a top view shows where, geometrically (MODEL R8, R9)."""

from __future__ import annotations

import numpy as np
import pytest

from antnav.world import load_world
from antnav.world.render import TOP_MARGIN, SceneCamera

SIZE = (200, 200)


@pytest.fixture(scope="module")
def camera():
    cam = SceneCamera(load_world("empty"), size=SIZE)
    yield cam
    cam.close()


def pixel_of(x_u, y_u, bounds=(-21.0, 21.0, -21.0, 21.0)):
    """Where a point of the empty world falls in the square top view: its bounds (42 u
    square) fill 1/TOP_MARGIN of the picture, +y up, +x right."""
    half = 0.5 * (bounds[1] - bounds[0]) * TOP_MARGIN
    col = SIZE[0] / 2 * (1 + x_u / half)
    row = SIZE[1] / 2 * (1 - y_u / half)
    return int(row), int(col)


def is_green(rgb):  # the robot's disc, rgba 0.15 0.6 0.2
    r, g, b = (int(v) for v in rgb)
    return g > r + 40 and g > b + 40


def is_yellow(rgb):  # a target, rgba 0.95 0.85 0.1
    r, g, b = (int(v) for v in rgb)
    return r > b + 80 and g > b + 80


def test_frame_is_the_top_view_beside_the_following_view(camera):
    frame = camera.frame(np.array([0.0, 0.0, 0.0]))
    assert frame.shape == (SIZE[1], 2 * SIZE[0], 3) and frame.dtype == np.uint8
    assert not np.array_equal(frame[:, : SIZE[0]], frame[:, SIZE[0] :])


def test_top_view_shows_the_robot_where_it_is(camera):
    top = camera.frame(np.array([5.0, -8.0, 1.0]))[:, : SIZE[0]]
    assert is_green(top[pixel_of(5.0, -8.0)])
    assert not is_green(top[pixel_of(-5.0, 8.0)])
    assert not is_green(top[pixel_of(0.0, 0.0)])


def test_a_consumed_target_is_out_of_the_picture(camera):
    target_0, target_1 = pixel_of(-10.0, 10.0), pixel_of(10.0, -10.0)  # MODEL R9
    both = camera.frame(np.array([0.0, 0.0, 0.0]), consumed=-1)[:, : SIZE[0]]
    assert is_yellow(both[target_0]) and is_yellow(both[target_1])
    one = camera.frame(np.array([0.0, 0.0, 0.0]), consumed=0)[:, : SIZE[0]]
    assert not is_yellow(one[target_0]) and is_yellow(one[target_1])


def test_the_following_view_turns_with_the_robot(camera):
    # The robot sits at the centre of the following view whatever its heading; what lies
    # around it changes with the heading.
    a = camera.frame(np.array([0.0, 0.0, 0.0]))[:, SIZE[0] :]
    b = camera.frame(np.array([0.0, 0.0, np.pi / 2]))[:, SIZE[0] :]
    centre = (SIZE[1] // 2, SIZE[0] // 2)
    assert is_green(a[centre]) and is_green(b[centre])
    assert not np.array_equal(a, b)


def test_bad_size_is_refused():
    with pytest.raises(ValueError, match="even"):
        SceneCamera(load_world("empty"), size=(101, 100))


def test_a_mujoco_gl_that_cannot_render_is_refused_naming_what_works(monkeypatch):
    from antnav.world import gl_backend

    monkeypatch.setattr(gl_backend, "refused", "bogus")  # MUJOCO_GL=bogus at import
    with pytest.raises(gl_backend.RenderError, match=r"MUJOCO_GL='bogus'.*egl.*osmesa.*glfw"):
        SceneCamera(load_world("empty"))
