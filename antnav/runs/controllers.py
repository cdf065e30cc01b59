"""Controllers by reference: resolving, importing, digesting and checking a factory (issue 34).

A reference is ``"package.module:function"`` (imported as a module) or
``"path/to/file.py:function"`` (a file; its folder goes on ``sys.path`` so its sibling
modules import). The contract a factory and its controller keep is in
:mod:`antnav.controllers`. A run's key holds the controller's source digest
(:func:`source_digest`): the SHA-256 of every module file importing the factory loaded
from outside the standard library, site-packages and antnav (antnav's own source is covered
by the antnav version in the key), so a changed controller never reuses a cached run.
"""

from __future__ import annotations

import hashlib
import importlib
import importlib.util
import site
import sys
import sysconfig
from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np

from antnav.controllers import StateError, read_state
from antnav.errors import AntnavError
from antnav.path_names import check_path_name
from antnav.runs.spec import BUILTIN_CONTROLLERS, SYSTEMS, ControllerRef, RunSpec
from antnav.toml_file import check_table
from antnav.world.vocabulary import COUNT_KEYS, COUNTS, OBSERVATION_KEYS

__all__ = [
    "ControllerError",
    "ControllerFailed",
    "controller_ref",
    "dry_step",
    "load_factory",
    "resolve_reference",
    "source_digest",
    "user_module_dirs",
]

#: Event kinds a controller may not report: the world's own.
_WORLD_KINDS = ("collision", "capture")


class ControllerError(AntnavError):
    """A controller that cannot be used: a bad reference, a factory that fails, a first
    step of the wrong shape (found before anything is written)."""


class ControllerFailed(RuntimeError):
    """A controller failed mid-run (an exception or a wrong shape): its batch fails."""


def resolve_reference(text: str, base: Path | str) -> str:
    """The reference ``text`` with a file path made absolute against ``base`` (the suite
    file's folder, or the working directory); ControllerError when malformed or missing."""
    if not isinstance(text, str) or text.count(":") < 1:
        raise ControllerError(
            f"controller reference {text!r}: expected 'package.module:function' or "
            "'path/to/file.py:function'"
        )
    module, function = text.rsplit(":", 1)
    if not module or not function.isidentifier():
        raise ControllerError(f"controller reference {text!r}: {function!r} is no function name")
    if not module.endswith(".py"):
        if not all(part.isidentifier() for part in module.split(".")):
            raise ControllerError(f"controller reference {text!r}: {module!r} is no module name")
        return text
    path = Path(module)
    if not path.is_absolute():
        path = Path(base) / path
    path = path.resolve()
    if not path.is_file():
        raise ControllerError(f"controller reference {text!r}: no file {path}")
    return f"{path}:{function}"


def _module_name(path: Path) -> str:
    # A name of the file's own (two files of one stem do not clash), stable per path.
    return f"_antnav_controller_{path.stem}_{hashlib.sha256(str(path).encode()).hexdigest()[:12]}"


_LOADED: dict[str, tuple[object, tuple[str, ...], str]] = {}
"""reference -> (factory, its user module files, their digest when loaded)."""


def load_factory(reference: str):
    """The factory function a (resolved) reference names; ControllerError naming the
    reference when its module does not import or has no such callable."""
    return _load(reference)[0]


def _load(reference: str):
    if reference in _LOADED:
        factory, files, digest = _LOADED[reference]
        if _files_digest(files) == digest:
            return _LOADED[reference]
        # Edited since it was imported (in this process): import it again, its user
        # siblings with it, so the code stepped is the code the digest names.
        for name, module in list(sys.modules.items()):
            if getattr(module, "__file__", None) in files:
                del sys.modules[name]
        del _LOADED[reference]
        factory, again, _ = _load(reference)
        files = tuple(sorted(set(files) | set(again)))
        _LOADED[reference] = (factory, files, _files_digest(files))
        return _LOADED[reference]
    module_text, function = reference.rsplit(":", 1)
    before = {name: id(module) for name, module in sys.modules.items()}
    try:
        if module_text.endswith(".py"):
            path = _here(Path(module_text))
            if str(path.parent) not in sys.path:
                sys.path.insert(0, str(path.parent))  # its sibling modules import
            _forget_shadows(path.parent)
            name = _module_name(path)
            spec = importlib.util.spec_from_file_location(name, path)
            module = importlib.util.module_from_spec(spec)
            sys.modules[name] = module
            try:
                spec.loader.exec_module(module)
            except BaseException:
                del sys.modules[name]
                raise
        else:
            module = importlib.import_module(module_text)
    except Exception as error:
        raise ControllerError(
            f"controller {reference!r}: its module does not import: {type(error).__name__}: {error}"
        ) from None
    factory = getattr(module, function, None)
    if not callable(factory):
        raise ControllerError(f"controller {reference!r}: module has no function {function!r}")
    files = {getattr(module, "__file__", None)}
    # every module this import executed (a new name, or a name imported again)
    fresh = [m for name, m in list(sys.modules.items()) if before.get(name) != id(m)]
    files |= {getattr(m, "__file__", None) for m in fresh}
    # The packages above the factory's module are loaded with it (their __init__ files).
    parts = module.__name__.split(".")
    files |= {
        getattr(sys.modules.get(".".join(parts[:i])), "__file__", None)
        for i in range(1, len(parts))
    }
    own = tuple(sorted(f for f in files if f and _is_user_file(f)))
    _LOADED[reference] = (factory, own, _files_digest(own))
    return _LOADED[reference]


def _forget_shadows(folder: Path) -> None:
    """Drop from sys.modules the user modules of another folder that a module of ``folder``
    shares a name with (two projects' ``helper.py`` in one process): the factory's own
    sibling is then imported, and so counted in its digest."""
    for name, module in list(sys.modules.items()):
        file = getattr(module, "__file__", None)
        top = name.split(".")[0]
        if not file or not ((folder / f"{top}.py").is_file() or (folder / top).is_dir()):
            continue
        if _is_user_file(file) and not Path(file).resolve().is_relative_to(folder.resolve()):
            del sys.modules[name]


def _here(path: Path) -> Path:
    """The controller file ``path`` on this machine: itself, or, on a Ray worker of another
    machine, its copy that the batch's ``runtime_env`` ``py_modules`` brought (its folder
    uploaded as a package of the folder's name, :func:`user_module_dirs`). The digest then
    says whether the copy is the planned source."""
    if path.is_file():
        return path
    try:
        found = importlib.util.find_spec(path.parent.name)
    except (ImportError, ValueError):
        found = None
    for folder in getattr(found, "submodule_search_locations", None) or ():
        if (Path(folder) / path.name).is_file():
            return Path(folder) / path.name
    raise FileNotFoundError(f"no file {path} here (nor a copy sent by Ray's py_modules)")


def user_module_dirs(specs: Sequence[RunSpec]) -> list[str]:
    """The folders a Ray cluster's workers need for the user controllers of ``specs`` (its
    ``runtime_env`` ``py_modules``): a file reference's folder (its siblings with it), a
    module reference's top-level package; none for antnav's own or installed controllers."""
    folders: set[str] = set()
    for spec in specs:
        ref = spec.controller
        if ref is None or not ref.digest:
            continue
        module = ref.reference.rsplit(":", 1)[0]
        if ref.is_path:
            folders.add(str(Path(module).parent))
            continue
        top = sys.modules.get(module.split(".")[0]) or importlib.import_module(module.split(".")[0])
        file = Path(getattr(top, "__file__", "") or "")
        # a package travels as its folder; a lone top-level module as its file
        folders.add(str(file.parent) if file.name == "__init__.py" else str(file))
    return sorted(folders)


def _library_roots() -> tuple[Path, ...]:
    paths = sysconfig.get_paths()
    roots = {paths[k] for k in ("stdlib", "platstdlib", "purelib", "platlib") if k in paths}
    roots |= set(site.getsitepackages()) | {site.getusersitepackages()}
    roots.add(str(Path(__file__).resolve().parents[1]))  # antnav: its version is in the key
    return tuple(Path(r).resolve() for r in roots if r)


def _is_user_file(file: str) -> bool:
    path = Path(file).resolve()
    return path.is_file() and not any(path.is_relative_to(root) for root in _library_roots())


def source_digest(reference: str) -> str:
    """SHA-256 (hex) over the user module files importing ``reference``'s factory loaded
    (their paths' names and contents, in sorted order); "" when there are none (a
    factory in antnav or an installed package, whose version names its source)."""
    return _files_digest(_load(reference)[1])


def _files_digest(files: Sequence[str]) -> str:
    if not files:
        return ""
    digest = hashlib.sha256()
    for file in files:
        digest.update(Path(file).name.encode() + b"\0")
        digest.update(Path(file).read_bytes())
        digest.update(b"\0")
    return digest.hexdigest()


def controller_ref(reference: str, params: dict | None = None) -> ControllerRef:
    """The controller slot of a RunSpec: a resolved reference, its params, its digest."""
    return ControllerRef(reference, dict(params or {}), source_digest(reference))


def builtin_ref(name: str, params: dict | None = None) -> ControllerRef:
    """A built-in controller (BUILTIN_CONTROLLERS) with ``params``."""
    return ControllerRef(BUILTIN_CONTROLLERS[name], dict(params or {}), "")


def check_digest(spec: RunSpec) -> None:
    """ControllerFailed unless the controller's source here is the one the run was
    planned with (a worker of another machine, or a file edited since)."""
    ref = spec.controller
    here = source_digest(ref.reference)
    if here != ref.digest:
        raise ControllerFailed(
            f"controller {spec.system!r} ({ref.reference}): its source here (digest "
            f"{here[:12] or 'none'}) differs from the one planned ({ref.digest[:12] or 'none'}); "
            "the runs were not stepped"
        )


def build(specs: Sequence[RunSpec]):
    """The controller of a lockstep batch of controller runs (one params set)."""
    ref = specs[0].controller
    seeds = [int(spec.seed) for spec in specs]
    for spec in specs:
        check_digest(spec)
    factory = load_factory(ref.reference)
    try:
        controller = factory(len(specs), seeds, **ref.params)
    except Exception as error:
        raise ControllerError(
            f"{batch_label(specs)}: the factory raised {type(error).__name__}: {error}"
        ) from None
    if not callable(getattr(controller, "step", None)):
        raise ControllerError(
            f"{batch_label(specs)}: the factory's object has no step(observation)"
        )
    return controller


def batch_label(specs: Sequence[RunSpec]) -> str:
    """'controller NAME (REFERENCE), runs with seeds [..]': how errors name a batch."""
    seeds = ", ".join(str(int(spec.seed)) for spec in specs)
    return f"controller {specs[0].system!r} ({specs[0].controller.reference}), seeds [{seeds}]"


def checked_delta(specs, delta, batch: int, n: int) -> np.ndarray:
    """``delta`` as a (batch,) float64 array; ControllerFailed naming the batch unless it
    has that shape (a NaN or inf row is the caller's: it fails that run only)."""
    try:
        out = np.asarray(delta, dtype=np.float64)
    except (TypeError, ValueError) as error:
        raise ControllerFailed(
            f"{batch_label(specs)}: step() at iteration {n} returned {type(delta).__name__}, "
            f"not numbers: {error}"
        ) from None
    if out.shape != (batch,):
        raise ControllerFailed(
            f"{batch_label(specs)}: step() at iteration {n} returned shape {out.shape}, "
            f"expected ({batch},): one δ in degrees per row"
        )
    return out


def checked_events(specs, controller, batch: int, n: int) -> dict[str, np.ndarray] | None:
    """The controller's ``events()`` of this step, checked, or None when it has none."""
    try:
        events = controller.events()
    except Exception as error:
        raise ControllerFailed(
            f"{batch_label(specs)}: events() raised at iteration {n}: "
            f"{type(error).__name__}: {error}"
        ) from None
    if events is None or (isinstance(events, Mapping) and not events):
        return None
    if not isinstance(events, Mapping):
        raise ControllerFailed(
            f"{batch_label(specs)}: events() at iteration {n} gave a {type(events).__name__}, "
            f"expected a mapping kind -> ({batch},) bool"
        )
    out = {}
    for kind, fired in events.items():
        if not (isinstance(kind, str) and kind.isidentifier()) or kind in _WORLD_KINDS:
            raise ControllerFailed(
                f"{batch_label(specs)}: events() at iteration {n}: kind {kind!r} must be an "
                f"identifier other than {', '.join(_WORLD_KINDS)}"
            )
        if kind in COUNTS:
            raise ControllerFailed(
                f"{batch_label(specs)}: events() kind {kind!r} is a count's name; one of "
                f"{', '.join(COUNT_KEYS)} names the event"
            )
        mask = np.asarray(fired, dtype=bool)
        if mask.shape != (batch,):
            raise ControllerFailed(
                f"{batch_label(specs)}: events()[{kind!r}] at iteration {n} has shape "
                f"{mask.shape}, expected ({batch},)"
            )
        out[kind] = mask
    return out


def dry_step(spec: RunSpec, seeds: Sequence[int]) -> None:
    """Build the controller for ``seeds`` and step it once on an empty observation
    (nothing seen, nothing touched): ControllerError naming the controller, the seeds
    and the problem when the reference does not import, the factory fails, or the step
    raises, returns the wrong shape or a NaN or inf. Run before anything is written."""
    specs = [
        RunSpec(
            spec.world,
            spec.system,
            spec.drive,
            int(seed),
            spec.start,
            spec.iterations,
            world_config=spec.world_config,
            world_params=spec.world_params,
            controller=spec.controller,
        )
        for seed in seeds
    ]
    try:
        controller = build(specs)
        observation = {}
        for key in OBSERVATION_KEYS:
            array = np.zeros((len(specs), 67))
            array.flags.writeable = False
            observation[key] = array
        try:
            delta = controller.step(observation)
        except Exception as error:
            raise ControllerError(
                f"{batch_label(specs)}: step() raised {type(error).__name__}: {error}"
            ) from None
        delta = checked_delta(specs, delta, len(specs), 0)
        if not np.isfinite(delta).all():
            raise ControllerError(
                f"{batch_label(specs)}: step() returned NaN or inf: {delta.tolist()}"
            )
        if hasattr(controller, "events"):
            checked_events(specs, controller, len(specs), 0)
        if hasattr(controller, "state"):
            state_channels(specs, controller, len(specs))
    except ControllerFailed as error:
        raise ControllerError(str(error)) from None


def state_channels(specs, controller, batch: int) -> tuple[np.ndarray, tuple[str, ...]]:
    """The controller's ``state()`` now, as (batch, k) float64 and its k channel names
    (:func:`antnav.controllers.read_state`); ControllerFailed naming the batch when state()
    raises or gives what the contract does not allow."""
    try:
        state = controller.state()
    except Exception as error:
        raise ControllerFailed(
            f"{batch_label(specs)}: state() raised {type(error).__name__}: {error}"
        ) from None
    try:
        return read_state(controller, state, batch)
    except StateError as error:
        raise ControllerFailed(f"{batch_label(specs)}: {error}") from None


# -- a suite file's [controllers] tables ------------------------------------------------

_CONTROLLER_KEYS = {"factory": str, "params": dict}


def suite_controllers(data: dict, path: Path, fail) -> dict[str, ControllerRef]:
    """``[controllers.NAME]`` tables (issue 34): each a factory reference (a file path
    resolved beside the suite file, a module, or a built-in's name) and its params, as
    the RunSpec controller slot (its source digest taken now)."""
    out = {}
    for name, table in data.get("controllers", {}).items():
        key = f"controllers.{name}"
        if not isinstance(table, dict):
            fail(key, f"expected a table (factory, params), got {table!r}")
        # the name is a folder of the suite's output (system/run_NNN): one path component
        check_path_name(
            lambda _k, problem, key=key: fail(key, problem), "name", name, "the controller's name"
        )
        if name in SYSTEMS:
            fail(key, f"{name!r} is a paper system (the Brain); name the controller otherwise")
        # a built-in's table may give its params only: its factory is its name's
        builtin = name in BUILTIN_CONTROLLERS
        check_table(
            table, _CONTROLLER_KEYS, fail, where=key, required=() if builtin else ("factory",)
        )
        given = table.get("factory", name)
        factory = BUILTIN_CONTROLLERS.get(given, given)
        try:
            reference = resolve_reference(factory, path.parent)
            out[name] = controller_ref(reference, table.get("params", {}))
        except ControllerError as error:
            fail(f"{key}.factory", str(error))
    return out


def dry_steps(fail, controllers: dict, world: str, drive: str, seeds, iterations) -> None:
    """Each controller built for the suite's first two seeds and stepped once on an empty
    observation (:func:`antnav.runs.controllers.dry_step`), before anything is written."""
    for name, ref in controllers.items():
        spec = RunSpec(world, name, drive, seeds[0], 0, iterations, controller=ref)
        try:
            dry_step(spec, seeds[:2])
        except ControllerError as error:
            fail(
                f"controllers.{name}" if name not in BUILTIN_CONTROLLERS else "systems", str(error)
            )
