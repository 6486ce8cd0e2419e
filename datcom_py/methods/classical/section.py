"""Section characteristics as Digital DATCOM derives them (the airfoil module).

Reproduces what the Fortran prints on its "WING SECTION DEFINITION" page:
ideal angle of attack, zero-lift angle, ideal lift coefficient, zero-lift
pitching moment about c/4, section lift-curve slope at M = 0 and at each
Mach number, leading-edge radius, maximum thickness, Delta-y, and the section
aerodynamic centre; also the crest-critical Mach number, the trailing-edge
angle parameter, the chord the module bases its Reynolds number on (SECI) and
the section clmax (MAXCL, USAF DATCOM sec. 4.1.1.4, not printed on that page).

Reference: USAF DATCOM sec. 4.1.1 (section characteristics; Delta-y,
Fig. 2.2.1-8) as coded in Digital DATCOM routines THEORY, IDEAL, SLOPE,
DELY, ASMINT, SECI, MAXCL and the section driver (lkampoli/DATCOM
``DIGITAL/datcom.f``).
The pressure distribution is Weber's (1955) second-order thin-wing method
on N = 32 cosine-spaced stations (Weber, ARC R&M 2918), with a
Karman-Tsien-type compressibility correction and an empirical viscous factor
on the lift slope. Validity: subsonic, M < crest-critical Mach; t/c up to
~0.2. Angles in degrees, slopes per degree, lengths in fractions of chord.

ERRATA (kept for parity): the lift slope carries an unexplained factor 1.05
and the viscous factor, the pitching-moment slope neither, so the aerodynamic
centre 0.25 - dcm/dcl mixes the two; cm0 printed is the Weber cm at the
converged zero-lift angle, not the thin-airfoil value IDEAL computes first.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from datcom_py.charts import load_chart
from datcom_py.geometry.airfoils import Section

RAD = 57.2957795  # deg per rad, the Fortran's CONSNT block (DATA CONST)
DEG = 0.01745329  # rad per deg, idem (not exactly 1/RAD)
N_WEBER = 32


@dataclass(frozen=True)
class MachSlope:
    """Section lift-curve slope [1/deg] and aerodynamic centre [x/c] at one Mach number."""

    mach: float
    lift_slope: float | None
    aerodynamic_center: float | None
    beyond_crest_critical: bool = False


@dataclass(frozen=True)
class SectionCharacteristics:
    """What the Fortran's section page prints (degrees, 1/deg, fractions of chord)."""

    name: str
    ideal_angle_deg: float
    zero_lift_angle_deg: float
    ideal_lift_coefficient: float
    cm0: float
    lift_slope_m0: float
    le_radius: float
    thickness_ratio: float
    delta_y_percent: float
    crest_critical_mach: float | None
    crest_critical_position: float | None
    crest_critical_lift_slope: float | None
    mach_slopes: tuple[MachSlope, ...] = ()
    trailing_edge_angle_deg: float | None = None


def leading_edge_radius(section: Section) -> float:
    """r_LE/c as the Fortran sets it.

    A designation fixes it by rule (1.1019 t^2 for 4-/5-digit, the COORD6 fit
    for 6-series); for coordinates the section driver takes the circle through
    the leading edge and the first station: r = (x2^2 + y2^2)/(2 x2), with
    y2 the half thickness there.
    """
    if section.le_radius_rule is not None:
        return float(section.le_radius_rule)
    x2, y2 = float(section.x[1]), float(section.half_thickness[1])
    return (x2**2 + y2**2) / (2.0 * x2)


def delta_y_percent(section: Section) -> float:
    """Delta-y = 100 (y(0.06) - y(0.0015)) of the half thickness, linear interpolation (DELY).

    USAF DATCOM Fig. 2.2.1-8 leading-edge sharpness parameter [% chord].
    """
    y = np.interp([0.0015, 0.06], section.x, section.half_thickness)
    return float((y[1] - y[0]) * 100.0)


def asmint(x: np.ndarray, y: np.ndarray, xv: np.ndarray) -> np.ndarray:
    """The airfoil module's smooth interpolation (Fortran ASMINT).

    Slopes at interior data points are the tangent of the mean of the two
    adjacent chord angles; cubic Hermite segments between points 2 and n-1;
    end parabolas through the two end points with the slope of the
    next-to-end point, also used to extrapolate.
    """
    x, y = np.asarray(x, float), np.asarray(y, float)
    ang = np.arctan(np.diff(y) / np.diff(x))
    slope = np.full(len(x), np.nan)
    slope[1:-1] = np.tan(0.5 * (ang[:-1] + ang[1:]))
    out = np.empty(len(xv))
    for k, xq in enumerate(np.asarray(xv, float)):
        if xq < x[1]:
            out[k] = _end_parabola(x[0], y[0], x[1], y[1], slope[1], xq)
        elif xq > x[-2]:
            out[k] = _end_parabola(x[-1], y[-1], x[-2], y[-2], slope[-2], xq)
        else:
            j = min(int(np.searchsorted(x, xq, side="right")) - 1, len(x) - 2)
            if xq == x[j]:
                out[k] = y[j]
                continue
            h = x[j + 1] - x[j]
            s = (xq - x[j]) / h
            h00, h10 = 2 * s**3 - 3 * s**2 + 1, s**3 - 2 * s**2 + s
            h01, h11 = -2 * s**3 + 3 * s**2, s**3 - s**2
            out[k] = h00 * y[j] + h10 * h * slope[j] + h01 * y[j + 1] + h11 * h * slope[j + 1]
    return out


def _end_parabola(xe, ye, xn, yn, sn, xq):
    """Parabola through (xe, ye), (xn, yn) with slope sn at xn."""
    chord = (yn - ye) / (xn - xe)
    b = (sn - chord) / (xn - xe)
    c = sn - 2 * b * xn
    d = ye - (b * xe + c) * xe
    return (b * xq + c) * xq + d


@dataclass(frozen=True)
class _Weber:
    """Weber's influence sums on the 32 stations (Fortran IDEAL, common /IBV/)."""

    x: np.ndarray
    theta: np.ndarray
    zt: np.ndarray
    zc: np.ndarray
    s1: np.ndarray
    s2: np.ndarray
    s3: np.ndarray
    s4: np.ndarray
    s5: np.ndarray


def _weber_terms(section: Section, rho: float) -> _Weber:
    n = N_WEBER
    i = np.arange(1, n + 1)[:, None]
    j = np.arange(1, n)[None, :]
    tn = np.pi * np.arange(1, n + 1) / n
    xs = 0.5 * (np.cos(tn) + 1.0)
    zt = asmint(section.x, section.half_thickness, xs)
    zc = asmint(section.x, section.camber, xs)
    ti, tj = tn[:, None], tn[None, :-1]
    ci, cj, si, sj = np.cos(ti), np.cos(tj), np.sin(ti), np.sin(tj)
    sign = (-1.0) ** (j - i)
    diag = i == j
    with np.errstate(divide="ignore", invalid="ignore"):
        dc = np.where(diag, 1.0, cj - ci)
        k1 = np.where(diag, n / si, (sign - 1) / n * 2 * sj / dc**2)
        k2 = np.where(diag, ci / si**2, -2 * sign * sj / (si * dc))
        k3 = np.where(diag, n / si, k1 + 2 / n * (1 - sign) / (sj * dc))
        jodd = (-1.0) ** j - 1
        k4 = np.where(diag, n / si - 2 * jodd / (n * si * (1 - ci)),
                      2 * (sign - 1) / (n * si) * (1 - cj * ci) / dc**2 - 2 * jodd / (n * si * (1 - cj)))
        k5 = np.where(diag, -ci / si**2, -2 * sign / dc)
        s1, s2, s3 = k1 @ zt[:-1], k2 @ zt[:-1], k3 @ zt[:-1]
        s4, s5 = k4 @ zc[:-1], k5 @ zc[:-1]
    a0 = np.sqrt(2 * rho)
    s1[-1] += n * a0
    extra = np.empty(n)
    extra[:-1] = ((-1.0) ** i[:-1, 0] - 1) / (n * (1 + np.cos(tn[:-1]))) * np.sqrt(rho / 2)
    extra[-1] = n / 2 * a0
    s3 = s3 + extra
    return _Weber(xs, tn, zt, zc, s1, s2, s3, s4, s5)


def thin_airfoil_angles(w: _Weber) -> tuple[float, float, float, float]:
    """Ideal angle, zero-lift angle [deg], ideal cl and thin-airfoil cm_c/4 (IDEAL).

    The integrals of thin-airfoil theory evaluated on the 32 stations, with
    the Fortran's end corrections near 5 % and 95 % chord.
    """
    n = N_WEBER
    zc, th, s5 = w.zc, w.theta, w.s5
    zc95, zc05 = zc[3], zc[n - 5]
    dai05 = 0.3739 * zc05 + 0.04745 * s5[n - 2]
    dai95 = -0.3739 * zc95 + 0.04745 * s5[0]
    da95 = -0.7834 * zc95 + 0.09518 * s5[0]
    t1 = 0.5 * (-zc95 * np.cos(th[3]) / (np.sin(th[3]) / 2) ** 2
                - zc05 * np.cos(th[n - 5]) / (np.sin(th[n - 5]) / 2) ** 2)
    t2 = 0.5 * zc95 / (1 - np.cos(th[3]))
    mid = slice(4, n - 5)
    sum_ai = np.sum(-zc[mid] * np.cos(th[mid]) / (np.sin(th[mid]) / 2) ** 2)
    tail = slice(4, n - 1)
    sum_al = np.sum(zc[tail] / (1 - np.cos(th[tail])))
    alpha_i = RAD * (dai05 + 0.5 / n * (t1 + sum_ai) + dai95)
    alpha_0 = RAD * (da95 - 2.0 / n * (t2 + sum_al))
    cli = 2 * np.pi / RAD * (alpha_i - alpha_0)
    cm = 2 * (-np.pi / n * np.sum(zc[:-1] * np.cos(th[:-1]))) + np.pi / 2 * alpha_0 / RAD
    return float(alpha_i), float(alpha_0), float(cli), float(cm)


@dataclass(frozen=True)
class _Pressure:
    cl: float
    cm: float
    v_upper: np.ndarray


def _weber_pressure(w: _Weber, rho: float, alpha_deg: float, mach: float) -> _Pressure | None:
    """Weber surface velocities, cl and cm_c/4 at one angle (SLOPE loop 1000-1050).

    Returns None where the compressible correction fails (the Fortran's
    "COMPUTATIONS IN SUBROUTINE SLOPE HAVE FAILED").
    """
    n = N_WEBER
    beta = np.sqrt(1 - mach**2)
    a0 = np.sqrt(2 * rho)
    tmach = 1 / (0.7 * mach**2) if mach != 0 else 0.0
    ca, sa = np.cos(alpha_deg * DEG), np.sin(alpha_deg * DEG)
    s1, s2, s3, s4, s5 = (v[:-1] for v in (w.s1, w.s2, w.s3, w.s4, w.s5))
    x = w.x[:-1]
    cpi = 1 - (1 + s1) ** 2 / (1 + s2**2)
    bo = 1 - mach**2 * (1 - mach * cpi)
    if np.any(bo < 0):
        return None
    bo = np.sqrt(bo)
    root = np.sqrt((1 - x) / x)
    vu = (ca * (1 + s1 / bo + s4 / beta) + sa / beta * (1 + s3 / bo) * root) / np.sqrt(1 + ((s2 + s5) / bo) ** 2)
    vl = (ca * (1 + s1 / bo - s4 / beta) - sa / beta * (1 + s3 / bo) * root) / np.sqrt(1 + ((s2 - s5) / bo) ** 2)
    if mach == 0:
        cpu, cpl = 1 - vu**2, 1 - vl**2
    else:
        du, dl = 1 + 0.2 * mach**2 * (1 - vu**2), 1 + 0.2 * mach**2 * (1 - vl**2)
        if np.any(du < 0) or np.any(dl < 0):
            return None
        cpu, cpl = tmach * (du**3.5 - 1), tmach * (dl**3.5 - 1)
    v_le = sa * (1 + w.s3[-1]) / (0.5 * a0) if a0 != 0 else 0.0
    if 1 + 0.2 * mach**2 * (1 - (v_le / beta) ** 2) < 0:
        return None
    half_sin = np.sin(w.theta[:-1]) / 2
    cl = np.sum(-(cpu - cpl) * half_sin) * np.pi / (ca * n)
    cm = np.sum((cpu - cpl) * (x - 0.25) * half_sin) * np.pi / n
    return _Pressure(float(cl), float(cm), np.append(vu, v_le))


def trailing_edge_parameter(w: _Weber) -> float:
    """tan(phi_TE / 2) as the Fortran takes it (SLOPE): ((y(x6) + y(x7))/2 - y(x2)) / 0.089272624.

    USAF DATCOM's trailing-edge angle parameter, tan(phi'_TE/2) = (y_90 - y_99)/0.09
    (half thickness at 90 % and 99 % chord), evaluated on Weber stations 2, 6
    and 7 (x = 0.9904, 0.9157, 0.8865).
    """
    return float(((w.zt[5] + w.zt[6]) / 2 - w.zt[1]) / 0.089272624)


def viscous_factor(w: _Weber, reynolds: float) -> float:
    """Empirical lift-slope factor of the Fortran (SLOPE), from the TE angle parameter.

    phi_TE = ((y(x6) + y(x7))/2 - y(x2))/0.089272624 on the Weber stations;
    K = 1 - ln(Re/1e5)^(2.5 phi - 1) (0.232 + 1.785 phi - 2.95 phi^2), K >= 0.6896;
    Re is held at 2.7182e5 or more.
    """
    ren = max(reynolds, 2.7182e5)
    phi = trailing_edge_parameter(w)
    con = 1 - np.log(ren / 1e5) ** (-1 + 5 * phi / 2) * (0.232 + 1.785 * phi - 2.950 * phi**2)
    return float(max(con, 0.6896))


def _slope(w, rho, alpha0, mach, reynolds):
    """Iterate the zero-lift angle, then cl_alpha [1/deg], x_ac and cm0 (SLOPE)."""
    for _ in range(50):
        p1 = _weber_pressure(w, rho, alpha0, mach)
        p2 = _weber_pressure(w, rho, alpha0 + 1.0, mach)
        if p1 is None or p2 is None:
            return None
        if abs(p1.cl) <= 0.001:
            break
        alpha0 = alpha0 - p1.cl / (p2.cl - p1.cl)
    con = viscous_factor(w, reynolds)
    cla = (p2.cl - p1.cl) * con * 1.05
    xac = 0.25 - (p2.cm - p1.cm) / cla
    return alpha0, cla, xac, p1.cm, con, p2, alpha0 + 1.0


def _crest_critical(w: _Weber, p2: _Pressure, alpha_deg: float, cla: float, con: float):
    """Crest-critical Mach, its chord position and the cl_alpha held beyond it (SLOPE 1100-1150)."""
    xi = w.x[:-1][::-1]
    slope = (w.s2 + w.s5)[:-1][::-1]
    stc = np.sin(alpha_deg * DEG) / np.cos(alpha_deg * DEG)
    k = int(np.argmax(stc > slope)) if np.any(stc > slope) else len(xi) - 1
    k = max(k, 1)
    xc = (stc - slope[k]) / (slope[k - 1] - slope[k]) * (xi[k - 1] - xi[k]) + xi[k]
    xs, vu = w.x[:-1], p2.v_upper[:-1]
    m = int(np.argmax(xc > xs)) if np.any(xc > xs) else len(xs) - 1
    m = max(m, 1)
    vov = (xc - xs[m]) / (xs[m - 1] - xs[m]) * (vu[m - 1] - vu[m]) + vu[m]
    cp = 1 - vov**2
    mcc = 1 / (1.023 - 0.9507 * cp - 0.4140 * cp**2 - 0.1506 * cp**3 - 0.0212 * cp**4)
    bcc = np.sqrt(1 - mcc**2) if mcc < 1 else 0.0
    clcc = abs(cla) / (bcc - mcc**2 / (1 + bcc) * abs(cla) / 2) * con
    return float(mcc), float(xc), float(clcc)


def section_characteristics(section: Section, *, machs=(), reynolds: float | None = None,
                            thickness_ratio: float | None = None) -> SectionCharacteristics:
    """Everything the Fortran's section page prints, for ``section``.

    ``machs``: Mach numbers for the lift slope and x_ac (each < 1);
    ``reynolds``: Reynolds number of the section, which the Fortran takes as
    RNNUB times :func:`section_reference_chord` in feet, used by the viscous
    factor at M > 0 (1e6 at M = 0, as the Fortran); below 10 it is ignored; ``thickness_ratio`` overrides t/c (deck ``TOVC``).
    Reference: Fortran THEORY (see module docstring).
    """
    rho = leading_edge_radius(section)
    w = _weber_terms(section, rho)
    ai, a0, cli, _ = thin_airfoil_angles(w)
    if section.design_cl is not None:
        ai, a0, cli = section.ideal_angle_deg, section.zero_lift_angle_deg, section.design_cl
    base = _slope(w, rho, a0, 0.0, 1e6)
    if base is None:
        raise ValueError(f"Weber analysis failed for {section.name} at M = 0")
    a0, cla0, _, cm0, con, p2, alpha2 = base
    mcc, xc, clcc = _crest_critical(w, p2, alpha2, cla0, con)
    slopes = []
    for mach in machs:
        if mach >= mcc:
            slopes.append(MachSlope(mach, clcc, None, True))
            continue
        ren = reynolds if reynolds is not None and reynolds >= 10 else 1e6
        res = _slope(w, rho, a0, float(mach), ren)
        slopes.append(MachSlope(mach, None, None) if res is None else MachSlope(mach, res[1], res[2]))
    tmax = thickness_ratio
    if tmax is None:
        rule = section.designation.thickness if section.designation is not None else None
        tmax = rule if rule is not None else section.thickness_ratio
    return SectionCharacteristics(
        name=section.name, ideal_angle_deg=ai, zero_lift_angle_deg=a0, ideal_lift_coefficient=cli,
        cm0=cm0, lift_slope_m0=cla0, le_radius=rho, thickness_ratio=tmax,
        delta_y_percent=delta_y_percent(section), crest_critical_mach=mcc,
        crest_critical_position=xc, crest_critical_lift_slope=clcc, mach_slopes=tuple(slopes),
        trailing_edge_angle_deg=float(2 * np.degrees(np.arctan(trailing_edge_parameter(w)))))


def section_reference_chord(*, root_chord: float, tip_chord: float, semi_span: float,
                            exposed_semi_span: float, break_chord: float | None = None,
                            outboard_semi_span: float | None = None) -> float:
    """Chord on which the section module bases its Reynolds number (Fortran SECI).

    The area-weighted mean aerodynamic chord of the exposed inboard panel
    (from the exposed root chord to the break) and the outboard panel, from
    the planform card (CHRDR, CHRDTP, SSPN, SSPNE, CHRDBP, SSPNOP) [length];
    the Reynolds number is then RNNUB times this chord.
    """
    if outboard_semi_span is None or outboard_semi_span <= 0:
        break_chord, outboard_semi_span = tip_chord, 0.0
    taper = break_chord / root_chord
    exposed_root = root_chord * (taper + (1 - taper) * (exposed_semi_span - outboard_semi_span)
                                 / (semi_span - outboard_semi_span))
    t_in = break_chord / exposed_root
    t_out = tip_chord / break_chord if break_chord else 0.0
    mac_in = 2 * exposed_root * (1 + t_in + t_in**2) / (3 * (1 + t_in))
    mac_out = 2 * break_chord * (1 + t_out + t_out**2) / (3 * (1 + t_out))
    area_in = (semi_span - outboard_semi_span) * exposed_root * (1 + t_in)
    area_out = outboard_semi_span * break_chord * (1 + t_out)
    return (mac_in * area_in + mac_out * area_out) / (area_in + area_out)


_CAMBER_POSITIONS = (0.15, 0.30, 0.40, 0.50)


def section_clmax(section: Section, *, reynolds=(), delta_y: float | None = None) -> tuple[float, ...]:
    """Section maximum lift coefficient per Reynolds number, as Fortran MAXCL computes it.

    clmax = base(Delta-y, x_t) + d_camber(Delta-y, camber, x_camber)
    + d_thickness_position(Delta-y, x_t) + d_Reynolds(Delta-y, Re): USAF DATCOM
    sec. 4.1.1.4 charts as digitized in the Fortran (charts ``section_clmax_*``;
    linear interpolation, end values held). The camber terms apply only to a
    cambered section, the thickness-position term only when x_t != 0.30 c.
    A Reynolds number below 1 is taken as 9e6 (the base charts' own).
    ERRATA: the Fortran also reads a Delta-y increment (DATA EVAL62) but never
    adds it; not applied here either. Validity: subsonic, low speed.
    """
    dy = delta_y_percent(section) if delta_y is None else delta_y
    xt = section.thickness_position
    if abs(xt - 0.3) <= 1e-5:
        xt = 0.3
    base = float(load_chart("section_clmax_base")(dy, p=xt))
    d1 = d2 = 0.0
    if section.max_camber > 1e-30:
        d1 = _camber_increment(dy, section.max_camber, section.camber_position)
        if xt != 0.30:
            d2 = float(load_chart("section_clmax_thickness_position")(dy, p=xt))
    out = []
    for rn in (reynolds if len(reynolds) else (0.0,)):
        rn = 9.0e6 if rn < 1.0 else rn
        out.append(base + d1 + d2 + float(load_chart("section_clmax_reynolds")(dy, p=rn)))
    return tuple(out)


def _camber_increment(dy: float, camber: float, position: float) -> float:
    values = [float(load_chart(f"section_clmax_camber_x{round(xc * 100):03d}")(dy, p=camber))
              for xc in _CAMBER_POSITIONS]
    return float(np.interp(position, _CAMBER_POSITIONS, values))


def last_mach_zero_lift_angle(section: Section, machs_reynolds, slopes, start_deg: float) -> float:
    """The zero-lift angle [deg] the section module leaves for the wing
    methods (WGIN(10)): routine SLOPE iterates it (|cl| <= 0.001) at each
    Mach number below the crest-critical one, each iteration starting from
    the previous Mach number's result, and the last one stays for every
    flight point (the section page prints the M = 0 value ``start_deg``).
    ``machs_reynolds``: (Mach, section Reynolds number) pairs in the order
    of the flight points (below 10 the module takes 1e6); ``slopes``: their
    ``MachSlope`` from ``section_characteristics`` (a Mach number beyond the
    crest-critical one or without a slope is skipped). Checked on the
    Fortran's DUMP of gen_wing_004 (NACA 13015, M 0.11 and 0.55: WGIN(10) =
    -0.5025, printed -0.54035)."""
    rho = leading_edge_radius(section)
    terms = _weber_terms(section, rho)
    alpha0 = start_deg
    for (mach, reynolds), slope in zip(machs_reynolds, slopes):
        if slope.beyond_crest_critical or slope.lift_slope is None:
            continue
        result = _slope(terms, rho, alpha0, float(mach), reynolds if reynolds >= 10 else 1e6)
        if result is not None:
            alpha0 = result[0]
    return float(alpha0)
