"""Atomic writes: a reader sees the old file or the new one, never half."""

from __future__ import annotations

import pytest

from antnav import atomic


def test_interrupted_write_keeps_the_old_file_and_no_temporary(tmp_path, monkeypatch):
    target = tmp_path / "summary.json"
    target.write_text("old")

    def no_replace(src, dst):
        raise OSError("disk full")

    monkeypatch.setattr(atomic.os, "replace", no_replace)
    with pytest.raises(OSError):
        atomic.atomic_write_text(target, "new")
    assert target.read_text() == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["summary.json"]


def test_stale_temporaries_are_removed_and_nothing_else(tmp_path):
    (tmp_path / "run").mkdir()
    stale = [tmp_path / ".summary.json.123.0a1b2c3d.tmp", tmp_path / "run" / ".events.csv.9.tmp"]
    kept = [tmp_path / "summary.json", tmp_path / "run" / ".hidden", tmp_path / "x.tmp"]
    for path in stale + kept:
        path.write_text("x")
    assert sorted(atomic.remove_stale_temporaries(tmp_path)) == sorted(stale)
    assert all(p.exists() for p in kept) and not any(p.exists() for p in stale)
