"""cranes.hydro.rao: mass matrices against closed forms and the assembly; the time domain's steady amplitudes in
regular waves against the frequency-domain response (the model's simple hydrodynamics; the BEM model's
comparison is the waves study's)."""
import math
import warnings
from dataclasses import replace

import numpy as np
import pytest

import cranes
from cranes.hydro import rao
from cranes.hydro import waves


def test_rigid_mass_matrix_closed_form():
    # a point mass m at r: the moment of inertia about O is m (|r|^2 I - r r^T), the coupling m S(r)
    m, r = 2.0, np.array([0.3, -0.2, 0.5])
    M = rao.rigid_mass_matrix(m, r, np.zeros((3, 3)))
    assert np.allclose(M[3:, 3:], m * (r @ r * np.eye(3) - np.outer(r, r)))
    assert np.allclose(M[3:, :3], m * rao.skew(r)) and np.allclose(M, M.T)
    # kinetic energy of a rigid motion equals 1/2 m |v_P|^2 of the point
    v = np.array([0.1, 0.4, -0.3, 0.2, -0.7, 0.5])
    vp = v[:3] + np.cross(v[3:], r)
    assert 0.5 * v @ M @ v == pytest.approx(0.5 * m * vp @ vp, rel=1e-12)


def test_vessel_mass_matches_assembly():
    sc = cranes.load_scenario_file(cranes.example_path("moored_1200"))
    m = cranes.build(sc)
    hs = m.hydrostatics("crane_1200")
    b = sc.barge("crane_1200")
    M = rao.vessel_mass_matrix(b, sc.water_density)
    assert M[0, 0] == pytest.approx(hs.mass, rel=1e-12)
    # the centre of gravity at KG above the keel, on the centreline at midship: M[3:, :3] = m S(G - O)
    g = np.array([0.0, 0.0, b.hull.kg - b.hull.draft])
    assert np.allclose(M[3:, :3], hs.mass * rao.skew(g), atol=1e-9 * hs.mass)
    # inertia about G: the assembly's vessel inertia (its diagonal)
    i_g = M[3:, 3:] - hs.mass * (g @ g * np.eye(3) - np.outer(g, g))
    assert np.allclose(np.diag(i_g), hs.vessel_inertia, rtol=1e-10)


def _steady_amplitude(t, y, w):
    G = np.column_stack([np.cos(w * t), np.sin(w * t), np.ones_like(t)])
    c = np.linalg.lstsq(G, y, rcond=None)[0]
    return math.hypot(c[0], c[1])


@pytest.mark.parametrize("heading_deg, period", [(0.0, 1.2), (90.0, 1.5)])
def test_time_domain_amplitudes_match_rao_simple_hydrodynamics(heading_deg, period):
    """moored 1200-ton crane, 1 cm regular waves near its pitch (1.29 s) and roll (1.82 s) peaks: the
    amplitudes of every excited motion within 2 %."""
    sc = cranes.load_scenario_file(cranes.example_path("moored_1200"))
    H, w = 0.01, 2 * math.pi / period
    sc = replace(sc, waves=waves.RegularWave(H, period, math.radians(heading_deg), ramp=5 * period, depth=3.2,
                                             drift="none"))      # first order only (drift: test_drift.py)
    m = cranes.build(sc)
    m.equilibrium()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", cranes.CraneWarning)
        r = m.simulate(36.0, 0.01)
    sel = r.time >= 36.0 - 10 * period
    td = np.array([_steady_amplitude(r.time[sel], r.motion[0][sel, j], w) for j in range(6)]) / (H / 2)
    fd = rao.model_rao(m, "crane_1200", math.radians(heading_deg), [w]).amplitude()[0]
    for j in range(6):
        peak = fd[:3].max() if j < 3 else fd[3:].max()
        if fd[j] > 0.02 * peak:
            assert td[j] == pytest.approx(fd[j], rel=0.02), (j, td[j], fd[j])
        else:                                # a motion the waves hardly excite stays small in both
            assert td[j] < 0.05 * peak, (j, td[j], fd[j])


def test_rao_static_limit():
    """omega -> 0: xi = (C + K_m)^-1 X; in heave X -> rho g A_wp (Froude-Krylov of a long wave) so xi_3 -> 1."""
    sc = cranes.load_scenario_file(cranes.example_path("moored_1200"))
    m = cranes.build(sc)
    m.equilibrium()
    r = rao.model_rao(m, "crane_1200", 0.0, [0.3])
    assert abs(r.xi[0, 2]) == pytest.approx(1.0, abs=0.05)


def test_excitation_interpolation_on_the_database_grid_and_mirror():
    from cranes.hydro import bem

    coefs = bem.coefficients(bem.load_database(rao.SHIPPED_BEM / "crane_1200.nc"))
    w, b = coefs.omega, coefs.headings
    i, j = 7, 4
    x = rao.excitation_at(coefs, [w[i], w[i], w[i]], [b[j], 2 * math.pi - b[j], -b[j]])
    assert np.allclose(x[0], coefs.excitation[i, j], rtol=1e-12)
    mirror = np.array([1, -1, 1, -1, 1, -1])
    assert np.allclose(x[1], coefs.excitation[i, j] * mirror, rtol=1e-12) and np.allclose(x[2], x[1])
    # between frequencies: a cubic spline (scipy's, not-a-knot) over the database's frequencies of X relative to the
    # incident wave at a point d along the wave direction (issue 25; cranes.hydro.excitation_table), re-phased with
    # the target's k
    from scipy.interpolate import CubicSpline

    from cranes.hydro import excitation_table as et

    wm = 0.5 * (w[i] + w[i + 1])
    mid = rao.excitation_at(coefs, [wm], [b[j]])[0]
    v = dict(coefs.vertices)["crane_1200"]
    k = waves.wavenumber(np.array([w[i], w[i + 1], wm]), coefs.water_depth, coefs.gravity)
    d = et.reference_points(w, coefs.excitation, k_table=waves.wavenumber(w, coefs.water_depth, coefs.gravity),
                            d_lead=et.leading_edge(v, b))[j]
    k_all = waves.wavenumber(w, coefs.water_depth, coefs.gravity)
    rel = CubicSpline(w, coefs.excitation[:, j] * np.exp(-1j * k_all[:, None] * d[None]), axis=0)(wm)
    assert np.allclose(mid, rel * np.exp(1j * k[2] * d), rtol=1e-12)
    assert np.all(rao.excitation_at(coefs, [w[-1] * 1.01], [0.0]) == 0)


def test_phasor_steps_match_the_exponential():
    sea = waves.IrregularWave(hs=0.03, tp=1.1, seed=2, n_components=300, ramp=2.0)
    c = waves.components(sea)
    ph = waves.Phasor(c)
    for k in range(2500):
        t = 0.01 * k
        r, e = ph.at(t)
    assert np.abs(e - np.exp(-1j * c.omega * t)).max() < 1e-9
    assert r == 1.0 and ph.at(1.0)[0] == pytest.approx(waves.ramp(1.0, 2.0))
