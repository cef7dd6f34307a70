"""cranes.hydro.excitation_table: the excitation between database frequencies (issue 25 item 1).

The reference data: the shipped 1200-ton database (validation/data/bem/crane_1200.nc) and the same mesh solved
by Capytaine at frequencies between its grid points (crane_1200_midpoints.nc, make_midpoints.py): values this
code did not produce. Tolerances: the interpolation error bound is the leave-one-out error of the database's
own grid (the module docstring); the magnitude at 8.976 rad/s within that bound of the solved value.
"""
import math

import numpy as np
import pytest

from cranes.hydro import bem, rao, waves
from cranes.hydro import excitation_table as et

DATA = rao.SHIPPED_BEM
BAND = 2 * math.pi / 0.5           # rad/s: the waves' cut-off at model scale (shortest period 0.5 s)


@pytest.fixture(scope="module")
def shipped():
    return bem.coefficients(bem.load_database(DATA / "crane_1200.nc"))


@pytest.fixture(scope="module")
def midpoints():
    return bem.coefficients(bem.load_database(DATA / "crane_1200_midpoints.nc"))


def _loo(c):
    return et.excitation_leave_one_out(c, "crane_1200")


def test_leading_edge_of_a_box():
    v = np.array([[sx * 2.0, sy * 0.5, z] for sx in (-1, 1) for sy in (-1, 1) for z in (0.0, -0.1)])
    d = et.leading_edge(v, np.radians([0.0, 90.0, 180.0, 45.0]))
    assert d == pytest.approx([-2.0, -0.5, -2.0, -2.5 / math.sqrt(2)], rel=1e-12)


def test_a_pure_travel_time_is_interpolated_exactly():
    """X = c(omega) e^{i k d0} with c linear in omega (a force at a point d0 along the wave): the reference point
    chosen by the leave-one-out errors is d0, and X is exact between the grid points, where the complex-linear
    interpolation loses magnitude (the cause of issue 25)."""
    w = np.linspace(4.0, 12.0, 11)
    k = waves.wavenumber(w, 3.2, 9.81)
    d_lead = np.array([-1.0, -0.45])
    d0 = np.array([[-1.0] * 6, [-0.45 * 0.625] * 6])              # the up-wave end; 5/8 of the way there
    c = (1000.0 + 50.0 * w)[:, None, None] * np.ones((1, 2, 6))
    table = c * np.exp(1j * k[:, None, None] * d0[None])
    d = et.reference_points(w, table, k_table=k, d_lead=d_lead)
    assert d == pytest.approx(d0, abs=1e-12)
    wm = 0.5 * (w[3] + w[4])
    km = waves.wavenumber(np.array([wm, wm]), 3.2, 9.81)
    x = et.interpolate(w, np.array([0.0, math.pi / 2]), table, [wm, wm], [0.0, math.pi / 2], k_table=k, d_table=d,
                       k=km)
    exact = (1000.0 + 50.0 * wm) * np.exp(1j * km[:, None] * d0)
    assert x == pytest.approx(exact, rel=1e-12)
    old = 0.5 * (table[3, 0, 0] + table[4, 0, 0])
    assert abs(old) < 0.9 * (1000.0 + 50.0 * wm)          # what the complex-linear interpolation gives


def test_reference_point_minimises_the_leave_one_out_errors(shipped):
    """reference_points against a brute-force search over the candidates for a few (heading, mode) pairs."""
    k = et.table_wavenumbers(shipped)
    dl = et.leading_edge(dict(shipped.vertices)["crane_1200"], shipped.headings)
    d = et.reference_points(shipped.omega, shipped.excitation, k_table=k, d_lead=dl)
    w, x = shipped.omega, shipped.excitation
    f = (w[1:-1] - w[:-2]) / (w[2:] - w[:-2])
    for bi, dof in ((0, 2), (6, 3), (3, 5), (12, 0)):
        scale = np.abs(x[1:-1, :, dof]).max(axis=1)
        def cost(dd):
            rel = x[:, bi, dof] * np.exp(-1j * k * dd)
            e = np.abs(((1 - f) * rel[:-2] + f * rel[2:]) * np.exp(1j * k[1:-1] * dd) - x[1:-1, bi, dof])
            return np.sum((e / scale) ** 2)
        costs = [cost(a * dl[bi]) for a in et.REFERENCE_FRACTIONS]
        assert cost(d[bi, dof]) == pytest.approx(min(costs), rel=1e-12)


def test_issue25_reproducer_keeps_the_magnitude(shipped, midpoints):
    """Head-sea heave at T = 0.7 s (8.976 rad/s): 1955.7 N/m at 8.8 and 1915.2 at 9.6 rad/s; the complex-linear
    interpolation gave 1599.3. Against the solved value at 8.976 rad/s."""
    j = int(np.argmin(np.abs(midpoints.omega - 2 * math.pi / 0.7)))
    solved = midpoints.excitation[j, 0, 2]
    x = rao.excitation_at(shipped, [midpoints.omega[j]], [0.0])[0, 2]
    bound = _loo(shipped).interval_bound([midpoints.omega[j]])[0, 2]
    scale = np.abs(midpoints.excitation[j, :, 2]).max()
    assert abs(x - solved) / scale <= bound
    assert abs(abs(x) - abs(solved)) / abs(solved) < 0.03         # measured 1.8 % (1940.6 vs 1906.5)
    assert 1900.0 < abs(x) < 1960.0


def test_interpolation_error_between_grid_points_is_within_the_leave_one_out_bound(shipped, midpoints):
    """At every solved midpoint, heading and mode: |interpolated - solved| / (the mode's largest |X| over the
    headings there) <= the leave-one-out error of the two grid points around it."""
    loo = _loo(shipped)
    n_w, n_b = midpoints.omega.size, midpoints.headings.size
    om = np.repeat(midpoints.omega, n_b)
    hd = np.tile(midpoints.headings, n_w)
    x = rao.excitation_at(shipped, om, hd).reshape(n_w, n_b, 6)
    solved = midpoints.excitation
    scale = np.abs(solved).max(axis=1, keepdims=True)
    err = np.abs(x - solved) / np.where(scale > 0, scale, 1.0)
    bound = loo.interval_bound(midpoints.omega)[:, None, :]
    excited = scale > 1e-3 * np.abs(solved).max(axis=(0, 1, 2))     # leave out the numerically zero modes
    excited = np.broadcast_to(excited, err.shape)
    assert np.all(err[excited] <= bound.repeat(n_b, axis=1)[excited])
    # and the new form is never worse than the complex-linear one by more than the bound's margin, and better
    # where it matters: the head-sea heave and pitch above 6 rad/s
    w = shipped.omega
    k = et.table_wavenumbers(shipped)
    hi = midpoints.omega > 6.0
    old = np.empty_like(solved)
    for j, wm in enumerate(midpoints.omega):
        i = min(np.searchsorted(w, wm) - 1, w.size - 2)
        f = (wm - w[i]) / (w[i + 1] - w[i])
        old[j] = (1 - f) * shipped.excitation[i] + f * shipped.excitation[i + 1]
    err_old = np.abs(old - solved) / np.where(scale > 0, scale, 1.0)
    for dof in (2, 4):
        assert err[hi, 0, dof].max() < 0.5 * err_old[hi, 0, dof].max()


def test_leave_one_out_bound_of_the_shipped_database(shipped):
    """The figures the docs quote: per mode, the largest leave-one-out error (twice the grid's step) up to
    8 rad/s and up to the cut-off, for the new and the old interpolation."""
    loo = _loo(shipped)
    new8, new_all = loo.bound(8.0), loo.bound(BAND)
    keep = shipped.omega[1:-1] <= 8.0
    old8 = loo.old[keep].max(axis=(0, 1))
    # heave and pitch (the modes the waves excite most in head seas): new bound at least twice as tight
    assert new8[2] < 0.5 * old8[2] and new8[4] < 0.5 * old8[4]
    assert np.all(np.isfinite(new_all)) and np.all(new_all >= 0)


def test_added_mass_and_damping_leave_one_out(shipped):
    """A and B are real and smooth: their linear interpolation's leave-one-out error up to 8 rad/s is small
    against each diagonal term's peak (so they need no other form)."""
    keep = shipped.omega[1:-1] <= 8.0
    ea = et.matrix_leave_one_out(shipped.omega, shipped.added_mass)[keep]
    eb = et.matrix_leave_one_out(shipped.omega, shipped.damping)[keep]
    assert ea.max() < 0.05 and eb.max() < 0.05


def test_the_spline_in_frequency_is_tighter_where_the_grid_is_fine(shipped, midpoints):
    """Issue 25 item 3: X e^{-i k d} cubic in frequency against the same variable linear in frequency (item 1's
    form, by hand), at the solved midpoints up to 7.4 rad/s (grid steps 0.2 and 0.4 rad/s): measured 0.27 %
    against 1.4 % of the mode's largest |X| over the headings."""
    w, x = shipped.omega, shipped.excitation
    k = et.table_wavenumbers(shipped)
    d = et.reference_points(w, x, k_table=k, d_lead=et.leading_edge(dict(shipped.vertices)["crane_1200"],
                                                                     shipped.headings))
    rel = x * np.exp(-1j * k[:, None, None] * d[None])
    keep = midpoints.omega <= 7.4
    om = midpoints.omega[keep]
    km = waves.wavenumber(om, shipped.water_depth, shipped.gravity)
    i = np.searchsorted(w, om) - 1
    f = ((om - w[i]) / (w[i + 1] - w[i]))[:, None, None]
    linear = ((1 - f) * rel[i] + f * rel[i + 1]) * np.exp(1j * km[:, None, None] * d[None])
    n_b = midpoints.headings.size
    cubic = rao.excitation_at(shipped, np.repeat(om, n_b), np.tile(midpoints.headings, om.size))
    cubic = cubic.reshape(om.size, n_b, 6)
    solved = midpoints.excitation[keep]
    scale = np.abs(solved).max(axis=1, keepdims=True)
    excited = np.broadcast_to(scale > 1e-3 * np.abs(solved).max(), solved.shape)
    e_cubic = (np.abs(cubic - solved) / np.where(scale > 0, scale, 1.0))[excited]
    e_linear = (np.abs(linear - solved) / np.where(scale > 0, scale, 1.0))[excited]
    assert e_cubic.max() < 0.005 and e_linear.max() > 0.01
    assert e_cubic.max() < 0.25 * e_linear.max()
