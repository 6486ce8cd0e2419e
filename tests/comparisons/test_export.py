"""comparisons.export (the exports of datcom_py.export under their former
home) and the convert / parity commands, on USAF example problem 5 as the
Fortran printed it (``oracle/lkampoli__ex5/datcom.out``, copied in
``fixtures/usaf/ex5``: case 1, Mach 0.60, WING-BODY static table, alpha 4.0:
CL 0.251, CM -0.0106; alpha 0.0: CYB blank, XCP ******; dynamic table alpha
-2.00: CLAD NDM)."""

from __future__ import annotations

import csv
import io
import json

import pytest

from comparisons.parity import compare
from comparisons.export import COLUMNS, records, to_csv, to_json
from datcom_py.cli import main
from parsers.out import read_report
from tests.support import usaf_example


@pytest.fixture
def ex5():
    return usaf_example(5) / "datcom.out"


def _find(rows, **where):
    return [r for r in rows if all(str(r[k]) == str(v) for k, v in where.items())]


def test_long_records_carry_values_and_flags(ex5) -> None:
    rows = list(records(read_report(ex5)))
    assert set(rows[0]) == set(COLUMNS)
    static = dict(case=1, page="static", configuration="WING-BODY")
    (cl,) = _find(rows, row_key="ALPHA", row=4.0, coefficient="CL", **static)
    assert cl["value"] == pytest.approx(0.251) and cl["flag"] == "VALUE"
    assert cl["mach"] == pytest.approx(0.6)
    (cm,) = _find(rows, row=4.0, coefficient="CM", **static)
    assert cm["value"] == pytest.approx(-0.0106)
    (cyb,) = _find(rows, row=0.0, coefficient="CYB", **static)
    assert cyb["flag"] == "BLANK" and cyb["value"] is None
    (xcp,) = _find(rows, row=0.0, coefficient="XCP", **static)
    assert xcp["flag"] == "OVERFLOW"
    (clad,) = _find(rows, case=1, page="dynamic", row=-2.0, coefficient="CLAD")
    assert clad["flag"] == "NDM"
    (reynolds,) = _find(rows, case=1, page="flight", coefficient="REYNOLDS")
    assert reynolds["text"] == "4.2600E+06" and reynolds["value"] == 4.26e6
    (altitude,) = _find(rows, case=1, page="flight", coefficient="ALTITUDE")
    assert altitude["flag"] == "BLANK"


def test_csv_and_json_agree_with_the_records(ex5) -> None:
    results = read_report(ex5)
    table = list(csv.DictReader(io.StringIO(to_csv(results))))
    assert len(table) == len(list(records(results)))
    data = json.loads(to_json(results))
    page = next(p for p in data["cases"][0]["pages"] if p["kind"] == "static")
    block = page["blocks"][0]
    row = next(r for r in block["rows"] if r[0] == 4.0)
    assert row[block["columns"].index("CL")] == pytest.approx(0.251)
    at = next(i for i, r in enumerate(block["rows"]) if r[0] == 0.0)
    cyb = block["columns"].index("CYB")
    assert block["rows"][at][cyb] is None and block["flags"][at][cyb] == "BLANK"


def test_dataframe_long_format(ex5) -> None:
    """With pandas (the optional [pandas] extra) a long DataFrame; without
    it, an ImportError that names the extra."""
    from comparisons.export import to_dataframe

    try:
        import pandas  # noqa: F401
    except ImportError:
        with pytest.raises(ImportError, match=r"datcom-py\[pandas\]"):
            to_dataframe(read_report(ex5))
        return
    frame = to_dataframe(read_report(ex5))
    assert list(frame.columns) == list(COLUMNS)
    hit = frame[(frame.case == 1) & (frame.page == "static") & (frame.row == 4.0)
                & (frame.coefficient == "CL")
                & (frame.configuration == "WING-BODY")]
    assert hit.value.tolist() == [pytest.approx(0.251)]


def test_cli_convert_writes_csv(ex5, tmp_path) -> None:
    out = tmp_path / "ex5.csv"
    assert main(["convert", str(ex5), "--to", "csv", "-o", str(out)]) == 0
    rows = list(csv.DictReader(out.open()))
    (cl,) = _find(rows, case=1, page="static", row="4.0", coefficient="CL",
                  configuration="WING-BODY")
    assert (cl["text"], cl["value"], cl["precision"]) == ("0.251", "0.251", "printed")


def test_cli_parity_last_line(ex5, capsys) -> None:
    assert main(["parity", str(ex5), str(ex5)]) == 0
    last = capsys.readouterr().out.rstrip().splitlines()[-1]
    total = compare(read_report(ex5), read_report(ex5)).total
    assert last == f"parity: {total}/{total} = 100.0% values within tolerance"


def test_cli_parity_missing_file(tmp_path, capsys) -> None:
    assert main(["parity", str(tmp_path / "a.out"), str(tmp_path / "b.out")]) == 2
    assert "no such report" in capsys.readouterr().err


def test_cli_parity_json_and_threshold(capsys) -> None:
    """USAF example 7: the shipped build differs from the oracle build on
    13 of 361 values (D(CM) of the tail flap, trim DELTAT, D(CDI)...)."""
    folder = usaf_example(7)
    ref, ours = str(folder / "datcom.out"), str(folder / "shipped.out")
    assert main(["parity", ref, ours, "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert (data["matched"], data["total"]) == (348, 361)
    cm = next(c for c in data["counts"] if c["page"] == "highlift" and c["column"] == "D(CM)")
    assert cm["mismatched"] == 8
    assert main(["parity", ref, ours, "--min", "97", "--summary"]) == 1
    assert capsys.readouterr().out.rstrip().endswith("= 96.4% values within tolerance")
    assert main(["parity", ref, ours, "--min", "96"]) == 0
