"""MUJOCO_GL settled before MuJoCo loads (antnav.world.gl_backend): only rendering needs it."""

from __future__ import annotations

import pytest

from antnav.world import gl_backend


@pytest.fixture
def fresh(monkeypatch):
    """The module's memory of refused values, reset for one test."""
    monkeypatch.setattr(gl_backend, "refused", None)
    monkeypatch.setattr(gl_backend, "no_display", None)
    monkeypatch.setattr(gl_backend, "conflict", None)
    return gl_backend


@pytest.mark.parametrize(
    ("given", "settled"),
    [
        (None, "egl"),
        ("egl", "egl"),
        ("osmesa", "osmesa"),
        (" EGL ", "egl"),  # MuJoCo reads it so; dm_control would refuse it
        ("glx", "disabled"),  # MuJoCo's alias of glfw, and there is no display
        ("disabled", "disabled"),
        ("bogus", "disabled"),
        ("", "disabled"),  # glfw, and there is no display
    ],
)
def test_settled_values_are_ones_mujoco_and_dm_control_import_with(fresh, given, settled):
    env = {} if given is None else {"MUJOCO_GL": given}
    env.pop("DISPLAY", None)
    fresh.settle(env)
    assert env["MUJOCO_GL"] == settled


def test_an_unknown_value_is_named_when_rendering_with_the_values_that_work(fresh):
    env = {"MUJOCO_GL": "bogus"}
    fresh.settle(env)
    problem = fresh.render_problem(env)
    assert "MUJOCO_GL='bogus'" in problem
    for works in ("egl", "osmesa", "glfw"):
        assert works in problem


def test_glfw_without_a_display_is_refused_naming_both(fresh):
    env = {"MUJOCO_GL": "glfw"}
    fresh.settle(env)
    problem = fresh.render_problem(env)
    assert "MUJOCO_GL='glfw'" in problem and "DISPLAY" in problem and "egl" in problem


def test_glfw_with_a_display_and_egl_may_render(fresh):
    env = {"MUJOCO_GL": "glx", "DISPLAY": ":0"}
    fresh.settle(env)  # glx: MuJoCo's alias, unknown to dm_control
    assert env["MUJOCO_GL"] == "glfw" and fresh.render_problem(env) is None
    env = {"MUJOCO_GL": "egl"}
    fresh.settle(env)
    assert fresh.render_problem(env) is None


def test_rendering_switched_off_says_so(fresh):
    env = {"MUJOCO_GL": "off"}
    fresh.settle(env)
    assert "MUJOCO_GL=off turns rendering off" in fresh.render_problem(env)


def test_a_pyopengl_platform_of_another_backend_is_named(fresh):
    env = {"MUJOCO_GL": "osmesa", "PYOPENGL_PLATFORM": "egl"}
    fresh.settle(env)  # dm_control would refuse to be imported
    assert env["MUJOCO_GL"] == "disabled"
    problem = fresh.render_problem(env)
    assert "MUJOCO_GL='osmesa'" in problem and "PYOPENGL_PLATFORM='egl'" in problem


def test_unset_follows_a_pyopengl_platform_of_osmesa(fresh):
    env = {"PYOPENGL_PLATFORM": "osmesa"}
    fresh.settle(env)
    assert env["MUJOCO_GL"] == "osmesa"
