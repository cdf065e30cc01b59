"""The study's journal checked before Optuna opens it (antnav.studies.calibration.journal)."""

from __future__ import annotations

import json

import pytest

from antnav.cli import main
from antnav.studies import load_study
from antnav.studies.calibration.journal import JournalError, check_journal
from antnav.studies.calibration.search import JOURNAL, run_study
from tests.studies.conftest import synthetic_text

RECORD = {"op_code": 0, "worker_id": "w", "study_name": "s", "directions": [1]}


def _line(record=RECORD) -> bytes:
    return json.dumps(record, separators=(",", ":")).encode() + b"\n"


def test_a_whole_journal_is_left_as_it_is(tmp_path):
    path = tmp_path / JOURNAL
    path.write_bytes(_line() * 3)
    assert check_journal(path) is None
    assert path.read_bytes() == _line() * 3


def test_a_cut_last_line_is_dropped_and_said(tmp_path):
    path = tmp_path / JOURNAL
    whole = _line() * 2
    path.write_bytes(whole + _line()[:17])  # a kill 17 bytes into the third write
    note = check_journal(path)
    assert "last line was cut" in note and "17 bytes" in note and "2 records" in note
    assert path.read_bytes() == whole


@pytest.mark.parametrize(
    ("content", "line", "why"),
    [
        (_line() + bytes(range(128, 256)) + b"\n" + _line(), 2, "not UTF-8"),
        (_line() + b"hello\n", 2, "not JSON"),
        (b'{"a": 1}\n', 1, "no op_code"),
        (_line() + b"\x00\xff\xfe garbage", 2, "something else"),
        # Optuna's replay: "AssertionError: Should not reach."; the codes are 0..10 (5.0)
        (_line() + _line({**RECORD, "op_code": 99}), 2, r"op_code 99, not an operation .*0\.\.10"),
        (_line({**RECORD, "op_code": "0"}), 1, r"op_code '0', not an operation"),
    ],
)
def test_garbage_is_refused_naming_the_file_and_line(tmp_path, content, line, why):
    path = tmp_path / JOURNAL
    path.write_bytes(content)
    with pytest.raises(JournalError, match=f"{JOURNAL}: line {line} .*{why}"):
        check_journal(path)
    assert path.read_bytes() == content  # left for the user to restore


def _study(write_study, tmp_path, trials):
    path = write_study(synthetic_text(trials=trials))
    return load_study(path), path


@pytest.mark.slow
def test_resume_after_a_cut_record_recovers_and_every_later_resume_works(
    write_study, tmp_path, capsys
):
    study, _path = _study(write_study, tmp_path, 2)
    out = tmp_path / "out"
    run_study(study, out, workers=1, show_progress=False)
    journal = out / JOURNAL
    journal.write_bytes(journal.read_bytes() + _line()[:-9])  # killed during a write
    for trials in (3, 4):
        outcome = run_study(study, out, resume=True, trials=trials, workers=1, show_progress=False)
        assert outcome.trials_done == trials
    err = capsys.readouterr().err
    assert err.count("last line was cut") == 1  # repaired once, then whole again


def test_calibrate_on_a_garbage_journal_exits_2_naming_it(write_study, tmp_path, capsys):
    path = _study(write_study, tmp_path, 2)[1]
    out = tmp_path / "out"
    assert main(["calibrate", str(path), "--out", str(out), "--workers", "1", "--no-progress"]) == 0
    journal = out / JOURNAL
    journal.write_bytes(journal.read_bytes()[:40] + b"\xff\xfe\x00" * 50 + b"\n")
    capsys.readouterr()
    code = main(["calibrate", str(path), "--out", str(out), "--resume", "--no-progress"])
    err = capsys.readouterr().err
    assert code == 2, err
    assert f"{journal}: line 1 is not an Optuna journal record" in err
    assert "Traceback" not in err


def test_calibrate_on_an_unknown_op_code_exits_2_naming_the_journal(write_study, tmp_path, capsys):
    path = _study(write_study, tmp_path, 2)[1]
    out = tmp_path / "out"
    assert main(["calibrate", str(path), "--out", str(out), "--workers", "1", "--no-progress"]) == 0
    journal = out / JOURNAL
    journal.write_bytes(journal.read_bytes() + _line({**RECORD, "op_code": 42}))
    capsys.readouterr()
    code = main(["calibrate", str(path), "--out", str(out), "--resume", "--no-progress"])
    err = capsys.readouterr().err
    assert code == 2, err
    assert f"{journal}: line " in err and "has op_code 42, not an operation" in err
    assert "Traceback" not in err and "Should not reach" not in err
