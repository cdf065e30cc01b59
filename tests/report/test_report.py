"""Levelling-off statistics of the report, by hand (MODEL §10)."""

from __future__ import annotations

import math

import pytest

from antnav.report.compute import compute_suite
from antnav.report.levelling import levelling_off, levelling_row, markdown_levelling
from antnav.report.render import report_many, seeds_text, suite_report
from antnav.runs.collect import ReportError, collect_suite
from antnav.runs.results import read_events, write_run
from tests.synthetic import events_at, line_poses, suite_json, table_suite, write_suite


def saved(tmp_path, make_result, events, name):
    write_run(tmp_path / name, make_result(events, iterations=9))
    return read_events(tmp_path / name / "events.csv")


def test_collisions_in_the_last_third_and_after_the_last_monotony(
    tmp_path, make_result, fake_event
):
    E = fake_event
    events = [
        E(2, "collision", 0, 0, "w"),
        E(3, "monotony", 0, 0, ""),
        E(4, "monotony", 0, 0, ""),
        E(5, "collision", 0, 0, "w"),
        E(6, "collision", 0, 0, "w"),
        E(7, "capture", 0, 0, "t"),
        E(8, "collision", 0, 0, "w"),
    ]
    # N = 9: the last third is iterations 6, 7, 8; the last monotony event is at 4
    assert levelling_off(saved(tmp_path, make_result, events, "a"), 9) == {
        "collisions_last_third": 2.0,
        "collisions_after_last_monotony": 3.0,
    }
    quiet = levelling_off(saved(tmp_path, make_result, events[:1], "b"), 9)
    assert quiet["collisions_last_third"] == 0.0
    assert math.isnan(quiet["collisions_after_last_monotony"])


def test_runs_without_a_monotony_event_are_left_out(tmp_path, make_result, fake_event):
    E = fake_event
    with_one = [E(1, "monotony", 0, 0, ""), E(7, "collision", 0, 0, "w")]
    without = [E(7, "collision", 0, 0, "w"), E(8, "collision", 0, 0, "w")]
    tables = {
        0: saved(tmp_path, make_result, with_one, "a"),
        1: saved(tmp_path, make_result, without, "b"),
    }
    row = levelling_row("empty", "system1", 2, tables, 9)
    assert row.stats["collisions_last_third"].mean == 1.5  # (1 + 2) / 2
    after = row.stats["collisions_after_last_monotony"]
    assert after.n == 1 and after.mean == 1.0
    assert "| system1 | 1.5 ± 0.7 [" in markdown_levelling([row])
    assert "(1) |" in markdown_levelling([row])


# collect / compute / render and several suites ---------------------------------------------


def test_seeds_text():
    assert seeds_text([5, 3, 9]) == "seeds [5, 3, 9] (run i: the i-th)"
    assert seeds_text([5, 6, 7]) == "seeds 5…7 (run i: seed 5 + i)"
    assert seeds_text([4]) == "seed 4"


def test_explicit_seeds_are_reported_as_listed(tmp_path):
    suite = suite_json("listed", "empty", ("system1",), 3, 50, seeds=[5, 3, 9])
    runs = {("system1", i): (events_at(collisions=[i + 1]), line_poses(50)) for i in range(3)}
    folder = write_suite(tmp_path / "listed", suite, runs)
    files = suite_report(folder)
    text = files.markdown.read_text()
    assert "seeds [5, 3, 9] (run i: the i-th)" in text and "seed 5 + i" not in text
    assert (folder / "figures" / "empty_system1_run000_trajectory.png").is_file()


def test_the_comparisons_pair_runs_by_seed(tmp_path):
    folder = table_suite(tmp_path / "p", "p", "empty", [1, 2, 3, 4, 5, 6], [2, 4, 6, 8, 10, 12])
    data = collect_suite(folder)
    # reverse System 2's list: pairing by position would pair seed 1 with seed 6
    data.runs[("empty", "system2")].reverse()
    (world,) = compute_suite(data)
    collisions = next(c for c in world.comparisons if c.metric == "collisions")
    assert collisions.result.ratio == pytest.approx(0.5)
    assert collisions.result.wilcoxon_p == pytest.approx(2 / 2**6)  # all 6 pairs: 1 < 2


@pytest.mark.slow  # over 5 CPU-s (measured 2026-12-24)
def test_report_many_writes_claims_in_the_first_suite_or_out(tmp_path):
    a = table_suite(tmp_path / "a", "a", "empty", [3, 4, 5], [6, 8, 10])
    b = table_suite(tmp_path / "b", "b", "risky", [3, 4, 5], [6, 8, 10])
    results = report_many([a, b])
    assert results[0].claims == [a / "claims.md", a / "claims.csv"] and not results[1].claims
    assert (b / "report.md").is_file() and not (b / "claims.md").exists()
    text = (a / "claims.md").read_text()
    assert "| C3 | a / empty |" in text and "| C4 | b / risky |" in text
    out = tmp_path / "out"
    before = sorted(p.name for p in a.rglob("*"))
    (a / "claims.md").unlink()
    results = report_many([a, b], out=out)
    assert (out / "claims.md").is_file() and (out / "a" / "report.md").is_file()
    assert (out / "b" / "figures" / "risky_mean_curves.png").is_file()
    assert not (a / "claims.md").exists()  # nothing written into the directories
    assert sorted(p.name for p in a.rglob("*")) == [n for n in before if n != "claims.md"]


@pytest.mark.slow  # 2.9 CPU-s: two reports of a suite, bench/bench_tests.py
def test_a_report_with_out_leaves_the_folders_it_reads_as_they_were(tmp_path):
    a = table_suite(tmp_path / "a", "a", "empty", [3, 4, 5], [6, 8, 10])

    def files():
        return {p.relative_to(a): p.read_bytes() for p in sorted(a.rglob("*")) if p.is_file()}

    before = files()
    report_many([a], out=tmp_path / "out")  # reads how every run ends (orbits, C2, ...)
    assert files() == before  # not even the endings cache (endings.json) was written
    report_many([a])  # into the folder itself: the cache is kept beside each run
    assert {p.name for p in a.rglob("endings.json")} and len(list(a.rglob("endings.json"))) == 6


def test_report_many_refuses_before_writing(tmp_path):
    a = table_suite(tmp_path / "a", "a", "empty", [3, 4, 5], [6, 8, 10])
    with pytest.raises(ReportError, match="example run 99 is not a run of suite 'a'"):
        report_many([a], example_run=99)
    with pytest.raises(ReportError, match="same name 'a'"):
        report_many([a, a], out=tmp_path / "out")
    (tmp_path / "file").write_text("")
    with pytest.raises(ReportError, match="not a directory"):
        report_many([a], out=tmp_path / "file")
    with pytest.raises(ReportError, match=r"nor summary\.json"):
        report_many([a, tmp_path / "nothing"])
    study = tmp_path / "study"  # a calibration study's folder: its state is not a report's
    study.mkdir()
    (study / "study.json").write_text("{}")
    with pytest.raises(
        ReportError, match=r"--out .*study: holds study\.json, a calibration study "
    ):
        report_many([a], out=study)
    assert sorted(p.name for p in study.iterdir()) == ["study.json"]
    assert not (a / "report.md").exists() and not (a / "claims.md").exists()
    assert not (tmp_path / "out").exists()


@pytest.mark.slow
def test_skipped_runs_are_listed_in_the_reports(tmp_path):
    a = table_suite(tmp_path / "a", "a", "empty", [3, 4, 5], [6, 8, 10])
    events = a / "empty" / "system2" / "run_001" / "events.csv"
    events.write_text(events.read_text().replace("capture", "warp", 1))
    (files,) = report_many([a])
    assert [s.relpath for s in files.skipped] == ["empty/system2/run_001"]
    report_text = (a / "report.md").read_text()
    assert "Skipped runs (1)" in report_text and str(events) in report_text
    assert "1 skipped" in (a / "claims.md").read_text()
    assert "Example run 0" not in report_text  # run 0 is usable
    files = report_many([a], example_run=1)[0]
    assert "Example run 1 of system2: no usable results" in (a / "report.md").read_text()


def test_a_corrupt_run_directory_is_an_error_naming_the_file(tmp_path, make_result, events):
    from antnav.report.render import report

    run = tmp_path / "run"
    write_run(run, make_result(events))
    (run / "world.json").write_text('{"name": "empty", "bounds": [-5, 5, -5, 5], "objects": []}')
    (run / "trajectory.npz").write_bytes(b"PK\x03\x04 cut")
    with pytest.raises(ReportError, match=r"trajectory\.npz: cannot read the poses"):
        report(run)
    assert not (run / "trajectory.png").exists()


def test_report_on_a_suite_run_folder_finds_its_world_two_levels_up(tmp_path, capsys):
    from antnav.cli import main

    suite = tmp_path / "s.toml"
    suite.write_text('world = "empty"\nsystems = ["system1"]\nruns = 1\niterations = 20\n')
    out = tmp_path / "suite"
    assert main(["suite", str(suite), "--out", str(out), "--workers", "1", "--no-report"]) == 0
    run_dir = out / "empty" / "system1" / "run_000"
    assert main(["report", str(run_dir)]) == 0
    assert (run_dir / "trajectory.png").is_file() and (run_dir / "learning.png").is_file()
    (out / "empty" / "world.json").unlink()  # no drawing anywhere: say what to pass
    capsys.readouterr()
    assert main(["report", str(run_dir)]) == 2
    err = capsys.readouterr().err
    assert f"{run_dir}: no world.json here nor two levels up; or pass the suite's folder" in err


@pytest.mark.slow
def test_the_old_runs_report_name_is_a_deprecated_alias():
    # In a fresh interpreter: the warning machinery of this one is shared by every test.
    import subprocess
    import sys

    code = (
        "import warnings; warnings.simplefilter('always');"
        "import antnav.runs, antnav.report;"
        "print(antnav.runs.report is antnav.report.report)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "True"
    assert "DeprecationWarning: antnav.runs.report is deprecated" in out.stderr


@pytest.mark.slow
def test_the_report_sums_the_sessions_cpu_time_and_names_cut_off_ones(tmp_path):
    from antnav.runs.sessions import append_session

    folder = table_suite(tmp_path / "s", "s", "empty", [3, 4, 5], [6, 8, 10])
    line = {"backend": "local", "workers": 2, "wall_seconds": 100.0, "robot_iterations": 900}
    # killed after two batches of 60 s each: its live workers' time is not in cpu_seconds
    append_session(folder, {**line, "session": "a", "stopped_by": "running",
                             "cpu_seconds": 2.0, "worker_seconds": 120.0})  # fmt: skip
    append_session(folder, {**line, "session": "b", "stopped_by": "done",
                             "cpu_seconds": 180.0, "worker_seconds": 170.0})  # fmt: skip
    text = suite_report(folder).markdown.read_text()
    assert "Wall time: 200.0 s over 2 session(s)" in text
    assert "CPU time: 300.0 s (0.083 CPU-hours" in text  # 120 + 180
    assert "1 session(s) cut off by a kill" in text


def test_report_on_one_hand_written_run_lacking_summary_keys_names_them(
    tmp_path, make_result, capsys
):
    import json

    from antnav.cli import main

    run = tmp_path / "run"
    write_run(run, make_result(events_at()))
    (run / "world.json").write_text('{"name": "empty", "bounds": [-5, 5, -5, 5], "objects": []}')
    summary = json.loads((run / "summary.json").read_text())
    del summary["system"]
    (run / "summary.json").write_text(json.dumps(summary))
    capsys.readouterr()
    assert main(["report", str(run)]) == 2
    err = capsys.readouterr().err
    assert f"{run}: not a finished run: {run / 'summary.json'}: missing keys system" in err
    assert not (run / "trajectory.png").exists()


@pytest.mark.slow
def test_a_bad_sessions_file_is_named_by_the_report(tmp_path, capsys):
    """Not UTF-8: the report is written, the line named as skipped; a folder in its place:
    exit 2 naming it (before: UnicodeDecodeError and IsADirectoryError tracebacks)."""
    from antnav.cli import main

    folder = table_suite(tmp_path / "s", "s", "empty", [3, 4, 5], [6, 8, 10])
    (folder / "sessions.jsonl").write_bytes(b"\xff\n")
    assert main(["report", str(folder)]) == 0
    assert "sessions.jsonl: line(s) 1 are not UTF-8 text, skipped" in capsys.readouterr().err
    (folder / "sessions.jsonl").unlink()
    (folder / "sessions.jsonl").mkdir()
    assert main(["report", str(folder)]) == 2
    assert "s/sessions.jsonl: is not a file (a folder?)" in capsys.readouterr().err
