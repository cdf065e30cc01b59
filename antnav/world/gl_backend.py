"""MuJoCo's OpenGL backend (``MUJOCO_GL``), settled before MuJoCo or dm_control is imported.

Both refuse to be imported at all when ``MUJOCO_GL`` holds a value they do not know (a
``RuntimeError`` at import), and dm_control knows fewer spellings than MuJoCo (no ``glx``,
no capitals). Only rendering needs the variable, so :func:`settle` makes every other
command independent of it: an unknown value is remembered and replaced by ``disabled`` (no
renderer), and :func:`render_problem` names it, with the values that work, when something
asks to render (``--video``, a Gymnasium ``render()``).
"""

from __future__ import annotations

import os
import sys

from antnav.errors import AntnavError

VARIABLE = "MUJOCO_GL"
#: The backends that render on Linux: egl headless (the default), osmesa headless (where
#: libOSMesa is installed), glfw with a display.
RENDERERS = ("egl", "osmesa", "glfw")
#: Values that turn rendering off (MuJoCo's and dm_control's spelling).
NO_RENDERING = ("off", "disable", "disabled", "false", "0")
#: Values dm_control (the stricter of the two) accepts, exactly as spelt.
_ACCEPTED = (*RENDERERS, "on", "enable", "enabled", "true", "1", "", *NO_RENDERING)
#: Spellings MuJoCo accepts that dm_control does not, and what they mean.
_ALIASES = {"glx": "glfw"}

#: Values that select glfw, a window system.
_WINDOWED = ("glfw", "on", "enable", "enabled", "true", "1", "")
#: Spellings MuJoCo accepts that dm_control does not, and what they mean.
_ALIASES = {"glx": "glfw"}

#: The value the user gave that no backend knows (None when there was none).
refused: str | None = None
#: The glfw value the user gave where there is no display (None otherwise).
no_display: str | None = None
#: (MUJOCO_GL, PYOPENGL_PLATFORM) when they name different headless platforms (dm_control
#: then refuses to be imported); None otherwise.
conflict: tuple[str, str] | None = None

_WORKS = (
    "MUJOCO_GL=egl (headless, the default), osmesa (headless, needs libOSMesa) or glfw "
    "(needs a display)"
)


def settle(environ=None) -> None:
    """Make ``MUJOCO_GL`` a value MuJoCo and dm_control both import with.

    Unset: ``egl`` (no display on the project's machines). A known value in another case
    or with spaces (``EGL``) or an alias (``glx``): its plain spelling. Anything else: kept
    in :data:`refused` and replaced by ``disabled``, so that importing MuJoCo works and only
    rendering is refused (:func:`render_problem`). A glfw value with no display is kept in
    :data:`no_display` and replaced the same way: importing MuJoCo would load glfw, which
    warns on stderr that there is no display, for commands that never render.
    """
    global refused, no_display, conflict
    env = os.environ if environ is None else environ
    value = env.get(VARIABLE)
    if value is None:
        # egl, unless PyOpenGL was told osmesa (dm_control refuses the mismatch at import).
        env[VARIABLE] = "osmesa" if env.get("PYOPENGL_PLATFORM") == "osmesa" else "egl"
        return
    plain = (
        value if value in _ACCEPTED else _ALIASES.get(value.strip().lower(), value.strip().lower())
    )
    if plain not in _ACCEPTED:
        refused = value
        env[VARIABLE] = "disabled"
    elif plain in _WINDOWED and not _has_display(env):
        no_display = value
        env[VARIABLE] = "disabled"
    elif plain in ("egl", "osmesa") and env.get("PYOPENGL_PLATFORM", plain) != plain:
        conflict = (value, env["PYOPENGL_PLATFORM"])
        env[VARIABLE] = "disabled"
    else:
        env[VARIABLE] = plain


def _has_display(env) -> bool:
    if sys.platform in ("darwin", "win32"):
        return True
    return bool(env.get("DISPLAY") or env.get("WAYLAND_DISPLAY"))


def render_problem(environ=None) -> str | None:
    """Why MuJoCo cannot render here with this ``MUJOCO_GL`` (one line naming the value and
    the values that work), or None when it may (the backend's libraries are tried later)."""
    env = os.environ if environ is None else environ
    if refused is not None:
        return (
            f"{VARIABLE}={refused!r} is not an OpenGL backend MuJoCo knows; rendering needs "
            f"{_WORKS}"
        )
    if conflict is not None:
        return (
            f"{VARIABLE}={conflict[0]!r} and PYOPENGL_PLATFORM={conflict[1]!r} name different "
            f"platforms; unset PYOPENGL_PLATFORM (or set it to {conflict[0].strip().lower()!r})"
        )
    value = env.get(VARIABLE, "egl").strip().lower()
    if no_display is not None or (value in _WINDOWED and not _has_display(env)):
        shown = value if no_display is None else no_display
        return (
            f"{VARIABLE}={shown!r} renders through a window system (glfw), and there is no display "
            "here (neither DISPLAY nor WAYLAND_DISPLAY is set); use MUJOCO_GL=egl or osmesa"
        )
    if value in NO_RENDERING:
        return f"{VARIABLE}={value} turns rendering off; rendering needs {_WORKS}"
    return None


class RenderError(AntnavError, RuntimeError):
    """MuJoCo cannot render here; the message names ``MUJOCO_GL`` and the values that work."""
