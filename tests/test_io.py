"""Atomic writes: the content lands whole or not at all, and the file's mode is a normal file's, not mkstemp's."""

from __future__ import annotations

import os
import stat

import pytest

from hysteroguide._io import _umask, write_json, write_text, write_with


@pytest.fixture
def umask_027():
    old = os.umask(0o027)
    yield 0o027
    os.umask(old)


def test_a_new_file_gets_the_usual_mode_and_a_replaced_file_keeps_its_own(tmp_path, umask_027):
    assert _umask() == 0o027
    new = write_text(tmp_path / "a.txt", "one")
    assert stat.S_IMODE(new.stat().st_mode) == 0o640  # 0666 less the umask (mkstemp would give 0600)
    os.chmod(new, 0o604)
    write_json(new, {"two": 2})
    assert stat.S_IMODE(new.stat().st_mode) == 0o604 and new.read_text() == '{\n  "two": 2\n}\n'


def test_a_failed_write_leaves_the_old_file_and_no_temporary(tmp_path):
    path = write_text(tmp_path / "a.txt", "old")

    def boom(p):
        p.write_text("half")
        raise RuntimeError("died while writing")

    with pytest.raises(RuntimeError):
        write_with(path, boom)
    assert path.read_text() == "old" and sorted(os.listdir(tmp_path)) == ["a.txt"]
