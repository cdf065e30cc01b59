"""Suite files that extend another suite: tables merge, arrays replace, the name is the
file's own; the output folder holds the resolved suite, so a folder written from a whole
file resumes from the overlay that replaced it."""

from __future__ import annotations

import json
import textwrap
import tomllib
from pathlib import Path

import pytest

from antnav.runs.layout import SUITE_JSON, SUITE_TOML
from antnav.runs.overlay import merged, resolved_data
from antnav.runs.packaged_suites import suite_line
from antnav.runs.schedule import prepare_out_dir
from antnav.runs.suite import SuiteError, load_suite

ROOT = Path(__file__).resolve().parents[2]

BASE = """
name = "base"
description = "the base"
world = "empty"
systems = ["system1", "system2"]
runs = 4
iterations = 20
seed = 10
starts = [0, 1]

[overrides.system1]
eta_r = 0.5
beta_a = 0.6

[overrides.system2]
eta_r = 0.5

[world_config]
sensor_range = 8.0
"""


def write(folder: Path, name: str, text: str) -> Path:
    path = folder / name
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(textwrap.dedent(text))
    return path


def test_merged_merges_tables_at_every_depth_and_replaces_the_rest():
    base = {"a": 1, "t": {"x": 1, "u": {"p": 1, "q": 2}}, "l": [1, 2, 3]}
    over = {"t": {"u": {"q": 20}, "y": 2}, "l": [9], "b": "new"}
    assert merged(base, over) == {
        "a": 1,
        "t": {"x": 1, "y": 2, "u": {"p": 1, "q": 20}},
        "l": [9],
        "b": "new",
    }
    assert base["t"]["u"] == {"p": 1, "q": 2}  # the base is not changed


def test_an_overlay_takes_the_base_with_its_own_keys_over_it(tmp_path):
    write(tmp_path, "base.toml", BASE)
    path = write(
        tmp_path,
        "over.toml",
        """
        extends = "base.toml"
        seed = 100
        starts = [2]
        [overrides.system1]
        eta_r = 0.9
        """,
    )
    suite = load_suite(path)
    assert suite.name == "over"  # not the base's name: a name is never inherited
    # nor its description, which said what the base runs
    assert suite.description == "Extends 'base.toml', setting overrides, seed, starts."
    assert suite.seeds == (100, 101, 102, 103)
    assert suite.starts == (2,)  # an array replaces the base's, never appended to it
    assert suite.overrides == {
        "system1": {"eta_r": 0.9, "beta_a": 0.6},  # merged key by key
        "system2": {"eta_r": 0.5},
    }
    assert suite.world_config == {"sensor_range": 8.0}


def test_a_chain_of_overlays_and_a_shipped_name(tmp_path):
    write(tmp_path, "a.toml", 'extends = "table1"\nruns = 2\niterations = 30\n')
    path = write(tmp_path, "sub/b.toml", 'extends = "../a.toml"\nname = "b"\ndrive = "dynamic"\n')
    suite = load_suite(path)
    table1 = tomllib.loads((ROOT / "tasks" / "table1.toml").read_text())
    assert (suite.name, suite.runs, suite.iterations, suite.drive) == ("b", 2, 30, "dynamic")
    assert suite.systems == tuple(table1["systems"]) and suite.worlds == ("empty",)
    assert suite.reference["empty"]["system1"]["collisions"] == 72  # table1's reference


def test_a_base_world_file_is_found_beside_the_base(tmp_path):
    world = (ROOT / "antnav" / "models" / "worlds").glob("*.xml")
    xml = next(iter(sorted(world)))
    (tmp_path / "base").mkdir()
    (tmp_path / "base" / "arena.xml").write_text(xml.read_text())
    write(tmp_path, "base/base.toml", 'world = "arena.xml"\n' + BASE.replace('world = "empty"', ""))
    data = resolved_data(write(tmp_path, "over.toml", 'extends = "base/base.toml"\n'), SuiteError)
    assert data["world"] == str((tmp_path / "base" / "arena.xml").resolve())


@pytest.mark.parametrize(
    ("files", "problem"),
    [
        ({"over.toml": 'extends = "nowhere.toml"\n'}, "no such file 'nowhere.toml'"),
        ({"over.toml": 'extends = "no_such_suite"\n'}, "no shipped suite 'no_such_suite'"),
        ({"over.toml": "extends = 3\n"}, "expected a suite name or a .toml path, got 3"),
        (
            {"over.toml": 'extends = "a.toml"\n', "a.toml": 'extends = "over.toml"\n'},
            "in a circle: over.toml -> a.toml -> over.toml",
        ),
    ],
)
def test_a_base_that_cannot_be_found_is_named(tmp_path, files, problem):
    for name, text in files.items():
        write(tmp_path, name, text)
    with pytest.raises(SuiteError) as error:
        load_suite(tmp_path / "over.toml")
    assert error.value.key == "extends" and problem in error.value.problem
    assert str(tmp_path / "over.toml") in str(error.value)


def test_the_folder_holds_the_resolved_suite_and_resumes_from_the_overlay(tmp_path):
    """A folder written from a whole file before overlays: the overlay standing for it
    resumes it, and suite.toml is then the resolved suite (no extends)."""
    write(tmp_path, "base.toml", BASE)
    whole_text = BASE.replace("seed = 10", "seed = 100").replace('name = "base"', 'name = "over"')
    whole = write(tmp_path, "whole/over.toml", whole_text)
    # a description is the file's own: the overlay standing for the whole file gives it
    overlay = write(
        tmp_path, "over.toml", 'extends = "base.toml"\nseed = 100\ndescription = "the base"\n'
    )
    out = tmp_path / "out"
    prepare_out_dir(load_suite(whole, check_worlds=False), out, resume=False)
    before = json.loads((out / SUITE_JSON).read_text())
    prepare_out_dir(load_suite(overlay, check_worlds=False), out, resume=True)  # no error
    after = json.loads((out / SUITE_JSON).read_text())
    assert {k: v for k, v in after.items() if k != "source"} == {
        k: v for k, v in before.items() if k != "source"
    }
    written = (out / SUITE_TOML).read_text()
    assert "extends" not in tomllib.loads(written)
    assert load_suite(write(tmp_path, "again/over.toml", written)).to_dict()["seeds"] == [
        100,
        101,
        102,
        103,
    ]


def test_the_listing_shows_an_overlays_resolved_size():
    line = suite_line("table1_dynamic", ROOT / "tasks" / "table1_dynamic.toml")
    assert "empty" in line and "S1,2" in line and "30 x 150000" in line


def test_every_shipped_overlay_finds_its_base_among_the_shipped_files(tmp_path, monkeypatch):
    """A wheel carries only tasks/*.toml and tasks/physics/*.toml (setup.py): each shipped
    suite resolves there to what it resolves to in the checkout."""
    from antnav.runs import overlay
    from antnav.runs.packaged_suites import SUITE_GLOBS

    wheel = tmp_path / "suites"
    for pattern in SUITE_GLOBS:
        for source in sorted((ROOT / "tasks").glob(pattern)):
            target = wheel / source.relative_to(ROOT / "tasks")
            target.parent.mkdir(parents=True, exist_ok=True)
            target.write_bytes(source.read_bytes())
    monkeypatch.setattr(overlay, "suites_folder", lambda: wheel)
    shipped = sorted(p.relative_to(wheel) for p in wheel.rglob("*.toml"))
    assert any(tomllib.loads((wheel / p).read_text()).get("extends") for p in shipped)
    for relative in shipped:
        copied = resolved_data(wheel / relative, SuiteError)
        assert copied == resolved_data(ROOT / "tasks" / relative, SuiteError), relative


@pytest.mark.parametrize(("key", "value"), [("world", "[1, 2]"), ("systems", "[1]")])
def test_the_listing_names_a_list_of_non_strings(tmp_path, key, value):
    """``world = [1, 2]`` in a shipped suite: its line says which key is wrong (before: a
    TypeError in str.join ended ``antnav suite --list``)."""
    path = tmp_path / "odd.toml"
    lines = [line for line in BASE.splitlines() if not line.startswith(f"{key} =")]
    path.write_text(f"{key} = {value}\n" + "\n".join(lines) + "\n")
    line = suite_line("odd", path)
    assert line.startswith("odd: unreadable (") and f"{key}: " in line and "string" in line
