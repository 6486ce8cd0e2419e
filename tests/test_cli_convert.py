"""``datcom-py convert``: what is not a report is refused in one line with
status 3 and nothing written; a place that cannot be written is status 3
with no traceback; output is atomic. Source: USAF example problem 5
(``fixtures/usaf/ex5``: its deck and the Fortran's report)."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import pytest

from datcom_py.cli import main
from tests.support import usaf_example


@pytest.fixture
def ex5() -> Path:
    return usaf_example(5)


def _refused(capsys, argv, words: str) -> None:
    assert main(argv) == 3
    captured = capsys.readouterr()
    err = captured.err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("datcom-py convert: ") and words in err[0], err
    assert "Traceback" not in captured.err and captured.out == ""


def test_a_deck_is_refused_and_the_existing_output_kept(ex5, tmp_path, capsys) -> None:
    out = tmp_path / "ex5.json"
    out.write_text("kept")
    _refused(capsys, ["convert", str(ex5 / "input.dcm"), "-o", str(out)], "is a .dcm deck")
    assert out.read_text() == "kept" and sorted(tmp_path.iterdir()) == [out]


@pytest.mark.parametrize("content, words", [
    (b"", "is empty"), (b"  \n\n", "is empty"),
    (b"\x7fELF\x02\x01\x01\x00" + bytes(range(256)) * 4, "is a binary file"),
    (b"just some notes\nnothing like a report\n", "is not a Digital DATCOM report"),
], ids=["empty", "blank", "binary", "text"])
def test_what_is_not_a_report_is_refused(tmp_path, capsys, content, words) -> None:
    path = tmp_path / "datcom.out"
    path.write_bytes(content)
    out = tmp_path / "out.json"
    _refused(capsys, ["convert", str(path), "-o", str(out)], words)
    assert not out.exists()


def test_a_folder_or_a_missing_file_is_refused(tmp_path, capsys) -> None:
    _refused(capsys, ["convert", str(tmp_path)], "is a folder")
    _refused(capsys, ["convert", str(tmp_path / "none.out")], "no such report")


def test_output_under_a_file_is_a_clear_error(ex5, tmp_path, capsys) -> None:
    blocker = tmp_path / "notes.txt"
    blocker.write_text("a file")
    _refused(capsys, ["convert", str(ex5 / "datcom.out"), "-o", str(blocker / "out" / "x.json")],
             f"{blocker} is a file, not a folder")


@pytest.mark.skipif(not Path("/proc/self").is_dir(), reason="needs Linux /proc, a place "
                    "nobody, not even root, can create files in")
def test_output_where_the_system_refuses_files_is_a_clear_error(ex5, capsys) -> None:
    _refused(capsys, ["convert", str(ex5 / "datcom.out"), "-o", "/proc/datcom-py-test.json"],
             "cannot write /proc/datcom-py-test.json")


def test_json_is_written_atomically_into_a_new_folder(ex5, tmp_path) -> None:
    out = tmp_path / "new" / "ex5.json"
    assert main(["convert", str(ex5 / "datcom.out"), "-o", str(out)]) == 0
    data = json.loads(out.read_text())
    assert data["schema_version"] == 2 and len(data["cases"]) == 2
    assert [p.name for p in out.parent.iterdir()] == ["ex5.json"]  # no temporary left


def test_wide_csv_one_file_per_table(ex5, tmp_path, capsys) -> None:
    out = tmp_path / "ex5.csv"
    assert main(["convert", str(ex5 / "datcom.out"), "--to", "csv", "--layout", "wide",
                 "-o", str(out)]) == 0
    names = sorted(p.name for p in tmp_path.iterdir())
    assert "ex5-static.csv" in names and "ex5-dynamic.csv" in names and "ex5.csv" not in names
    rows = list(csv.DictReader((tmp_path / "ex5-static.csv").open()))
    (row,) = [r for r in rows if r["case"] == "1" and r["ALPHA"] == "4.0"]
    assert (row["CL"], row["precision"]) == ("0.251", "printed")
    assert capsys.readouterr().err.strip().endswith("ex5-highlift-2.csv")


def test_wide_csv_needs_an_output_name(ex5, capsys) -> None:
    assert main(["convert", str(ex5 / "datcom.out"), "--to", "csv", "--layout", "wide"]) == 2
    assert "give -o FILE.csv" in capsys.readouterr().err
