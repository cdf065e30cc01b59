"""Figures use the paper's visual key and draw exactly the saved events."""

from __future__ import annotations

import matplotlib.colors as mcolors
import numpy as np
from matplotlib.figure import Figure

from antnav.report import figures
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


def test_world_and_trajectory_in_the_papers_key(tmp_path, events, make_result):
    table = saved_events(tmp_path, events, make_result)
    ax = Figure().subplots()
    figures.draw_world(ax, WORLD)
    faces = [p.get_facecolor() for p in ax.patches]
    assert same_colour(faces[0], "tab:blue") and same_colour(faces[1], "gold")
    poses = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0]], dtype=float)
    figures.draw_trajectory(ax, poses, table)
    line = ax.lines[0]
    assert same_colour(line.get_color(), "black")
    np.testing.assert_array_equal(line.get_xdata(), [0, 1, 1])
    collisions, captures = ax.collections
    assert same_colour(collisions.get_edgecolor()[0], "green")
    assert same_colour(captures.get_edgecolor()[0], "red")
    np.testing.assert_array_equal(collisions.get_offsets(), [[0.1, -0.2], [3.0, 4.0]])
    np.testing.assert_array_equal(captures.get_offsets(), [[1 / 3, 2.0]])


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


def test_figure_files_are_pngs(tmp_path, events, make_result):
    table = saved_events(tmp_path, events, make_result)
    poses = np.zeros((11, 3))
    paths = [
        figures.trajectory_figure(tmp_path / "t.png", WORLD, poses, table, "a run"),
        figures.learning_figure(tmp_path / "l.png", table, 10),
        figures.suite_curves_figure(
            tmp_path / "c.png",
            {"system1": {"collision": np.ones((3, 4)), "capture": np.zeros((3, 4))}},
            np.arange(4),
        ),
    ]
    for path in paths:
        assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
