"""parsers.out page by page, against values read by eye from the Fortran's
reports in ``../shared/oracle`` (file and line quoted in each test), and
robustness: any damaged report gives Results or a ReportError."""

from __future__ import annotations

import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from datcom_py.errors import ReportError
from datcom_py.results import Flag
from parsers.out import read_report
from tests.support import ORACLE, require_shared, usaf_example


def _pages(results, kind):
    return [p for c in results.cases for p in c.pages if p.kind == kind]


def _row(block, key: str):
    return next(r for r in block.rows if r[0].text == key)


@pytest.fixture(scope="module")
def ex5():
    return read_report(usaf_example(5) / "datcom.out")


def test_ex5_cases_and_caseids(ex5) -> None:
    assert [c.caseid for c in ex5.cases] == [
        "BODY-WING DAMPING DERIVATIVES, EXAMPLE PROBLEM 5, CASE 1",
        "PLAIN FLAPS ON WING, EXAMPLE PROBLEM 5, CASE 2"]
    assert [p.kind for p in ex5.cases[0].pages][:3] == ["banner", "conerr", "echo"]


def test_ex5_static_blank_sideslip_cells_after_first_row(ex5) -> None:
    static = _pages(ex5, "static")[0]
    assert static.condition["MACH"].text == "0.600"
    assert static.condition["ALTITUDE"].flag is Flag.BLANK  # printed blank
    assert static.reference["SREF"].value == 2.25 and static.reference["XCG"].value == 2.6
    block = static.blocks[0]
    cyb = block.columns.index("CYB")
    assert _row(block, "-2.0")[cyb].text == "-1.612E-03"
    assert _row(block, "0.0")[cyb].flag is Flag.BLANK
    assert _row(block, "0.0")[block.columns.index("XCP")].flag is Flag.OVERFLOW
    row20 = _row(block, "20.0")  # CD, CN, CA, XCP blank past CLmax
    assert [row20[block.columns.index(c)].flag for c in ("CD", "CL", "CN", "XCP")] == [
        Flag.BLANK, Flag.VALUE, Flag.BLANK, Flag.BLANK]


def test_ex5_dynamic_ndm_and_blank(ex5) -> None:
    block = _pages(ex5, "dynamic")[0].blocks[0]
    assert block.columns == ("ALPHA", "CLQ", "CMQ", "CLAD", "CMAD", "CLP", "CYP", "CNP",
                             "CNR", "CLR")
    first = _row(block, "-2.00")
    assert first[1].value == pytest.approx(4.840e-02) and first[3].flag is Flag.NDM
    assert _row(block, "0.00")[1].flag is Flag.BLANK
    assert _row(block, "0.00")[7].text == "-0.000E+00"


def test_ex5_auxiliary_scalars_and_labelled_planform(ex5) -> None:
    aux = _pages(ex5, "auxiliary")
    assert aux[0].scalars["XCG RELATIVE TO THEORETICAL LEADING EDGE MAC"].value == 0.2
    exposed = next(b for b in aux[0].blocks if b.name == "TOTAL EXPOSED")
    assert exposed.columns[1] == "TAPER RATIO"
    assert exposed.rows[0][exposed.columns.index("ZERO LIFT DRAG")].text == "0.640E-02"
    theory = next(b for b in aux[0].blocks if b.name.endswith("TOTAL THEORITICAL"))
    assert theory.rows[0][theory.columns.index("ZERO LIFT DRAG")].flag is Flag.BLANK
    assert aux[1].scalars["CLA-B(W)"].value == pytest.approx(9.008e-03)
    assert aux[1].scalars["CLP(GAMMA=CL=0)"].value == pytest.approx(-2.9275e-01)


def test_ex5_highlift_and_deflection_table(ex5) -> None:
    page = _pages(ex5, "highlift")[0]
    assert page.configuration == "WING PLAIN TRAILING-EDGE FLAP CONFIGURATION"
    flap = page.blocks[0]
    assert _row(flap, "0.1")[flap.columns.index("(CH)A")].flag is Flag.BLANK
    assert _row(flap, "0.6")[flap.columns.index("D(CD MIN)")].text == "0.00008"
    cdi = page.blocks[1]
    assert cdi.columns == ("DELTA", "0.0", "0.1", "0.2", "0.3", "0.4", "0.6")
    assert _row(cdi, "24.0")[6].text == "1.01E-03"


def test_ex5_dump_listing(ex5) -> None:
    dump = _pages(ex5, "dump")
    assert any("FCM(1)" in d.scalars for d in dump)
    fcm = next(d for d in dump if "FCM(1)" in d.scalars).scalars
    assert fcm["FCM(1)"].value == pytest.approx(5.13402e1)


def test_ex7_trim_page() -> None:
    report = read_report(usaf_example(7) / "datcom.out")
    (trim,) = _pages(report, "trim")
    block = trim.blocks[0]
    assert block.columns[:5] == ("ALPHA", "CL", "CD", "CM", "DELTAT")
    assert _row(block, "4.0")[block.columns.index("DELTAT")].value == -14.3
    assert _row(block, "0.0")[block.columns.index("CH(A)")].flag is Flag.BLANK


def test_arktools_section_and_downwash_pages() -> None:
    report = read_report(require_shared(ORACLE / "arktools__for005") / "datcom.out")
    wing = _pages(report, "section")[0]  # datcom.out lines 79-96
    assert wing.configuration == "WING"
    assert wing.scalars["IDEAL ANGLE OF ATTACK"].value == pytest.approx(0.30793)
    assert wing.scalars["MACH"].value == pytest.approx(0.1)
    assert wing.scalars["LIFT-CURVE-SLOPE"].value == pytest.approx(0.10145)
    assert wing.scalars["XAC"].value == pytest.approx(0.25646)
    static = _pages(report, "static")[0]
    assert static.condition["VELOCITY"].text == "1339.59"
    assert static.condition["PRESSURE"].text == "1.4696E+01"
    assert static.condition["TEMPERATURE"].value == pytest.approx(518.67)
    wash = _pages(report, "downwash")[0].blocks[0]
    assert wash.columns == ("ALPHA", "Q/QINF", "EPSLON", "D(EPSLON)/D(ALPHA)")
    assert _row(wash, "-2.0")[2].value == pytest.approx(-1.56)


def test_ex10_labelled_rows_and_ex11_glued_fields() -> None:
    ex10 = read_report(usaf_example(10) / "datcom.out")
    (jet,) = _pages(ex10, "control")  # datcom.out lines 111-112
    assert jet.scalars["TIME (SEC)[5]"].value == 5.0
    assert jet.scalars["CONTROL FORCE (LB)[2]"].text == "0.200E+04"
    ex11 = read_report(usaf_example(11) / "datcom.out")
    pages = _pages(ex11, "control")
    assert len(pages) >= 3
    moment = pages[1].blocks[0]  # 0.00E+00 0.00E+00-2.40E-02 1.84E-01 ...
    assert moment.rows[0][2].text == "-2.40E-02" and moment.rows[0][3].text == "1.84E-01"
    assert pages[0].scalars["MACH NUMBER"].value == 10.0


def test_unknown_page_is_read_and_warned() -> None:
    text = ("1          THE FOLLOWING IS A LIST OF ALL INPUT CARDS FOR THIS CASE.\n0\n"
            " NEXT CASE\n1       SOME PAGE NOBODY KNOWS\n0   A      B\n    1.0    2.0\n")
    results = read_report(text)
    (page,) = [p for p in results.cases[0].pages if p.kind == "unknown"]
    assert page.blocks[0].rows[0][1].value == 2.0
    assert len(results.warnings) == 1 and "SOME PAGE NOBODY KNOWS" in results.warnings[0]


def test_missing_or_empty_report_is_a_report_error(tmp_path) -> None:
    with pytest.raises(ReportError):
        read_report(tmp_path / "absent.out")
    with pytest.raises(ReportError, match="no such report file"):
        read_report(str(tmp_path / "absent.out"))
    (tmp_path / "empty.out").write_text("\n\n")
    with pytest.raises(ReportError, match="empty"):
        read_report(tmp_path / "empty.out")


_EX5_LINES: list[str] = []


def _ex5_lines() -> list[str]:
    if not _EX5_LINES:
        path = usaf_example(5) / "datcom.out"
        _EX5_LINES.extend(path.read_text().splitlines() if path.exists() else ["1 END OF JOB."])
    return _EX5_LINES


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.data())
def test_damaged_report_reads_or_raises_report_error(data) -> None:
    lines = list(_ex5_lines())
    for _ in range(data.draw(st.integers(1, 8))):
        i = data.draw(st.integers(0, len(lines) - 1))
        action = data.draw(st.sampled_from(["drop", "dup", "cut", "noise"]))
        if action == "drop":
            del lines[i]
        elif action == "dup":
            lines.insert(i, lines[i])
        elif action == "cut":
            lines[i] = lines[i][: data.draw(st.integers(0, max(len(lines[i]), 1)))]
        else:
            lines[i] = data.draw(st.text(alphabet="01+ -.E*NDMA=()X9", max_size=40))
        if not lines:
            lines = [" "]
    try:
        read_report("\n".join(lines) + "\n")
    except ReportError:
        pass


def test_ex4_conerr_flags_one_syntax_error() -> None:
    """USAF example 4's deck has ``1.84 , 0.0`` (a blank before a comma):
    the Fortran prints ``** ERROR **  0*A  0*B  0*C  0*D  0*E  1*F`` after it."""
    from parsers.out import conerr_errors

    report = read_report(usaf_example(4) / "datcom.out")
    (conerr,) = _pages(report, "conerr")
    (flagged,) = conerr_errors(conerr)
    assert flagged.card.strip() == "7.21,  4.72,  1.84 , 0.0,"
    assert flagged.counts == {"A": 0, "B": 0, "C": 0, "D": 0, "E": 0, "F": 1}


def test_conerr_illegal_control_cards_are_listed() -> None:
    path = require_shared(ORACLE / "pydatcom__ASW-20") / "datcom.out"
    from parsers.out import conerr_errors

    text = path.read_text()
    conerr_part = text.split("LIST OF ALL INPUT CARDS")[0]
    expected = conerr_part.count("** ILLEGAL CONTROL CARD")
    (conerr,) = _pages(read_report(path), "conerr")
    illegal = [c for c in conerr_errors(conerr) if "ILLEGAL CONTROL CARD" in c.diagnostic]
    assert expected > 0 and len(illegal) == expected


def test_do328_infinity_is_flagged_and_its_row_kept() -> None:
    """do328 datcom.out line 741: ``-16.0 ... 3.969E-02    -Infinity ...``
    (gfortran prints an overflowed CYB as -Infinity)."""
    report = read_report(require_shared(ORACLE / "do328__do328jet-1spd-1alt") / "datcom.out")
    block = _pages(report, "static")[0].blocks[0]
    first = _row(block, "-16.0")
    assert first[block.columns.index("CYB")].flag is Flag.OVERFLOW
    assert first[block.columns.index("CMA")].text == "3.969E-02"
    assert first[block.columns.index("CLA")].text == "5.604E-02"


def test_case_errors_from_the_card_echo(ex5) -> None:
    """ex5 case 2 (datcom.out after its cards): the flap inboard span error;
    do328__for005: ``ERROR(S),THIS CASE NOT RUN`` printed among the cards."""
    assert ex5.cases[0].errors == []
    assert ex5.cases[1].errors == [
        "ERROR ** FLAP INBOARD SPAN, SPANI = 0.20800E+00, IT IS INSIDE THE BODY AS DEFINED BY "
        "SSPN AND SSPNE"]
    report = read_report(require_shared(ORACLE / "do328__for005") / "datcom.out")
    assert report.cases[-1].errors == ["ERROR(S),THIS CASE NOT RUN"]
    echo = next(p for p in report.cases[-1].pages if p.kind == "echo")
    assert not any("ERROR IN CARD BELOW" in card for card in echo.notes)
