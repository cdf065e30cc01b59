"""Figures use the paper's visual key and draw exactly the saved events."""

from __future__ import annotations

import matplotlib.colors as mcolors
import numpy as np
from matplotlib.figure import Figure

from antnav.report import figures
from antnav.report.trajectory_figure import trajectory_figure
from antnav.runs.results import read_events, write_run

WORLD = {
    "name": "box",
    "bounds": [-5.0, 5.0, -5.0, 5.0],
    "objects": [
        {"name": "wall", "cls": "repulsive", "footprint": [[-5, 4], [5, 4], [5, 5], [-5, 5]]},
        {"name": "target", "cls": "attractive", "footprint": [[1, 1], [2, 1], [2, 2], [1, 2]]},
    ],
}


def saved_events(tmp_path, events, make_result):
    write_run(tmp_path, make_result(events))
    return read_events(tmp_path / "events.csv")


def same_colour(a, b) -> bool:
    return np.allclose(mcolors.to_rgba(a), mcolors.to_rgba(b))


def test_world_in_the_papers_key():
    ax = Figure().subplots()
    figures.draw_world(ax, WORLD)
    faces = [p.get_facecolor() for p in ax.patches]
    assert same_colour(faces[0], "tab:blue") and same_colour(faces[1], "gold")


def test_learning_evolution_counts_and_monotony_lines(tmp_path, events, make_result):
    table = saved_events(tmp_path, events, make_result)
    ax = Figure().subplots()
    figures.draw_learning(ax, table, iterations=10)
    curves = {line.get_label().split(" ")[0]: line for line in ax.lines if len(line.get_xdata())}
    # collisions at iterations 2 and 9; a capture at 4; a monotony event at 7
    collisions = [0, 0, 1, 1, 1, 1, 1, 1, 1, 2, 2]
    captures = [0, 0, 0, 0, 1, 1, 1, 1, 1, 1, 1]
    np.testing.assert_array_equal(curves["collisions"].get_ydata(), collisions)
    np.testing.assert_array_equal(curves["captures"].get_ydata(), captures)
    assert same_colour(curves["collisions"].get_color(), "tab:blue")
    assert same_colour(curves["captures"].get_color(), "gold")
    vertical = [
        line
        for line in ax.lines
        if len(line.get_xdata()) == 2 and line.get_xdata()[0] == line.get_xdata()[1]
    ]
    assert [line.get_xdata()[0] for line in vertical] == [7]


def test_a_controllers_key_names_monotony_events_only_when_it_has_some(tmp_path):
    from antnav.runs.results import EventTable

    def key(table, brain):
        ax = Figure().subplots()
        figures.draw_learning(ax, table, iterations=10, brain=brain)
        return [text.get_text() for text in ax.get_legend().get_texts()]

    def table(kinds):
        n = len(kinds)
        return EventTable(
            np.arange(n), np.array(kinds), np.zeros(n), np.zeros(n), np.array([""] * n)
        )

    quiet = table(["collision"])
    assert key(quiet, brain=True) == ["monotony events (0)", "collisions (1)", "captures (0)"]
    assert key(quiet, brain=False) == ["collisions (1)", "captures (0)"]
    assert key(table(["monotony"]), brain=False)[0] == "monotony events (1)"


def test_figure_files_are_pngs(tmp_path, events, make_result):
    table = saved_events(tmp_path, events, make_result)
    poses = np.zeros((11, 3))
    paths = [
        trajectory_figure(tmp_path / "t.png", WORLD, poses, table, "a run"),
        figures.learning_figure(tmp_path / "l.png", table, 10),
        figures.suite_curves_figure(
            tmp_path / "c.png",
            {"system1": {"collision": np.ones((3, 4)), "capture": np.zeros((3, 4))}},
            np.arange(4),
        ),
    ]
    for path in paths:
        assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_mean_curves_tell_every_system_apart_by_colour_and_dash_and_define_the_band():
    # three systems, one of them a name the paper never used
    systems = ["system1", "system2", "my_controller"]
    grid = np.arange(5)
    runs = np.array([[0, 1, 2, 3, 4], [0, 1, 1, 2, 2], [0, 0, 1, 1, 3]])
    curves = {s: {"collision": runs + k, "capture": runs * k} for k, s in enumerate(systems)}
    fig = figures.draw_suite_curves(curves, grid, "a suite")
    axes = fig.axes
    assert len(axes) == 2
    for ax in axes:
        lines = [line for line in ax.lines if line.get_label() in
                 {f"{s} (mean of 3 runs)" for s in systems}]  # fmt: skip
        assert [line.get_label().split(" ")[0] for line in lines] == systems
        colours = {mcolors.to_hex(line.get_color()) for line in lines}
        dashes = {line.get_linestyle() for line in lines}
        assert len(colours) == 3 and len(dashes) == 3
        labels = [t.get_text() for t in ax.get_legend().get_texts()]
        assert any("95%" in t and "bootstrap" in t for t in labels)  # the band, defined
        # each system's band is shaded in the system's own colour
        bands = [c for c in ax.collections if len(c.get_paths())]
        assert {mcolors.to_hex(b.get_facecolor()[0][:3]) for b in bands} == colours
    # the paper's systems keep their style whatever else is drawn beside them
    assert (
        figures.system_styles(["my_controller", "system2"])["system2"]
        == (figures.system_styles(["system2"])["system2"])
    )
