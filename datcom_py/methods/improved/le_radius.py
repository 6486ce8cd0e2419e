"""Leading-edge radius from a direct least-squares ellipse fit to the nose.

Reference: thesis (shared/seed) sec. 0.4 E.2, eqs 0.22-0.34: fit the conic
a1 x^2 + a2 xy + a3 y^2 + a4 x + a5 y + a6 = 0 to contour points around the
leading edge under the ellipse constraint 4 a1 a3 - a2^2 = 1 (Fitzgibbon,
Pilu & Fisher 1999), in the numerically stable partitioned form of Halir &
Flusser (1998): M1 = C1^-1 (S1 - S2 S3^-1 S2^T), the eigenvector of M1 with
4 a1 a3 - a2^2 > 0 gives (a1, a2, a3), and (a4, a5, a6) = -S3^-1 S2^T (a1, a2, a3).
The radius is the radius of curvature R = (1 + y'^2)^(3/2) / |y''| (eq. 0.22)
of the fitted ellipse at its nose vertex: R = q^2 / p with p the semi-axis
that points along the chord and q the other one.

Default point set (thesis): the leading-edge point plus 5 points on each
surface, 11 in all. From a coordinate file or deck arrays these are the first
5 points after the leading edge on each surface, as given. For a designation
the thesis does not say where its points lie; here they are taken on the
thickness form at x = x_max (k/5)^2, k = 1..5, x_max = 1e-4 (even steps of
arc length round the nose). The result depends on that choice: with points
out to 1e-3 c or 1e-2 c the fit gives 1 % or 3.5 % less on a 4-digit
section (see ``radius_sensitivity`` and ``datcom-py validate --case le-radius``).
Units: fractions of the chord. Validity: round-nosed sections (the fit has
no meaning for a sharp leading edge).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from datcom_py.errors import DatcomError
from datcom_py.geometry import naca_six
from datcom_py.geometry import naca_classical as nc
from datcom_py.geometry.airfoils import Designation, parse_designation, read_coordinate_file


@dataclass(frozen=True)
class EllipseFit:
    """A fitted nose ellipse: conic coefficients, centre, semi-axes, radius [x/c]."""

    coefficients: np.ndarray
    center: tuple[float, float]
    semi_axis_chordwise: float
    semi_axis_normal: float
    angle_rad: float
    radius: float
    x_points: np.ndarray
    y_points: np.ndarray

    def outline(self, count: int = 200) -> tuple[np.ndarray, np.ndarray]:
        """Points on the fitted ellipse (for plots)."""
        t = np.linspace(0, 2 * np.pi, count)
        p, q, a = self.semi_axis_chordwise, self.semi_axis_normal, self.angle_rad
        x = self.center[0] + p * np.cos(t) * np.cos(a) - q * np.sin(t) * np.sin(a)
        y = self.center[1] + p * np.cos(t) * np.sin(a) + q * np.sin(t) * np.cos(a)
        return x, y


def fit_ellipse(x, y) -> np.ndarray:
    """Direct least-squares ellipse (Halir & Flusser 1998; thesis eqs 0.32-0.34).

    Returns (a1..a6) of a1 x^2 + a2 xy + a3 y^2 + a4 x + a5 y + a6 = 0 for the
    points as given. The points are shifted and scaled internally to keep the
    scatter matrix well conditioned; the result is mapped back.
    """
    x, y = np.asarray(x, float), np.asarray(y, float)
    if len(x) < 5:
        raise DatcomError("an ellipse fit needs at least 5 points")
    mx, my = x.mean(), y.mean()
    s = max(np.ptp(x), np.ptp(y)) or 1.0
    u, v = (x - mx) / s, (y - my) / s
    d1 = np.column_stack([u * u, u * v, v * v])  # quadratic part, eq. 0.32
    d2 = np.column_stack([u, v, np.ones_like(u)])  # linear part
    s1, s2, s3 = d1.T @ d1, d1.T @ d2, d2.T @ d2  # eq. 0.33
    try:
        t = -np.linalg.solve(s3, s2.T)
    except np.linalg.LinAlgError as exc:  # the points lie on a line (a section of zero thickness)
        raise DatcomError("no ellipse fits these points (they lie on a line)") from exc
    m = s1 + s2 @ t
    c1_inv = np.array([[0.0, 0.0, 0.5], [0.0, -1.0, 0.0], [0.5, 0.0, 0.0]])
    try:
        vals, vecs = np.linalg.eig(c1_inv @ m)  # eq. 0.34
    except np.linalg.LinAlgError as exc:  # the eigenvalues do not converge
        raise DatcomError("no ellipse fits these points (no eigenvector)") from exc
    vecs = np.real(vecs)
    cond = 4 * vecs[0] * vecs[2] - vecs[1] ** 2
    if not np.any(cond > 0):
        raise DatcomError("no ellipse fits these points")
    a = vecs[:, int(np.argmax(cond))]
    A, B, C = a
    D, E, F = t @ a
    # back from (u, v) = ((x - mx)/s, (y - my)/s) to (x, y)
    k = 1.0 / s
    A2, B2, C2 = A * k * k, B * k * k, C * k * k
    D2 = D * k - 2 * A2 * mx - B2 * my
    E2 = E * k - 2 * C2 * my - B2 * mx
    F2 = F + A2 * mx * mx + B2 * mx * my + C2 * my * my - D * k * mx - E * k * my
    return np.array([A2, B2, C2, D2, E2, F2])


def ellipse_geometry(coef: np.ndarray, x, y) -> EllipseFit:
    """Centre, semi-axes and nose radius of the conic ``coef`` (eq. 0.22 at the vertex)."""
    A, B, C, D, E, F = coef
    xc, yc = np.linalg.solve([[2 * A, B], [B, 2 * C]], [-D, -E])
    fc = A * xc * xc + B * xc * yc + C * yc * yc + D * xc + E * yc + F
    lam, vec = np.linalg.eigh(np.array([[A, B / 2], [B / 2, C]]))
    axes = np.sqrt(-fc / lam)
    along = int(np.argmax(np.abs(vec[0])))  # the axis closest to the chord line
    p, q = float(axes[along]), float(axes[1 - along])
    angle = float(np.arctan2(vec[1, along], vec[0, along]))
    if angle > np.pi / 2:
        angle -= np.pi
    elif angle < -np.pi / 2:
        angle += np.pi
    return EllipseFit(coef, (float(xc), float(yc)), p, q, angle, q * q / p,
                      np.asarray(x, float), np.asarray(y, float))


def nose_points(x_upper, y_upper, x_lower, y_lower, *, per_surface: int = 5,
                x_max: float | None = None) -> tuple[np.ndarray, np.ndarray]:
    """The leading-edge point and the first ``per_surface`` points of each surface.

    Surfaces are ordered from the leading edge; the leading-edge point is the
    first point of the upper surface. With ``x_max``, only points with
    x <= x_max count (then fewer than ``per_surface`` may be used).
    """
    xu, yu, xl, yl = (np.asarray(a, float) for a in (x_upper, y_upper, x_lower, y_lower))
    le = (xu[0], yu[0])

    def pick(xs, ys):
        keep = np.arange(1, len(xs))
        if x_max is not None:
            keep = keep[xs[keep] <= x_max]
        keep = keep[:per_surface]
        return xs[keep], ys[keep]
    pu, pl = pick(xu, yu), pick(xl, yl)
    return np.concatenate([[le[0]], pu[0], pl[0]]), np.concatenate([[le[1]], pu[1], pl[1]])


def le_radius_from_contour(x_upper, y_upper, x_lower, y_lower, *, per_surface: int = 5,
                           x_max: float | None = None) -> EllipseFit:
    """Improved r_LE/c of a contour (thesis sec. 0.4 E.2): fit and radius at the nose."""
    x, y = nose_points(x_upper, y_upper, x_lower, y_lower, per_surface=per_surface, x_max=x_max)
    return ellipse_geometry(fit_ellipse(x, y), x, y)


DEFAULT_X_MAX = 1.0e-4


def designation_nose_stations(per_surface: int = 5, x_max: float = DEFAULT_X_MAX) -> np.ndarray:
    """Stations x_k = x_max (k/n)^2, k = 1..n: about even steps of arc length round the nose."""
    return x_max * (np.arange(1, per_surface + 1) / per_surface) ** 2


def le_radius_from_designation(designation, *, per_surface: int = 5,
                               x_max: float = DEFAULT_X_MAX) -> EllipseFit:
    """Improved r_LE/c of a NACA designation: the fit to its thickness form at the nose.

    The leading-edge radius of a NACA section is defined on its thickness
    form, the circle being centred on the tangent to the mean line (Abbott &
    von Doenhoff 1959, sec. 6.4); so the fit takes the points (x, +-y_t(x)),
    x from :func:`designation_nose_stations`. 4- and 5-digit: the exact
    thickness polynomial. 6- and 6A-series: the exact thickness form of the
    family by Theodorsen's mapping (``geometry.naca_six``; NACA Report 824).
    ERRATA (Abbott & von Doenhoff Appendix I): the leading-edge radii printed
    there for the 63- and 65-series forms (e.g. 0.770 %c for 63-010, 0.687 %c
    for 65-010) exceed the nose curvature of the very forms they tabulate
    (0.722 and 0.627 %c; PDAS recomputes 0.721 and 0.624), so the fit here
    is 6-9 % below those printed values; the 64- and 66-series agree.
    A 6A family without published mapping functions (66A) keeps the
    Fortran's approximate form (``naca_classical.six_series_thickness``).
    """
    des = designation if isinstance(designation, Designation) else parse_designation(designation)
    xs = designation_nose_stations(per_surface, x_max)
    if des.series in ("4", "5"):
        yt = nc.four_digit_thickness(xs, des.thickness)
    elif naca_six.has_form(des.family, des.a_series):
        yt = naca_six.thickness_form(naca_six.family_key(des.family, des.a_series), des.thickness, xs)
    else:  # e.g. 66A: no published mapping functions; the Fortran's approximate form
        yt = nc.six_series_thickness(xs, xs.astype(np.float32), des)
    zero = np.zeros(1)
    return le_radius_from_contour(np.concatenate([zero, xs]), np.concatenate([zero, yt]),
                                  np.concatenate([zero, xs]), np.concatenate([zero, -yt]),
                                  per_surface=per_surface)


def le_radius_from_file(path, *, per_surface: int = 5, x_max: float | None = None) -> EllipseFit:
    """Improved r_LE/c from a coordinate file (Selig or Lednicer ``.dat``), thesis method.

    The fit takes the file's leading-edge point and its first ``per_surface``
    points on each surface, as they are (camber included).
    """
    c = read_coordinate_file(path)
    return le_radius_from_contour(c.x_upper, c.y_upper, c.x_lower, c.y_lower,
                                  per_surface=per_surface, x_max=x_max)


def le_radius_from_arrays(x, upper, lower, *, per_surface: int = 5,
                          x_max: float | None = None) -> EllipseFit:
    """Improved r_LE/c from deck arrays XCORD, YUPPER, YLOWER (same stations both sides)."""
    return le_radius_from_contour(x, upper, x, lower, per_surface=per_surface, x_max=x_max)


def radius_sensitivity(fit, per_surface=(3, 4, 5, 6, 8), x_max=(None,)) -> list[tuple[int, float | None, float]]:
    """(points per surface, chord range, radius) for each combination.

    ``fit`` is a callable taking ``per_surface=`` and ``x_max=`` (e.g. a
    ``functools.partial`` of one of the ``le_radius_from_*`` functions);
    combinations that admit no ellipse give NaN.
    """
    rows = []
    for n in per_surface:
        for xm in x_max:
            kwargs = {"per_surface": n} if xm is None else {"per_surface": n, "x_max": xm}
            try:
                rows.append((n, xm, fit(**kwargs).radius))
            except DatcomError:  # no ellipse fits (fit_ellipse says so, a singular system too)
                rows.append((n, xm, float("nan")))
    return rows
