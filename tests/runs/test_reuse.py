"""A suite takes from another suite's folder exactly the runs it would compute itself, and
those runs are the bytes it would have computed (same seed, same result)."""

from __future__ import annotations

import pytest

import antnav.runs.reuse
from antnav.brain import preset
from antnav.cli import main
from antnav.runs import load_suite, run_suite
from antnav.runs.results import is_done, read_summary
from antnav.runs.reuse import ReuseError
from tests.runs.test_schedule import run_files

SUITE = """
name = "{name}"
world = "empty"
systems = ["system1", "system2"]
runs = 3
iterations = 500
seed = {seed}
batch_size = 3
{record}
[overrides.system1]
lambda0 = 100.0
{system1}
[overrides.system2]
lambda0 = {lambda2}
"""


def suite_file(tmp_path, name, seed=11, lambda2=100.0, system1="", record=""):
    path = tmp_path / f"{name}.toml"
    text = SUITE.format(name=name, seed=seed, lambda2=lambda2, system1=system1, record=record)
    path.write_text(text)
    return load_suite(path)


@pytest.fixture(scope="module")
def donor(tmp_path_factory):
    """System 1 and System 2 at λ(0) = 100, seeds 11-13."""
    tmp = tmp_path_factory.mktemp("donor")
    out = tmp / "donor"
    assert run_suite(suite_file(tmp, "variant"), out, workers=1).ok
    return out


def _without_origin(files: dict[str, bytes]) -> dict[str, bytes]:
    import json

    out = {}
    for name, data in files.items():
        if name.endswith("/summary"):
            summary = json.loads(data)
            summary.pop("reused_from", None)
            data = json.dumps(summary, sort_keys=True).encode()
        out[name] = data
    return out


def test_the_shared_system_is_copied_and_equals_computing_it(donor, tmp_path):
    # Another System 2 (λ(0) = 150); System 1 as the donor's, one of its values written out at
    # the default it already had: the same resolved run.
    eta_r = preset("system1").eta_r
    variant = suite_file(tmp_path, "variant", lambda2=150.0, system1=f"eta_r = {eta_r!r}")
    reused = run_suite(variant, tmp_path / "reused", workers=1, reuse=[donor])
    assert (reused.reused, reused.finished, reused.skipped) == (3, 3, 0)
    for k in range(3):
        summary = read_summary(tmp_path / f"reused/empty/system1/run_{k:03d}")
        assert summary["reused_from"] == str((donor / f"empty/system1/run_{k:03d}").resolve())
        assert "reused_from" not in read_summary(tmp_path / f"reused/empty/system2/run_{k:03d}")
    alone = run_suite(variant, tmp_path / "alone", workers=1)
    assert alone.reused == 0 and alone.finished == 6
    assert _without_origin(run_files(tmp_path / "reused")) == run_files(tmp_path / "alone")


@pytest.mark.slow  # over 5 CPU-s (measured 2026-12-24)
def test_runs_that_differ_in_a_seed_or_a_value_are_computed(donor, tmp_path):
    other_seeds = run_suite(suite_file(tmp_path, "a", seed=12), tmp_path / "a", reuse=[donor])
    # seeds 12, 13 are the donor's runs 1 and 2, but at other start poses (run i starts at
    # pose i mod 3): other runs
    assert (other_seeds.reused, other_seeds.finished) == (0, 6)
    other_value = suite_file(tmp_path, "b", system1="eta_r = 0.5", lambda2=150.0)
    assert run_suite(other_value, tmp_path / "b", reuse=[donor]).reused == 0


def test_a_recorded_run_is_computed_so_its_recording_exists(donor, tmp_path):
    recorded = suite_file(tmp_path, "r", record="record = [0]")
    outcome = run_suite(recorded, tmp_path / "r", workers=1, reuse=[donor])
    assert (outcome.reused, outcome.finished) == (4, 2)
    assert (tmp_path / "r/empty/system1/run_000/run.rrd").is_file()


def test_a_copy_stopped_before_its_summary_is_not_done_and_resumes(donor, tmp_path, monkeypatch):
    suite = suite_file(tmp_path, "variant", lambda2=150.0)
    real = antnav.runs.reuse.atomic_write_text

    def killed(path, text):
        raise KeyboardInterrupt  # as a Ctrl-C between the data files and the summary

    monkeypatch.setattr(antnav.runs.reuse, "atomic_write_text", killed)
    with pytest.raises(KeyboardInterrupt):
        run_suite(suite, tmp_path / "out", workers=1, reuse=[donor])
    first = tmp_path / "out/empty/system1/run_000"
    assert (first / "events.csv").is_file() and not is_done(first)
    monkeypatch.setattr(antnav.runs.reuse, "atomic_write_text", real)
    again = run_suite(suite, tmp_path / "out", workers=1, resume=True, reuse=[donor])
    assert (again.reused, again.finished) == (3, 3)
    alone = run_suite(suite, tmp_path / "alone", workers=1)
    assert alone.ok
    assert _without_origin(run_files(tmp_path / "out")) == run_files(tmp_path / "alone")


def test_a_folder_that_is_not_a_suites_is_refused_by_name(tmp_path, capsys):
    suite = suite_file(tmp_path, "x")
    with pytest.raises(ReuseError, match="nowhere"):
        run_suite(suite, tmp_path / "out", reuse=[tmp_path / "nowhere"])
    code = main(
        ["suite", str(suite.path), "--out", str(tmp_path / "cli"), "--reuse", str(tmp_path)]
    )
    assert code == 2
    assert f"--reuse {tmp_path}: not a suite's output folder" in capsys.readouterr().err
    assert not (tmp_path / "cli").exists()


# -- a donor is trusted only with runs this antnav made, in regular files that load ---------


def _damaged_donor(donor, tmp_path, damage):
    """A copy of the donor folder with ``damage(run_dir)`` done to empty/system1/run_000."""
    import shutil

    copy = tmp_path / "damaged"
    shutil.copytree(donor, copy, symlinks=True)
    damage(copy / "empty/system1/run_000")
    return copy


def _edit_summary(**changes):
    import json

    def edit(run_dir):
        path = run_dir / "summary.json"
        summary = json.loads(path.read_text())
        for key, value in changes.items():
            if key == "eta_r":
                summary["config"]["brain"]["eta_r"] = value
            else:
                summary[key] = value
        path.write_text(json.dumps(summary))

    return edit


def _truncate(run_dir):
    path = run_dir / "trajectory.npz"
    path.write_bytes(path.read_bytes()[:100])


def _link_outside(run_dir):
    outside = run_dir.parents[3] / "outside.csv"
    outside.write_text((run_dir / "events.csv").read_text())
    (run_dir / "events.csv").unlink()
    (run_dir / "events.csv").symlink_to(outside)


DAMAGES = [
    ("another_version", _edit_summary(antnav_version="0.0.1"), "made by antnav 0.0.1, not by"),
    (
        "edited_counts",
        _edit_summary(collisions=99_999),
        "collisions is 99999, but events.csv has",
    ),
    (
        "edited_config",
        _edit_summary(eta_r=7.5),
        "its recorded config is not the planned run's (config.brain.eta_r is 7.5, planned",
    ),
    ("truncated_trajectory", _truncate, "trajectory.npz: cannot read the poses"),
    (
        "symlinked_file",
        _link_outside,
        "events.csv is a symbolic link (only regular files are copied)",
    ),
]


@pytest.mark.parametrize(
    ("damage", "reason"), [d[1:] for d in DAMAGES], ids=[d[0] for d in DAMAGES]
)
def test_a_donor_run_that_cannot_be_trusted_is_refused_with_its_reason(
    donor, tmp_path, damage, reason
):
    from antnav.runs.reuse import reuse_runs

    damaged = _damaged_donor(donor, tmp_path, damage)
    suite = suite_file(tmp_path, "variant")  # the donor's suite: every run is the donor's
    out = tmp_path / "out"
    reused = reuse_runs(suite.planned_runs(), out, [damaged], suite.name)
    assert sorted(r.relpath for r in reused.copied) == sorted(
        r.relpath for r in suite.planned_runs() if r.relpath != "empty/system1/run_000"
    )
    (refused,) = reused.refused
    assert refused.run_dir == damaged / "empty/system1/run_000"
    assert reason in refused.reason and str(refused).startswith(f"{refused.run_dir}: ")
    assert not (out / "empty/system1/run_000").exists()


def test_a_symlinked_run_folder_is_refused(donor, tmp_path):
    import shutil

    from antnav.runs.reuse import reuse_runs

    outside = tmp_path / "elsewhere"
    shutil.copytree(donor / "empty/system1/run_000", outside)

    def link(run_dir):
        shutil.rmtree(run_dir)
        run_dir.symlink_to(outside, target_is_directory=True)

    damaged = _damaged_donor(donor, tmp_path, link)
    suite = suite_file(tmp_path, "variant")
    reused = reuse_runs(suite.planned_runs(), tmp_path / "out", [damaged], suite.name)
    (refused,) = reused.refused
    assert refused.reason.endswith("is a symbolic link (only a donor's own folders are copied)")
    assert len(reused.copied) == 5


def test_hidden_partials_are_not_copied(donor, tmp_path):
    from antnav.runs.reuse import reuse_runs

    def partial(run_dir):
        (run_dir / ".events.csv.123.abcd.tmp").write_text("half a file")

    damaged = _damaged_donor(donor, tmp_path, partial)
    suite = suite_file(tmp_path, "variant")
    reused = reuse_runs(suite.planned_runs(), tmp_path / "out", [damaged], suite.name)
    assert len(reused.copied) == 6 and not reused.refused
    copied = tmp_path / "out/empty/system1/run_000"
    assert is_done(copied) and not list(copied.glob(".*"))


def test_the_cli_says_which_donor_runs_it_refused_and_computes_them(donor, tmp_path, capsys):
    damaged = _damaged_donor(donor, tmp_path, _edit_summary(antnav_version="0.0.1"))
    suite = suite_file(tmp_path, "variant")
    out = tmp_path / "out"
    argv = ["suite", suite.path, "--out", out, "--workers", "1", "--no-report"]
    assert main([str(a) for a in [*argv, "--reuse", damaged]]) == 0
    captured = capsys.readouterr()
    assert "1 runs done, 0 already done, 5 reused" in captured.out
    run = damaged / "empty/system1/run_000"
    assert "1 donor runs not reused (--reuse):" in captured.err
    assert f"  {run}: made by antnav 0.0.1, not by this antnav" in captured.err
    assert "reused_from" not in read_summary(out / "empty/system1/run_000")


def test_a_vehicle_run_of_another_revision_is_not_reused(tmp_path):
    """A braitenberg run recorded without a revision (revisions 1 and 2 recorded none) or
    with another one has another run key: --reuse computes it again rather than copy it."""
    import json

    from antnav.controllers.braitenberg import REVISION

    suite = tmp_path / "v.toml"
    suite.write_text(
        'name = "v"\nworld = "empty"\nsystems = ["braitenberg"]\nruns = 2\niterations = 20\n'
    )
    donor, out = tmp_path / "donor", tmp_path / "out"
    assert main(["suite", str(suite), "--out", str(donor), "--workers", "1", "--no-report"]) == 0
    summaries = sorted(donor.glob("*/braitenberg/run_*/summary.json"))
    assert [json.loads(p.read_text())["controller"]["revision"] for p in summaries] == [
        REVISION
    ] * 2
    for path, recorded in zip(summaries, (None, REVISION - 1), strict=True):
        summary = json.loads(path.read_text())
        summary["controller"].pop("revision")
        if recorded is not None:
            summary["controller"]["revision"] = recorded
        path.write_text(json.dumps(summary))
    args = ["suite", str(suite), "--out", str(out), "--workers", "1", "--no-report"]
    assert main([*args, "--reuse", str(donor)]) == 0
    for path in sorted(out.glob("*/braitenberg/run_*/summary.json")):
        assert json.loads(path.read_text())["controller"]["revision"] == REVISION
