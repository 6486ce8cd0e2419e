"""datcom_py.export and the Results methods over it, from both sources of a
``Results``: USAF example problem 5 as the Fortran printed it
(``fixtures/usaf/ex5/datcom.out``, a copy of ``oracle/lkampoli__ex5``) and
as our engine computes it from the same deck. Case 1 (WING-BODY, Mach 0.60,
nine angles -2 .. 24 deg) prints CL 0.251 at alpha 4.0, CYB blank and XCP
``******`` at alpha 0.0, CLAD ``NDM`` on the dynamic page.

Tolerances: a value read back from a CSV or JSON is the float written
(Python's shortest round-trip repr), so engine values come back exactly; a
report's values are compared with their printed text within half a unit of
its last printed digit (the digits are all a report carries). Engine
against report: the parity rule (DESIGN.md section 5).
"""

from __future__ import annotations

import csv
import io
import json
import math
import textwrap

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from comparisons.parity import unit_of, values_match
from datcom_py import export
from datcom_py.results import Cell, Flag, Results
from parsers.out import read_report
from tests.support import usaf_example

WING_BODY = "WING-BODY"  # printed "WING-BODY CONFIGURATION"
ALPHAS = [-2.0, 0.0, 2.0, 4.0, 8.0, 12.0, 16.0, 20.0, 24.0]


@pytest.fixture(scope="module")
def report() -> Results:
    return read_report(usaf_example(5) / "datcom.out")


@pytest.fixture(scope="module")
def engine() -> Results:
    from datcom_py.engine import run_deck
    from parsers.dcm import read_deck

    return run_deck(read_deck(usaf_example(5) / "input.dcm"))


def _pandas():
    return pytest.importorskip("pandas", reason="pandas (the [pandas] extra) is not installed")


def _static_case_1(frame):
    return frame[(frame.case == 1) & (frame.page == "static")]


def test_json_rows_hold_numbers_or_null_with_the_flag_beside(report) -> None:
    data = json.loads(report.to_json())
    assert (data["schema"], data["schema_version"]) == ("datcom-py.results", 2)
    assert data["precision"] == "printed"
    seen = set()
    for case in data["cases"]:
        for page in case["pages"]:
            for block in page["blocks"]:
                assert [len(r) for r in block["flags"]] == [len(r) for r in block["rows"]]
                for values, flags in zip(block["rows"], block["flags"]):
                    for value, flag in zip(values, flags):
                        assert (value is None) == (flag != "VALUE")
                        assert value is None or isinstance(value, float)
                        seen.add(flag)
    assert {"VALUE", "BLANK", "NDM", "NA", "OVERFLOW"} <= seen
    static = next(p for p in data["cases"][0]["pages"] if p["kind"] == "static")
    block = static["blocks"][0]
    at = [r[0] for r in block["rows"]].index(0.0)
    xcp = block["columns"].index("XCP")
    assert (block["rows"][at][xcp], block["flags"][at][xcp]) == (None, "OVERFLOW")
    assert block["texts"][at][xcp] == "******"
    assert static["condition"]["MACH"] == {"value": 0.6, "flag": "VALUE", "text": "0.600"}


def test_json_round_trip_is_exact_from_either_source(report, engine) -> None:
    for results in (report, engine):
        back = Results.from_json(results.to_json())
        assert back == results
    engine_json = json.loads(engine.to_json(indent=None))
    assert engine_json["precision"] == "unrounded"
    assert all("texts" not in b for c in engine_json["cases"] for p in c["pages"]
               for b in p["blocks"])


def test_json_writes_a_non_finite_number_as_null_with_its_flag() -> None:
    from datcom_py.results import Block, CaseResult, Page

    block = Block("static", ("ALPHA", "CL", "CM"),
                  [(Cell.number(0.0), Cell.number(math.inf), Cell(math.nan))])
    results = Results([CaseResult(1, "", [Page("static", blocks=[block])])])
    data = json.loads(export.to_json(results))
    rows = data["cases"][0]["pages"][0]["blocks"][0]
    assert rows["rows"] == [[0.0, None, None]]
    assert rows["flags"] == [["VALUE", "OVERFLOW", "NAN"]]


_CELLS = st.one_of(
    st.builds(Cell.number, st.floats(allow_nan=False, allow_infinity=False),
              st.sampled_from(["", "0.251", "4.840E-02"])),
    st.builds(Cell.marker, st.sampled_from([f for f in Flag if f is not Flag.VALUE]),
              st.sampled_from(["", "NDM", "NA", "******"])))


@settings(max_examples=80, deadline=None)
@given(rows=st.lists(st.lists(_CELLS, min_size=1, max_size=5).map(tuple), max_size=6),
       scalar=_CELLS, caseid=st.text(max_size=20))
def test_json_round_trip_of_any_finite_cells(rows, scalar, caseid) -> None:
    """Any finite float, any marker, ragged rows: the same cells come back."""
    from datcom_py.results import Block, CaseResult, Page

    page = Page("static", "WING-BODY", caseid, condition={"MACH": scalar},
                blocks=[Block("static", ("ALPHA", "CL", "CM", "CD", "CN"), rows)],
                scalars={"CLA": scalar}, notes=["a note"])
    results = Results([CaseResult(1, caseid, [page], ["an error"])], "deck.dcm", ["w"])
    assert Results.from_json(results.to_json()) == results


def test_from_json_refuses_other_documents_and_versions(report) -> None:
    data = json.loads(report.to_json())
    data["schema_version"] = 1
    with pytest.raises(ValueError, match="schema version 1 is not read"):
        Results.from_json(json.dumps(data))
    with pytest.raises(ValueError, match="not a datcom-py.results JSON"):
        Results.from_json("[1, 2]")


def test_long_records_are_keyed_by_alpha_from_the_engine_too(report, engine) -> None:
    """The same keys from both sources, one record per alpha and column."""
    def keys(results):
        return {(r["case"], r["configuration"], r["mach"], r["row_key"], r["row"],
                 r["coefficient"]) for r in export.records(results, ("static",))}

    ours, theirs = keys(engine), keys(report)
    assert {k[4] for k in ours if k[:4] == (1, WING_BODY, 0.6, "ALPHA")} == set(ALPHAS)
    assert ours == theirs
    (cl,) = [r for r in export.records(engine, ("static",))
             if (r["case"], r["row"], r["coefficient"]) == (1, 4.0, "CL")]
    assert cl["precision"] == "unrounded" and cl["text"] == ""
    assert values_match(Cell.parse("0.251"), Cell.number(cl["value"]))


def test_long_dataframe_pivots_to_one_row_per_alpha(report, engine) -> None:
    _pandas()
    for results in (engine, report):
        frame = _static_case_1(results.to_dataframe())
        table = frame.pivot(index="row", columns="coefficient", values="value")
        assert table.index.tolist() == ALPHAS
        assert values_match(Cell.parse("0.251"), Cell.number(table.loc[4.0, "CL"]))
        assert math.isnan(table.loc[0.0, "CYB"])  # printed blank


def test_wide_dataframe_has_a_column_per_coefficient(report, engine) -> None:
    _pandas()
    for results in (engine, report):
        wide = _static_case_1(results.to_dataframe(wide=True))
        assert wide.row.tolist() == ALPHAS and set(wide.row_key) == {"ALPHA"}
        cl = wide.set_index("row")["CL"]
        assert values_match(Cell.parse("0.251"), Cell.number(cl[4.0]))
        dynamic = results.to_dataframe(wide=True, kinds=("dynamic",))
        assert math.isnan(dynamic.set_index("row").loc[-2.0, "CLAD"])  # NDM


def test_long_csv_gives_back_the_printed_values_and_the_engine_floats(report, engine) -> None:
    rows = list(csv.DictReader(io.StringIO(export.to_csv(report))))
    assert rows and {r["precision"] for r in rows} == {"printed"}
    checked = 0
    for row in rows:
        if row["flag"] == "VALUE":
            assert abs(float(row["value"]) - Cell.parse(row["text"]).value) <= \
                unit_of(row["text"]) / 2
            checked += 1
    assert checked > 300  # ex5 prints 346 numbers on its result and flight-condition lines
    exact = list(csv.DictReader(io.StringIO(export.to_csv(engine))))
    assert {r["precision"] for r in exact} == {"unrounded"}
    values = [r["value"] for r in export.records(engine) if r["value"] is not None]
    assert [float(r["value"]) for r in exact if r["value"] != ""] == values


def test_wide_csv_one_table_per_page_kind_and_layout(report) -> None:
    tables = export.to_wide_csv(report)
    assert list(tables)[:2] == ["static", "dynamic"]
    assert "highlift-1" in tables and "highlift-2" in tables
    static = list(csv.reader(io.StringIO(tables["static"])))
    assert static[0][:8] == ["case", "caseid", "configuration", "mach", "altitude", "block",
                             "precision", "ALPHA"]
    assert static[0][8:] == ["CD", "CL", "CM", "CN", "CA", "XCP", "CLA", "CMA", "CYB", "CNB",
                             "CLB"]
    head = static[0]
    body = [dict(zip(head, r)) for r in static[1:]]
    (row,) = [r for r in body if r["case"] == "1" and r["ALPHA"] == "4.0"]
    assert (row["CL"], row["CM"], row["precision"]) == ("0.251", "-0.0106", "printed")
    (zero,) = [r for r in body if r["case"] == "1" and r["ALPHA"] == "0.0"]
    assert (zero["CYB"], zero["XCP"]) == ("", "OVERFLOW")
    dynamic = list(csv.DictReader(io.StringIO(tables["dynamic"])))
    assert dynamic[0]["ALPHA"] == "-2.0" and dynamic[0]["CLAD"] == "NDM"
    # D(CDI): alpha rows under a "DELTA = 0.0 0.1 ..." heading, -1.40E-06 at -2.0 and 0.0
    cdi = list(csv.DictReader(io.StringIO(tables["highlift-2"])))
    assert (cdi[0]["ALPHA"], cdi[0]["0.0"], cdi[-1]["ALPHA"]) == ("-2.0", "-1.4e-06", "24.0")


def test_wide_csv_of_the_report_matches_its_printed_values(report) -> None:
    """Round trip report -> wide CSV -> values, within the printed digits."""
    text = export.to_wide_csv(report)["static"]
    rows = list(csv.DictReader(io.StringIO(text)))
    printed = [p for c in report.cases for p in c.pages if p.kind == "static"]
    cells = [cell for page in printed for block in page.blocks for row in block.rows
             for cell in row[1:]]
    written = [v for r in rows for k, v in r.items() if k not in export.WIDE_IDS + ("ALPHA",)]
    assert len(written) == len(cells)
    for cell, value in zip(cells, written):
        if cell.is_value:
            assert abs(float(value) - cell.value) <= unit_of(cell.text) / 2, cell
        else:
            assert value == ("" if cell.flag is Flag.BLANK else cell.flag.name)


def test_xarray_dataset_over_case_mach_and_alpha(report, engine) -> None:
    pytest.importorskip("xarray", reason="xarray (the [xarray] extra) is not installed")
    for results in (report, engine):
        data = results.to_xarray()
        assert dict(data.sizes) == {"case": 2, "mach": 1, "alpha": 9}
        assert data["alpha"].values.tolist() == ALPHAS
        cl = float(data["CL"].sel(case=1, mach=0.6, alpha=4.0))
        assert values_match(Cell.parse("0.251"), Cell.number(cl))
        assert str(data["caseid"].sel(case=2).values).startswith("PLAIN FLAPS ON WING")
    flaps = report.to_xarray("highlift")
    assert "deflection" in flaps.dims and "D(CL)" in flaps


def test_xarray_of_a_build_deck_has_a_configuration_dimension() -> None:
    """Example 3 (BUILD): body, wing, tails and their combinations at three
    Mach numbers, each a static page of its own configuration."""
    pytest.importorskip("xarray", reason="xarray (the [xarray] extra) is not installed")
    data = read_report(usaf_example(3) / "datcom.out").to_xarray()
    assert "configuration" in data.dims and data.sizes["configuration"] > 3
    assert data["mach"].values.tolist() == [0.6, 0.8, 1.5]


def test_xarray_of_engine_tail_pages_holds_the_downwash_beside_the_coefficients() -> None:
    """Example 3 case 1 from our engine: its WING-BODY-HORIZONTAL TAIL static
    page carries the downwash table (a page of its own in the report), at
    Mach 0.6 and alpha 4.0 the Fortran prints EPSLON 2.413 (datcom.out line
    313)."""
    pytest.importorskip("xarray", reason="xarray (the [xarray] extra) is not installed")
    from datcom_py.engine import run_deck
    from parsers.dcm import read_deck

    data = run_deck(read_deck(usaf_example(3) / "input.dcm")).to_xarray()
    point = dict(case=1, configuration="WING-BODY-HORIZONTAL TAIL", mach=0.6, alpha=4.0)
    assert "CL" in data and "EPSLON" in data
    assert values_match(Cell.parse("2.413"), Cell.number(float(data["EPSLON"].sel(**point))))


def test_the_readme_example_lines_up_engine_and_report(capsys, monkeypatch) -> None:
    """The README's "Results as data" example, run as written: nine static
    rows of each of the two cases, CL within the parity rule of the printed."""
    _pandas()
    import re

    from tests.support import REPO

    readme = (REPO / "README.md").read_text()
    monkeypatch.chdir(REPO)  # the example's paths are from the repository's root
    (code,) = re.findall(r"```python\n(.*?)```", readme.split("## Results as data")[1], re.S)
    names: dict = {}
    exec(compile(textwrap.dedent(code), "README.md", "exec"), names)  # noqa: S102
    static = names["static"]
    assert len(static) == 18 and static.row.tolist()[:9] == ALPHAS
    for ours, printed in zip(static.CL, static.CL_fortran):
        assert values_match(Cell.number(printed, f"{printed:.3f}"), Cell.number(ours))
    assert "CL_fortran" in capsys.readouterr().out


def test_importing_results_does_not_import_the_exports() -> None:
    import subprocess
    import sys

    code = ("import sys, datcom_py.results;"
            "print(','.join(m for m in ('datcom_py.export', 'pandas', 'xarray')"
            " if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True)
    assert out.stdout.strip() == ""
