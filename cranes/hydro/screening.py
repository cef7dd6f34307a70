"""Frequency-domain screening of a scatter diagram (issue 24, item 5): each response's standard deviation,
significant amplitude and most probable maximum (MPM) in every sea state (Hs x Tp x heading) from the linear
transfer functions (RAOs, :mod:`cranes.hydro.rao`) and the wave spectrum (JONSWAP, :mod:`cranes.hydro.waves`).

For a linear response r with transfer function H(omega, beta) per metre of wave amplitude in a sea of one-sided
spectrum S(omega; Hs, Tp) travelling towards beta (DNV-RP-C205 (2010) section 7.4; Newman, *Marine
Hydrodynamics*, 1977, section 6.20):

    S_r(omega) = |H(omega, beta)|^2 S(omega),   m_n = int omega^n S_r d omega,
    sigma = sqrt(m0),   T_z = 2 pi sqrt(m0 / m2)   (the mean zero up-crossing period),
    significant amplitude = 2 sigma,   MPM = sigma sqrt(2 ln N),   N = duration / T_z,

the MPM being the mode of the largest of N Rayleigh-distributed peaks of a narrow-band Gaussian response
about its mean (the static offset is not included: add it where a criterion needs the total). S scales with
Hs^2, so sigma and the MPM scale with Hs and T_z does not depend on it: one integral per (Tp, heading,
response) serves every Hs of the scatter.

:func:`model_transfer` assembles the transfer functions of a built model's barge (its six motions and the
translations of named points) from :func:`cranes.hydro.rao.model_rao`; :func:`screen_scatter` integrates them
over a scatter's spectra; :func:`spectral_statistics` is the integral for any given spectra (checked against
the closed form of a one-degree-of-freedom oscillator in white noise, tests/test_screening.py). With a wind
(:mod:`cranes.hydro.wind_screen`) :func:`model_responses` adds the mean wind's response and the gusts' spectra,
and :func:`screen_scatter` their variance to the waves' in every sea state.
"""
from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numpy as np

from . import waves as wv
from .drag import above_water
from .rao import at_point, model_rao, point_mass_matrix, rigid_mass_matrix, table_radiation
from .wind_screen import WindResponse, gust_coverage, gust_density, hull_item, member_item, object_item, wind_forcing
from ..errors import CraneInputError, CraneWarning, check_number

__all__ = ["SpectralStatistics", "Screen", "spectral_statistics", "screen_scatter", "model_transfer", "DOF_NAMES",
           "Responses", "bar_stiffness", "barge_mass", "coupled_matrices", "coupled_response", "model_responses",
           "COVERAGE"]

DOF_NAMES = ("surge", "sway", "heave", "roll", "pitch", "yaw")
COVERAGE = 0.99
"""Least fraction of a sea state's elevation variance (Hs^2 / 16) the frequency grid must hold before
:func:`screen_scatter` warns that the grid cuts off the spectrum."""


@dataclass(frozen=True)
class SpectralStatistics:
    """Statistics of linear responses in given sea states: ``sigma`` (standard deviation), ``tz`` (mean zero
    up-crossing period, s), ``mpm`` (most probable maximum over ``duration`` s, about the mean), each of shape
    (n_responses, n_seas); units those of the responses."""

    sigma: np.ndarray
    tz: np.ndarray
    mpm: np.ndarray
    duration: float

    @property
    def significant(self) -> np.ndarray:
        """The significant amplitude 2 sigma (the mean of the highest third of the Rayleigh amplitudes)."""
        return 2.0 * self.sigma


def _mpm(sigma, tz, duration):
    with np.errstate(divide="ignore", invalid="ignore"):
        n = np.where(tz > 0, duration / tz, np.inf)
    if np.any(n <= 1.0):
        k = np.unravel_index(np.argmin(n), n.shape)
        raise CraneInputError(f"duration {duration!r} s holds {float(n[k]):.3g} zero up-crossings (T_z "
                              f"{float(tz[k]):.4g} s): too short for a most probable maximum")
    return sigma * np.sqrt(2.0 * np.log(n))


def spectral_statistics(omega, transfer, spectra, duration: float = 10800.0) -> SpectralStatistics:
    """sigma, T_z and MPM of responses with ``transfer`` (n_responses, n_omega) complex (or |H|) at ``omega``
    (n_omega,) rad/s, increasing, in the seas of ``spectra`` (n_seas, n_omega) m^2 s/rad (trapezoidal rule)."""
    w = np.asarray(omega, dtype=float)
    if w.ndim != 1 or w.size < 3 or np.any(np.diff(w) <= 0) or not np.all(np.isfinite(w)) or w[0] < 0:
        raise CraneInputError(f"omega must be 3 or more finite, non-negative, increasing frequencies, got {omega!r}")
    h2 = np.abs(np.asarray(transfer)) ** 2
    s = np.asarray(spectra, dtype=float)
    if h2.ndim != 2 or h2.shape[1] != w.size or s.ndim != 2 or s.shape[1] != w.size:
        raise CraneInputError(f"transfer (n_responses, {w.size}) and spectra (n_seas, {w.size}) must match omega, "
                              f"got {h2.shape} and {s.shape}")
    if not (np.all(np.isfinite(h2)) and np.all(np.isfinite(s)) and np.all(s >= 0)):
        raise CraneInputError("transfer and spectra must be finite, and the spectra non-negative")
    t = check_number("duration", duration, positive=True)
    m0 = np.trapezoid(h2[:, None, :] * s[None, :, :], w, axis=-1)
    m2 = np.trapezoid(h2[:, None, :] * s[None, :, :] * w ** 2, w, axis=-1)
    sigma = np.sqrt(m0)
    with np.errstate(divide="ignore", invalid="ignore"):
        tz = np.where(m2 > 0, 2.0 * math.pi * np.sqrt(m0 / np.where(m2 > 0, m2, 1.0)), 0.0)
    nonzero = sigma > 0
    mpm = np.zeros_like(sigma)
    if nonzero.any():
        mpm[nonzero] = _mpm(sigma[nonzero], tz[nonzero], t)
    return SpectralStatistics(sigma=sigma, tz=tz, mpm=mpm, duration=t)


@dataclass(frozen=True)
class Screen:
    """A scatter diagram screened: ``names`` (n_responses,), ``hs`` (n_hs,) m, ``tp`` (n_tp,) s, ``headings``
    (n_headings,) rad (the direction the waves travel towards, global), ``gamma``, ``duration`` (s); ``sigma``,
    ``tz``, ``mpm`` of shape (n_responses, n_headings, n_tp, n_hs) (``tz`` the same for every Hs);
    ``per_unit_hs``: sigma per metre of Hs (n_responses, n_headings, n_tp), which is what the linear screen
    scales. Units: m (translations), rad (rotations), per response."""

    names: tuple
    hs: np.ndarray
    tp: np.ndarray
    headings: np.ndarray
    gamma: float
    duration: float
    sigma: np.ndarray
    tz: np.ndarray
    mpm: np.ndarray
    per_unit_hs: np.ndarray
    wind: WindResponse | None = None
    wind_m0: np.ndarray | None = None
    wind_m2: np.ndarray | None = None
    wave_m2: np.ndarray | None = None

    @property
    def significant(self) -> np.ndarray:
        """The significant amplitude 2 sigma, (n_responses, n_headings, n_tp, n_hs)."""
        return 2.0 * self.sigma

    @property
    def mean(self) -> np.ndarray:
        """(n_responses, n_headings) the mean wind's response about the calm equilibrium (zeros without wind)."""
        if self.wind is None:
            return np.zeros(self.per_unit_hs.shape[:2])
        return self.wind.mean.T

    def mpm_at(self, response: int, hs) -> np.ndarray:
        """The MPM (n_headings, n_tp) of response number ``response`` at ``hs`` (m; a number or (n_headings, n_tp)):
        the waves' and the gusts' independent Gaussian parts together, m0 = Hs^2 m0_waves + m0_gusts (likewise
        m2, for T_z)."""
        hs = np.broadcast_to(np.asarray(hs, dtype=float), self.per_unit_hs.shape[1:])
        s1 = self.per_unit_hs[response]
        if self.wind is None:
            tz = self.tz[response, ..., 0]
            with np.errstate(divide="ignore", invalid="ignore"):
                return np.where(s1 > 0, hs * s1 * np.sqrt(2.0 * np.log(self.duration / np.where(tz > 0, tz, 1.0))),
                                0.0)
        m0 = hs ** 2 * s1 ** 2 + self.wind_m0[response][:, None]
        m2 = hs ** 2 * self.wave_m2[response] + self.wind_m2[response][:, None]
        with np.errstate(divide="ignore", invalid="ignore"):
            tz = np.where(m2 > 0, 2.0 * math.pi * np.sqrt(m0 / np.where(m2 > 0, m2, 1.0)), np.inf)
            n = self.duration / tz
        return np.where(n > 1.0, np.sqrt(m0) * np.sqrt(2.0 * np.log(np.maximum(n, 1.0))), 0.0)

    @property
    def headings_deg(self) -> np.ndarray:
        return np.degrees(self.headings)

    @property
    def mpm_per_unit_hs(self) -> np.ndarray:
        """The waves' MPM per metre of Hs, (n_responses, n_headings, n_tp) (linear in Hs; without the wind's gusts
        and mean: :meth:`mpm_at` holds them)."""
        if self.wind is None:
            return self.mpm[..., 0] / self.hs[0]
        with np.errstate(divide="ignore", invalid="ignore"):
            tz = np.where(self.wave_m2 > 0, 2.0 * math.pi * self.per_unit_hs / np.sqrt(np.where(self.wave_m2 > 0,
                                                                                             self.wave_m2, 1.0)), 0.0)
        out = np.zeros_like(self.per_unit_hs)
        ok = self.per_unit_hs > 0
        out[ok] = _mpm(self.per_unit_hs[ok], tz[ok], self.duration)
        return out


def _grid(name, values, positive=True) -> np.ndarray:
    a = np.atleast_1d(np.asarray(values, dtype=float))
    if a.ndim != 1 or a.size == 0 or not np.all(np.isfinite(a)) or (positive and np.any(a <= 0)):
        raise CraneInputError(f"{name} must be a non-empty array of finite{' positive' if positive else ''} "
                              f"values, got {values!r}")
    return a


def screen_scatter(omega, transfer, headings, hs, tp, *, names=None, gamma: float = 3.3,
                   duration: float = 10800.0, wind: WindResponse | None = None) -> Screen:
    """Screen the scatter ``hs`` (m) x ``tp`` (s) x ``headings`` (rad) with JONSWAP seas of peak factor
    ``gamma`` over ``duration`` s; ``transfer`` (n_headings, n_responses, n_omega) complex per metre of wave
    amplitude at ``omega`` (rad/s). Warns when the grid holds less than :data:`COVERAGE` of a sea's variance.

    With a ``wind`` (:attr:`Responses.wind`) its gusts add to every sea state (independent of the waves: the
    variances and second moments add; T_z and the MPM follow from the sums, :meth:`Screen.mpm_at`) and its mean
    response is :attr:`Screen.mean`; ``per_unit_hs`` stays the waves' part."""
    w = np.asarray(omega, dtype=float)
    hd = _grid("headings", headings, positive=False)
    h = _grid("hs", hs)
    p = _grid("tp", tp)
    H = np.asarray(transfer)
    if H.ndim != 3 or H.shape[0] != hd.size or H.shape[2] != w.size:
        raise CraneInputError(f"transfer must be (n_headings={hd.size}, n_responses, n_omega={w.size}), got {H.shape}")
    names = tuple(names) if names is not None else tuple(f"r{i}" for i in range(H.shape[1]))
    if len(names) != H.shape[1]:
        raise CraneInputError(f"names must name the {H.shape[1]} responses, got {len(names)}")
    spectra = np.stack([wv.jonswap(w, 1.0, t, gamma) for t in p])            # unit Hs
    held = np.trapezoid(spectra, w, axis=-1) * 16.0
    if np.any(held < COVERAGE):
        k = int(np.argmin(held))
        warnings.warn(f"the frequency grid {w[0]:.4g}..{w[-1]:.4g} rad/s holds {100 * held[k]:.2f} % of the "
                      f"elevation variance at Tp = {p[k]:.4g} s (gamma {gamma}): widen it", CraneWarning, stacklevel=2)
    n_r = H.shape[1]
    sigma1 = np.empty((n_r, hd.size, p.size))
    tz = np.empty_like(sigma1)
    for i in range(hd.size):
        st = spectral_statistics(w, H[i], spectra, duration)
        sigma1[:, i, :], tz[:, i, :] = st.sigma, st.tz
    if wind is not None:
        return _windy_screen(names, h, p, hd, gamma, duration, sigma1, tz, wind)
    sigma = sigma1[..., None] * h
    tz4 = np.broadcast_to(tz[..., None], sigma.shape).copy()
    mpm = np.zeros_like(sigma)
    ok = sigma > 0
    if ok.any():
        mpm[ok] = _mpm(sigma[ok], tz4[ok], float(duration))
    return Screen(names=names, hs=h, tp=p, headings=hd, gamma=float(gamma), duration=float(duration), sigma=sigma,
                  tz=tz4, mpm=mpm, per_unit_hs=sigma1)


def _windy_screen(names, h, p, hd, gamma, duration, sigma1, tz, wind) -> Screen:
    spec = np.asarray(wind.spectrum)
    if spec.shape[:2] != (hd.size, len(names)) or np.asarray(wind.mean).shape != (hd.size, len(names)):
        raise CraneInputError(f"wind: spectrum (n_headings={hd.size}, n_responses={len(names)}, n_w) and mean "
                              f"(n_headings, n_responses) expected, got {spec.shape} and {np.shape(wind.mean)}")
    w = np.asarray(wind.omega, dtype=float)
    m0g = np.trapezoid(spec, w, axis=-1).T                                 # (n_r, n_h)
    m2g = np.trapezoid(spec * w ** 2, w, axis=-1).T
    with np.errstate(divide="ignore", invalid="ignore"):
        m2w = np.where(tz > 0, sigma1 ** 2 * (2.0 * math.pi / np.where(tz > 0, tz, 1.0)) ** 2, 0.0)
    m0 = sigma1[..., None] ** 2 * h ** 2 + m0g[:, :, None, None]
    m2 = m2w[..., None] * h ** 2 + m2g[:, :, None, None]
    sigma = np.sqrt(m0)
    with np.errstate(divide="ignore", invalid="ignore"):
        tz4 = np.where(m2 > 0, 2.0 * math.pi * np.sqrt(m0 / np.where(m2 > 0, m2, 1.0)), 0.0)
    mpm = np.zeros_like(sigma)
    ok = sigma > 0
    if ok.any():
        mpm[ok] = _mpm(sigma[ok], tz4[ok], float(duration))
    return Screen(names=names, hs=h, tp=p, headings=hd, gamma=float(gamma), duration=float(duration), sigma=sigma,
                  tz=tz4, mpm=mpm, per_unit_hs=sigma1, wind=wind, wind_m0=m0g, wind_m2=m2g, wave_m2=m2w)


def model_transfer(model, barge: str, headings, omega, *, points=None, database=None,
                   radiation: str = "table") -> tuple:
    """(names, transfer) of a built (equilibrium found) ``model``'s ``barge``: its six motions (the centre of
    mass's translations, m/m, and the rotations, rad/m, in the barge's axes, as :class:`cranes.hydro.rao.Rao`)
    and, for each ``points`` entry ``{name: (x, y, z)}`` (m from the barge's reference point O, the waterplane
    centre at the still-water level, hull axes), its three translations; transfer (n_headings, n_responses,
    n_omega) complex per metre of wave amplitude for waves travelling towards each of ``headings`` (rad)."""
    hd = _grid("headings", headings, positive=False)
    pts = dict(points or {})
    names = [f"{barge}.{d}" for d in DOF_NAMES]
    for p in pts:
        names += [f"{p}.x", f"{p}.y", f"{p}.z"]
    out = []
    for beta in hd:
        r = model_rao(model, barge, float(beta), omega, database=database, radiation=radiation)
        rows = [r.com[:, 0], r.com[:, 1], r.com[:, 2], r.xi[:, 3], r.xi[:, 4], r.xi[:, 5]]
        for xyz in pts.values():
            tr = at_point(r.xi, np.asarray(xyz, dtype=float))
            rows += [tr[:, 0], tr[:, 1], tr[:, 2]]
        out.append(np.stack(rows))
    return tuple(names), np.stack(out)


# ------------------------------------------------------------------ a suspended load and the tensions (item 5)
#
# The barge's six motions xi (about O, heading axes) of model_rao are coupled to what hangs from its cranes: each
# hook block a point mass (3 translations; its rotation is held by the model's joint and carries nothing here),
# each object hanging from it a rigid body (6 motions about its centre of mass). Every hoist and sling is a
# linearised bar between two points: K = k e e^T + (T / l)(I - e e^T) (axial stiffness k = parts EA / l0, the
# static tension T along the unit vector e from end a to end b, the current length l: the geometric, pendulum
# term), with its axial dashpot c e e^T; a static force F0 at a point r of a rotating body adds -S(F0) S(r) to
# that body's rotational stiffness (the suspended weight acting at the boom tip: GM_eff = GM - m h / Delta; on the
# floating barge without its yaw column's roll and pitch terms -r_x F0_z, -r_y F0_z, which the buoyancy carrying
# the weight cancels as it turns with the hull: tests/test_screening_lift.py checks the yaw against the model's
# statics under a torque and its free decay). The
# waves excite the barge only (X = Z_barge xi_free, Z_barge the impedance model_rao solved). Tension
# responses: dT = e^T (k - i omega c) (u_b - u_a); a mooring line's fairlead tension dT = grad|F| . u_f (the
# gradient by central differences of the line solved about the equilibrium fairlead). Valid while every sling and hoist stays taut and the
# load hangs free (no contact): what the screen's criteria ask about; the time domain confirms it.


@dataclass(frozen=True)
class Responses:
    """The screened responses of a model: ``names`` (n_responses,), ``transfer`` (n_headings, n_responses,
    n_omega) complex per metre of wave amplitude, ``static`` (n_responses,) the equilibrium value (N for
    tensions, 0 for motions, m and rad), ``kinds`` (n_responses,): 'motion', 'point', 'tension'; ``wind`` the
    wind's mean response and gust spectra (:class:`cranes.hydro.wind_screen.WindResponse`) or None."""

    names: tuple
    transfer: np.ndarray
    static: np.ndarray
    kinds: tuple
    wind: WindResponse | None = None


def bar_stiffness(e, axial: float, tension: float, length: float) -> np.ndarray:
    """3x3 tangent of a bar (wire, sling) of ``axial`` stiffness (N/m) under ``tension`` (N) along the unit
    vector ``e`` at ``length`` (m): axial e e^T + tension / length (I - e e^T)."""
    e = np.asarray(e, dtype=float)
    ee = np.outer(e, e)
    return axial * ee + tension / length * (np.eye(3) - ee)


def _skew(r):
    x, y, z = (float(c) for c in r)
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


def _jac(ndof, r=None):
    """The 3 x ndof map from a body's dofs to a point's translation (r from its reference point)."""
    if ndof == 3:
        return np.eye(3)
    return np.hstack([np.eye(3), -_skew(r)])


def coupled_matrices(bodies, bars, static_forces=()) -> tuple:
    """(M, D, K, maps) of the hanging bodies and bars (:func:`coupled_response`) over all dofs, the barge's block
    (the first 6) holding only what the bars add; ``maps``: per bar (G, e, axial, c) with G q = u_b - u_a."""
    sizes = [6] + [np.asarray(m).shape[0] for m, _ in bodies]
    start = np.concatenate([[0], np.cumsum(sizes)])
    n = int(start[-1])
    M, D, K = np.zeros((n, n)), np.zeros((n, n)), np.zeros((n, n))
    for k, (m, c) in enumerate(bodies, start=1):
        s = slice(start[k], start[k + 1])
        M[s, s] = m
        if c is not None:
            D[s, s] = c
    forces = list(static_forces)
    maps = []
    for a, ra, b, rb, e, axial, tension, length, c in bars:
        e = np.asarray(e, dtype=float)
        G = np.zeros((3, n))
        G[:, start[b]:start[b + 1]] += _jac(sizes[b], rb)
        G[:, start[a]:start[a + 1]] -= _jac(sizes[a], ra)          # G q = u_b - u_a
        K += G.T @ bar_stiffness(e, axial, tension, length) @ G
        D += c * G.T @ np.outer(e, e) @ G
        maps.append((G, e, axial, c))
        forces += [(a, ra, tension * e), (b, rb, -tension * e)]
    for body, r, f0 in forces:
        if sizes[body] == 6:
            s = slice(start[body] + 3, start[body] + 6)
            k_rot = -_skew(f0) @ _skew(r)
            if body == 0:
                # the floating barge: the buoyancy that carries a vertical force f0_z balances its moment, and
                # turns with the hull as it yaws: the yaw column's roll and pitch terms -r_x f0_z, -r_y f0_z
                # of the force cancel with the buoyancy's (section comment above)
                k_rot[:2, 2] += np.asarray(r, dtype=float)[:2] * float(f0[2])
            K[s, s] += k_rot
    return M, D, K, maps


def coupled_response(omega, barge_impedance, barge_free, bodies, bars, static_forces=(), *, forcing=None,
                     damping=None):
    """Solve the barge coupled to hanging bodies, linearised at the equilibrium (section comment above).

    ``barge_impedance`` (n_omega, 6, 6) complex Z of the barge alone, ``barge_free`` (n_omega, 6) its motions
    alone (so X = Z xi_free); ``bodies``: [(mass matrix (3, 3) or (6, 6), damping (same shape) or None)] of the
    hanging bodies, dof blocks after the barge's 6; ``bars``: [(a, ra, b, rb, e, axial, tension, length, c)]
    with a, b the body numbers (0 the barge, k the k-th hanging body), ra, rb the points from their reference
    points (heading axes, m), e the unit vector from a to b; ``static_forces``: [(body, r, F0)] further static
    forces at points of 6-dof bodies (the bars' own are added); ``forcing`` (n_omega, n_dof) a further force on
    all dofs (the wind's gusts, :mod:`cranes.hydro.wind_screen`) and ``damping`` (n_dof, n_dof) a further
    damper (the wind's). Returns (q (n_omega, n_dof) complex, bar tensions (n_omega, n_bars) complex), per
    metre of wave amplitude (per unit of ``forcing``)."""
    w = np.asarray(omega, dtype=float)
    M, D, K, maps = coupled_matrices(bodies, bars, static_forces)
    if damping is not None:
        D = D + np.asarray(damping, dtype=float)
    Zb = np.asarray(barge_impedance)
    Z = (-w[:, None, None] ** 2 * M - 1j * w[:, None, None] * D + K).astype(complex)
    Z[:, :6, :6] += Zb
    X = np.zeros((w.size, M.shape[0]), dtype=complex)
    X[:, :6] = np.einsum("wij,wj->wi", Zb, np.asarray(barge_free))
    if forcing is not None:
        X = X + np.asarray(forcing)
    q = np.linalg.solve(Z, X[..., None])[..., 0]
    tensions = np.stack([(axial - 1j * w * c) * np.einsum("i,ij,wj->w", e, G, q) for G, e, axial, c in maps],
                        axis=1) if maps else np.zeros((w.size, 0), dtype=complex)
    return q, tensions


def barge_mass(model, barge: str) -> np.ndarray:
    """6x6 mass about O (heading axes) of ``barge`` as the time domain holds it: the model's own bodies on the
    barge (hull body, slewing house, members: their masses and inertia tensors as the multibody system has them,
    the rotational added mass of a simple barge in its hull body's), plus the translational added mass at the
    hull body's centre of mass (a simple barge's; zero for a BEM barge, whose A_inf is the radiation load's)."""
    asm = model._asm
    bi = asm.barge_index(barge)
    info = asm.barges[bi]
    H = info.Rh
    o = _barge_origin(model, barge)
    M = np.zeros((6, 6))
    for i, body in enumerate(asm.bodies):
        if body.barge != bi:
            continue
        mass = float(asm.mbs.GetObjectParameter(body.obj, "mass"))
        J = np.asarray(asm.mbs.GetObjectParameter(body.obj, "inertia"), dtype=float)
        J = np.array([[J[0], J[5], J[4]], [J[5], J[1], J[3]], [J[4], J[3], J[2]]])
        p, R = asm.pose(i)
        M += rigid_mass_matrix(mass, H.T @ (p - o), H.T @ R @ J @ R.T @ H)
    com = info.com - np.array([0.0, 0.0, model.scenario.barge(barge).hull.draft])
    return M + point_mass_matrix(np.diag(np.asarray(info.added_mass, dtype=float)[:3]), com)


def _barge_origin(model, barge: str) -> np.ndarray:
    """The barge's reference point O (waterplane centre) at the current pose, global, m."""
    info = model._asm.barges[model._asm.barge_index(barge)]
    origin, _ = model.hull_pose(barge)
    return origin + info.Rh @ np.array([0.0, 0.0, model.scenario.barge(barge).hull.draft])


def _barge_radiation(model, barge: str, omega) -> tuple:
    """(A, B) (n_omega, 6, 6) the barge's radiation as :func:`cranes.hydro.rao.model_rao` takes it: none for a
    simple barge (its constant added mass is in the mass, its damping the model's), the database's tables plus
    the linear viscous damping for a BEM barge."""
    b = model.scenario.barge(barge)
    w = np.asarray(omega, dtype=float)
    bi = model._asm.barge_index(barge)
    kind = getattr(getattr(b, "hydrodynamics", None), "model", "simple")
    if kind == "simple":
        return np.zeros((w.size, 6, 6)), np.broadcast_to(np.diag(model.hydrostatics(barge).damping), (w.size, 6, 6))
    db = next(p for p in model._loads if type(p).__name__ == "RadiationLoad").database(bi)
    A, B = table_radiation(db.coefs, w)
    visc = next((p for p in model._loads if type(p).__name__ == "ViscousLoad"), None)
    if visc is not None:
        B = B + np.diag(visc.coefficients(bi)[0])
    return A, B


def _impedance(omega, mass, radiation, stiffness) -> np.ndarray:
    """Z (n_omega, 6, 6) = -omega^2 (mass + A) - i omega B + K of the barge alone, ``radiation`` (A, B)."""
    w = np.asarray(omega, dtype=float)[:, None, None]
    A, B = radiation
    return -w ** 2 * (mass + A) - 1j * w * B + stiffness


def _hanging(model, barge: str, equilibrium, objects):
    """(bodies, bars, names, static, frames, H, index) of what hangs from ``barge``'s hooks at the equilibrium: the
    :func:`coupled_response` inputs, the tension responses' names and static values, each hanging body's (name,
    dofs, heading frame), the barge's heading frame H, and {name: (block, position from O (heading axes), None
    for a hook or (R, cog) for an object)}."""
    sc = model.scenario
    asm = model._asm
    info = asm.barges[asm.barge_index(barge)]
    o = _barge_origin(model, barge)
    H = info.Rh                                               # global -> heading axes: H.T
    hooks = [h for h in sc.hooks if h.barge == barge]
    objects = [ob for ob in sc.objects if ob.name in set(objects)]
    index = {}
    bodies, frames = [], []
    for h in hooks:
        pb, _ = asm.pose(asm.body_index(h.name))
        index[h.name] = (len(bodies) + 1, H.T @ (pb - o), None)
        bodies.append((h.mass * np.eye(3), None))
        frames.append((h.name, 3, asm.bodies[asm.body_index(h.name)].heading))
    for ob in objects:
        pm, Rm = asm.pose(asm.body_index(ob.name))
        I = H.T @ Rm @ np.asarray(ob.inertia_tensor, dtype=float) @ Rm.T @ H
        m6 = np.zeros((6, 6))
        m6[:3, :3] = ob.mass * np.eye(3)
        m6[3:, 3:] = I
        index[ob.name] = (len(bodies) + 1, H.T @ (pm - o), (Rm, np.asarray(ob.cog, dtype=float)))
        bodies.append((m6, None))
        frames.append((ob.name, 6, asm.bodies[asm.body_index(ob.name)].heading))
    eq_hooks = list(equilibrium.hook_names)
    eq_slings = list(equilibrium.sling_names)
    bars, names, static = [], [], []
    for h in hooks:
        k, pb, _ = index[h.name]
        tip = H.T @ (np.asarray(equilibrium.tip_position[eq_hooks.index(h.name)]) - o)
        d = pb - tip
        length = float(np.linalg.norm(d))
        tension = float(equilibrium.hook_load[eq_hooks.index(h.name)])
        l0 = float(h.length_schedule()(0.0))
        bars.append((0, tip, k, np.zeros(3), d / length, h.stiffness_scale / l0, tension, length, h.damping))
        names.append(f"{h.name}.load")
        static.append(tension)
    for sl in sc.slings:
        if sl.object not in index or (sl.hook or sl.top_object) not in index:
            continue
        ka, pa, _ = index[sl.hook or sl.top_object]
        kb, pm, (Rm, cog) = index[sl.object]
        if sl.hook:
            ra = np.zeros(3)
        else:                                                     # from a spreader: its point about its centre
            r_top, cog_top = index[sl.top_object][2]
            ra = H.T @ r_top @ (np.asarray(sl.top_point, dtype=float) - cog_top)
        rb = H.T @ Rm @ (np.asarray(sl.point, dtype=float) - cog)
        top = pa + ra
        d = pm + rb - top
        length = float(np.linalg.norm(d))
        tension = float(equilibrium.sling_tension[eq_slings.index(sl.name)])
        bars.append((ka, ra, kb, rb, d / length, sl.stiffness_scale / sl.length, tension, length, sl.damping))
        names.append(f"{sl.name}.tension")
        static.append(tension)
    return bodies, bars, names, static, frames, H, index


def _tension_gradient(line, anchor, x) -> np.ndarray:
    """d|F_fairlead| / dx (3,) N/m of a line at fairlead ``x``, by central differences of its solver (of the
    solution itself, whatever model of line it is; the FEM's own tangent agrees with it to 0.15 % on the lift's
    grounded lines)."""
    h = 1e-6 * max(1.0, float(np.linalg.norm(np.asarray(x) - np.asarray(anchor))))
    g = np.empty(3)
    for i in range(3):
        d = np.zeros(3)
        d[i] = h
        g[i] = (np.linalg.norm(line.solve(anchor, x + d).fairlead_force)
                - np.linalg.norm(line.solve(anchor, x - d).fairlead_force)) / (2 * h)
    return g


def _line_gradients(model, barge: str):
    """(names, static tensions, [(fairlead from O, heading axes; d|F| / dx (3,), global)]) of the barge's catenary
    lines at the equilibrium."""
    asm = model._asm
    info = asm.barges[asm.barge_index(barge)]
    o = _barge_origin(model, barge)
    names, static, grads = [], [], []
    for ln in model._mooring.lines:
        if asm.bodies[ln["body"]].barge != asm.barge_index(barge) or not hasattr(ln["spec"].line, "solve"):
            continue
        p, R = asm.pose(ln["body"])
        x = p + R @ ln["local"]
        line = ln["spec"].line
        static.append(float(np.linalg.norm(line.solve(ln["anchor"], x).fairlead_force)))
        grads.append((info.Rh.T @ (x - o), _tension_gradient(line, ln["anchor"], x)))
        names.append(f"{ln['spec'].name}.tension")
    return names, static, grads


def _line_rows(xi, grads, Rh) -> list:
    """Each catenary line's fairlead tension row (n_omega,) complex from the barge's motions ``xi``."""
    return [(at_point(xi, r) @ Rh.T) @ g for r, g in grads]


def _wind_items(model, barge: str, sizes, index, wind) -> list:
    """The drag items (:func:`cranes.hydro.wind_screen.wind_forcing`) of ``barge`` and the hanging objects with a
    shape, on the coupled dofs of block sizes ``sizes`` (heading axes, at the equilibrium)."""
    asm = model._asm
    sc = model.scenario
    bi = asm.barge_index(barge)
    H = asm.barges[bi].Rh
    o = _barge_origin(model, barge)
    start = np.concatenate([[0], np.cumsum(sizes)]).astype(int)
    n = int(start[-1])

    def G_of(block, r):
        G = np.zeros((3, n))
        G[:, start[block]:start[block + 1]] = _jac(sizes[block], r)
        return G

    hull = sc.barge(barge).hull
    _, _, z_p = above_water(hull)
    r_p = np.array([0.0, 0.0, z_p - hull.draft])
    items = [(f"{barge}.hull", G_of(0, r_p), float(o[2] + r_p[2]), hull_item(hull, wind))]
    for j in getattr(asm, "joints", ()):
        member = next((m for m in sc.barge(barge).members if m.name == j["member"]), None) \
            if j["barge"] == barge else None
        if member is None:              # another barge's, or a slewing house's joint (no wind area of its own)
            continue
        p, R = asm.pose(j["body"])
        items.append((f"{barge}.{member.name}", G_of(0, H.T @ (p - o)), float(p[2]),
                      member_item(H.T @ R[:, 0], 2.0 * member.radius, member.length, wind)))
    for ob in sc.objects:
        if ob.name not in index or ob.shape is None:
            continue
        k, r, (Rm, _) = index[ob.name]
        items.append((ob.name, G_of(k, np.zeros(3)), float(o[2] + r[2]),
                      object_item(H.T @ Rm, np.asarray(ob.shape.projected_areas(), dtype=float), wind)))
    return items


def _response_rows(model, barge, q, tension, pts, frames, H, grads) -> list:
    """The responses' rows (each (n_omega,) complex) from the coupled dofs ``q`` (n_omega, n_dof) and the bars'
    ``tension`` (n_omega, n_bars), in :func:`model_responses`' order (lines last)."""
    xi = q[:, :6]
    info = model._asm.barges[model._asm.barge_index(barge)]
    com = at_point(xi, info.com - np.array([0.0, 0.0, model.scenario.barge(barge).hull.draft]))
    rows = [com[:, 0], com[:, 1], com[:, 2], xi[:, 3], xi[:, 4], xi[:, 5]]
    for xyz in pts.values():
        tr = at_point(xi, np.asarray(xyz, dtype=float))
        rows += [tr[:, 0], tr[:, 1], tr[:, 2]]
    k = 6
    for _, nd, heading in frames:
        g = q[:, k:k + nd]
        tr = g[:, :3] @ H.T @ heading                        # heading axes -> global -> the body's frame
        rows += [tr[:, 0], tr[:, 1], tr[:, 2]]
        if nd == 6:
            rot = g[:, 3:] @ H.T @ heading
            rows += [rot[:, 0], rot[:, 1], rot[:, 2]]
        k += nd
    rows += [tension[:, j] for j in range(tension.shape[1])]
    return rows + _line_rows(xi, grads, H)


def model_responses(model, barge: str, headings, omega, equilibrium, *, points=None, hanging=(),
                    database=None, wind=None, wind_headings=None, wind_omega=None) -> Responses:
    """Every screened response of a built ``model`` at its ``equilibrium`` (:meth:`cranes.Model.equilibrium`'s
    value) in waves travelling towards each of ``headings`` (rad): the barge's six motions and the named points'
    translations (as :func:`model_transfer`), coupled to the hook blocks and objects hanging from its cranes
    (section comment above); each hook's load (N), each sling's tension (N), each block's and object's motions
    (translations of its centre of mass in its own heading frame, m, as :attr:`cranes.Results.motion`, and an
    object's small rotations, rad), each catenary line's fairlead tension (N). ``hanging``: the names of the
    objects hanging free from the barge's hooks (:func:`cranes.scenario.lifting.hung_from`).

    ``wind`` (:class:`cranes.hydro.wind.Wind`, at the scenario's scale; the model built without it: its
    equilibrium is the calm one): blowing towards ``wind_headings`` (rad, global, one per heading; default the
    waves' headings: collinear), its mean response and gust spectra over ``wind_omega`` (rad/s) go into
    :attr:`Responses.wind` (:mod:`cranes.hydro.wind_screen`) and its aerodynamic damping into every response."""
    hd = _grid("headings", headings, positive=False)
    pts = dict(points or {})
    bodies, bars, bar_names, bar_static, frames, H, index = _hanging(model, barge, equilibrium, hanging)
    names = [f"{barge}.{d}" for d in DOF_NAMES] + [f"{p}.{c}" for p in pts for c in "xyz"]
    kinds = ["motion"] * 6 + ["point"] * (3 * len(pts))
    names += [f"{n}.{d}" for n, nd, _ in frames for d in DOF_NAMES[:nd]]
    kinds += ["motion"] * sum(nd for _, nd, _ in frames)
    names += bar_names
    kinds += ["tension"] * len(bar_names)
    static = [0.0] * (len(names) - len(bar_names)) + list(bar_static)
    ln_names, line_static, grads = _line_gradients(model, barge)
    mass = barge_mass(model, barge)
    if wind is not None:
        wh = hd if wind_headings is None else _grid("wind_headings", wind_headings, positive=False)
        if wh.size != hd.size:
            raise CraneInputError(f"wind_headings must give one wind heading per wave heading ({hd.size}), "
                                  f"got {wh.size}")
        ww = _grid("wind_omega", wind_omega)
        sizes = [6] + [np.asarray(m).shape[0] for m, _ in bodies]
        items = _wind_items(model, barge, sizes, index, wind)
        yaw = math.atan2(H[1, 0], H[0, 0])
        w_spec, w_mean = [], []
    out = []
    for n_h, beta in enumerate(hd):
        r = model_rao(model, barge, float(beta), omega, database=database)
        if n_h == 0:             # the impedances do not depend on the heading: once
            stiffness = r.restoring + r.mooring
            radiation = _barge_radiation(model, barge, r.omega)
            z_rao = _impedance(r.omega, r.mass, radiation, stiffness)          # X = Z_rao xi_rao: model_rao's X
            z = _impedance(r.omega, mass, radiation, stiffness)
            if wind is not None:
                z_w = _impedance(ww, mass, _barge_radiation(model, barge, ww), stiffness)
                z_0 = stiffness[None].astype(complex)
        x = np.einsum("wij,wj->wi", z_rao, r.xi)
        aero = None
        if wind is not None:
            forcing = wind_forcing(items, wind, float(wh[n_h]) - yaw, sum(sizes))
            if n_h == 0:
                gust_coverage(forcing, ww)
            aero = forcing.damping
            qg, tg = coupled_response(ww, z_w, np.zeros((ww.size, 6)), bodies, bars,
                                      forcing=gust_density(forcing, ww), damping=aero)
            w_spec.append(np.abs(np.stack(_response_rows(model, barge, qg, tg, pts, frames, H, grads))) ** 2)
            q0, t0 = coupled_response(np.zeros(1), z_0, np.zeros((1, 6)), bodies, bars, forcing=forcing.mean[None])
            w_mean.append(np.real(np.stack(_response_rows(model, barge, q0, t0, pts, frames, H, grads)))[:, 0])
        q, tension = coupled_response(r.omega, z, np.linalg.solve(z, x[..., None])[..., 0], bodies, bars,
                                      damping=aero)
        out.append(np.stack(_response_rows(model, barge, q, tension, pts, frames, H, grads)))
    names += ln_names
    kinds += ["tension"] * len(ln_names)
    static += line_static
    wind_resp = None
    if wind is not None:
        wind_resp = WindResponse(omega=ww, spectrum=np.stack(w_spec), mean=np.stack(w_mean), speed=float(wind.speed),
                                 headings=wh)
    return Responses(names=tuple(names), transfer=np.stack(out), static=np.asarray(static, dtype=float),
                     kinds=tuple(kinds), wind=wind_resp)
