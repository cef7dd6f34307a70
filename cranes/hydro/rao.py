"""Frequency-domain response (RAO) of a moored barge: pure numpy.

With Capytaine's convention Re(. e^{-i omega t}) the six motions xi (about the reference point O, the
waterplane centre on the free surface above the keel origin; hull axes) per metre of wave amplitude solve

    [-omega^2 (M + A(omega)) - i omega (B(omega) + B_v) + C + K_m] xi = X(omega, beta)

M: the vessel's rigid-body mass matrix about O (crane members at their initial angles, held rigid by
their driven joints), A, B: added mass and radiation damping, B_v: linear viscous damping, C: the
hydrostatic restoring, K_m: the linearised mooring stiffness (:meth:`cranes.Model.mooring_stiffness`,
turned into hull axes), X: the excitation. :func:`model_rao` assembles these from a built model and a
database, for the model's own hydrodynamics: ``"simple"`` (constant added mass, the translational part
at the barge body's centre of mass and the rotational part in its inertia, as
:mod:`cranes.loads.hydrostatic` builds it; linear damping from its damping ratios) or ``"bem"`` (A, B
from the database, its A_inf being what the time domain holds in its mass).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from . import waves as wv
from ..errors import CraneInputError
from .database_check import check_against_hull
from .frequency_domain import undamped_modes
from .excitation_table import bilinear, interpolate, leading_edge, reference_points, table_wavenumbers

__all__ = ["SHIPPED_BEM", "barge_database", "database_length", "barge_coefficients", "excitation_at",
           "excitation_amplitudes", "excitation_to_global", "Rao", "skew", "rigid_mass_matrix", "point_mass_matrix", "vessel_mass_matrix", "response",
           "at_point", "model_rao", "table_radiation", "RaoMatrices", "rao_matrices", "unit_components", "solve_rao", "heading_rotation", "NaturalPeriods", "natural_periods"]

# ------------------------------------------------------------------ the excitation X of a barge's database
# (used by cranes.loads.wave and here)

SHIPPED_BEM = Path(__file__).resolve().parents[2] / "validation" / "data" / "bem"
_MIRROR = np.array([1.0, -1.0, 1.0, -1.0, 1.0, -1.0])


def barge_database(barge, given=None):
    """The database (an xarray Dataset) of ``barge``: ``given`` (a path or Dataset), else its
    ``hydrodynamics.database``, else the shipped one of that name; CraneInputError naming the barge."""
    from . import bem

    if given is not None and not isinstance(given, (str, Path)):
        return given
    path = given or getattr(getattr(barge, "hydrodynamics", None), "database", None)
    if path is None:
        shipped = SHIPPED_BEM / f"{barge.name}.nc"
        if not shipped.is_file():
            raise CraneInputError(f"barge {barge.name!r} has no BEM database for its wave excitation: give "
                                  f"hydrodynamics.database (cranesim hydro writes one)")
        path = shipped
    return bem.load_database(path)


def database_length(ds, name=None):
    """The hull length the database was solved for (from its inputs; None for a mesh hull)."""
    import json

    try:
        bodies = json.loads(ds.attrs["inputs"])["bodies"]
    except (KeyError, ValueError, TypeError):
        return None
    body = next((b for b in bodies if b.get("name") == name), bodies[0] if len(bodies) == 1 else None)
    return None if body is None else body.get("hull", {}).get("length")


def barge_coefficients(barge, scenario, given=None):
    """The HydroCoefficients of ``barge``'s database, Froude-scaled to the barge when the database holds the
    same hull at another scale (length ratio s from the hull lengths, density ratio r): omega / sqrt(s),
    forces per metre of amplitude r s^2, moments r s^3, added mass r s^3 / r s^5, damping r s^2.5 / r s^4.5."""
    from dataclasses import replace

    from . import bem

    ds = barge_database(barge, given)
    coefs = bem.coefficients(ds)
    length = database_length(ds, barge.name)
    s = 1.0 if length is None else barge.hull.length / float(length)
    check_against_hull(coefs.geometry, barge, scale=s, database="its wave excitation's BEM database")
    r = scenario.water_density / coefs.water_density
    if abs(s - 1.0) < 1e-9 and abs(r - 1.0) < 1e-12:
        return coefs
    n = len(coefs.dofs)
    rot = np.array([1.0 if (i % 6) < 3 else 0.0 for i in range(n)])
    ex = np.where(rot > 0, s ** 2, s ** 3)                  # force or moment per metre of amplitude
    mm = np.outer(np.where(rot > 0, 1.0, s), np.where(rot > 0, 1.0, s)) * s ** 3
    scale = lambda a, f: None if a is None else np.asarray(a) * f
    vertices = tuple((nm, np.asarray(v) * s) for nm, v in coefs.vertices)
    return replace(coefs, omega=coefs.omega / math.sqrt(s), excitation=scale(coefs.excitation, r * ex),
                   vertices=vertices,
                   added_mass=scale(coefs.added_mass, r * mm), damping=scale(coefs.damping, r * mm / math.sqrt(s)),
                   added_mass_infinite=scale(coefs.added_mass_infinite, r * mm), water_depth=coefs.water_depth * s,
                   water_density=scenario.water_density)


def _body_dofs(coefs, name):
    """(indices of the barge's 6 dofs in the database, multibody?)."""
    names = list(coefs.dofs)
    if all("__" not in d for d in names):
        return np.arange(6), False
    want = [f"{name}__{d}" for d in ("Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw")]
    missing = [d for d in want if d not in names]
    if missing:
        raise CraneInputError(f"the BEM database has no dofs {missing!r} for barge {name!r} (its dofs: {names!r})")
    return np.array([names.index(d) for d in want]), True


def _heading_table(coefs, idx, mirror):
    """(headings (m,) increasing over a full turn plus wrap, X (n_omega, m, 6))."""
    b = np.mod(np.asarray(coefs.headings, dtype=float), 2 * math.pi)
    x = np.asarray(coefs.excitation)[:, :, idx]
    order = np.argsort(b)
    b, x = b[order], x[:, order]
    full = b.size > 1 and (b[-1] - b[0]) > math.pi + 1e-6
    if mirror and not full:
        if b[0] > 1e-9 or abs(b[-1] - math.pi) > 1e-6:
            raise CraneInputError(f"a single-body database needs wave directions from 0 to 180 deg (mirrored), "
                                  f"got {np.degrees(b).round(3).tolist()!r} deg")
        b2 = 2 * math.pi - b[-2:0:-1]
        x2 = x[:, -2:0:-1] * _MIRROR
        b, x = np.concatenate([b, b2]), np.concatenate([x, x2], axis=1)
    if b.size == 1:
        return np.array([0.0, 2 * math.pi]), np.concatenate([x, x], axis=1)
    return np.concatenate([b, [b[0] + 2 * math.pi]]), np.concatenate([x, x[:, :1]], axis=1)


def _body_vertices(coefs, body):
    """The immersed mesh's vertices (database frame) of ``body`` (None: the database's only body); None
    when the database holds no mesh."""
    verts = dict(coefs.vertices)
    if not verts:
        return None
    if body is not None and body in verts:
        return verts[body]
    return next(iter(verts.values())) if len(verts) == 1 else None


def excitation_at(coefs, omega, heading, *, body=None, mirror=True) -> np.ndarray:
    """X (n, 6) complex at frequencies ``omega`` (n,) and wave directions ``heading`` (n,) (rad, in the
    database's frame): X relative to the incident wave at a point along the wave's direction, cubic in frequency
    and linear in heading (:mod:`cranes.hydro.excitation_table`; complex-linear for a database without a mesh);
    zero above the database's frequencies, the lowest one's below."""
    if coefs.excitation is None:
        raise CraneInputError("the BEM database has no excitation_force (it was solved without diffraction)")
    idx, multi = _body_dofs(coefs, body) if body is not None else (np.arange(6), False)
    b, x = _heading_table(coefs, idx, mirror and not multi)
    w = np.asarray(coefs.omega, dtype=float)
    om = np.atleast_1d(np.asarray(omega, dtype=float))
    hd = np.broadcast_to(np.asarray(heading, dtype=float), om.shape)
    verts = _body_vertices(coefs, body)
    if verts is None:
        out, _ = bilinear(w, b, x, om, hd)
    else:
        k_w = table_wavenumbers(coefs)
        d = reference_points(w, x, k_table=k_w, d_lead=leading_edge(verts, b))
        k = wv.wavenumber(np.clip(om, w[0], w[-1]), coefs.water_depth, coefs.gravity)
        out = interpolate(w, b, x, om, hd, k_table=k_w, d_table=d, k=k)
    out[om > w[-1] * (1 + 1e-12)] = 0.0
    return out


def excitation_amplitudes(coefs, comp: wv.WaveComponents, *, position, heading, body=None) -> np.ndarray:
    """C (n, 6) complex: each component's excitation about O in global axes (module docstring).

    ``position`` (x, y) of O and ``heading`` psi of the barge (single-body database), m and rad.
    """
    _, multi = _body_dofs(coefs, body) if body is not None else (None, False)
    if multi:
        x = excitation_at(coefs, comp.omega, comp.heading, body=body)
        return x * np.exp(1j * comp.phase)[:, None] * comp.amplitude[:, None]
    x = excitation_at(coefs, comp.omega, comp.heading - heading, body=body)
    return excitation_to_global(x, comp, position=position, heading=heading)


def excitation_to_global(x, comp: wv.WaveComponents, *, position, heading) -> np.ndarray:
    """C (n, 6) complex: a single-body database's X (n, 6) per metre of amplitude (hull frame, phase relative to
    the incident wave at the hull's origin) of a barge at ``heading`` psi with O at ``position`` (x, y), turned
    into global axes, its phase referred to the global origin, times each component's amplitude and phase."""
    c, s = math.cos(heading), math.sin(heading)
    R = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    x = np.concatenate([np.asarray(x)[:, :3] @ R.T, np.asarray(x)[:, 3:] @ R.T], axis=1)
    ph = comp.k * (position[0] * np.cos(comp.heading) + position[1] * np.sin(comp.heading)) + comp.phase
    return x * (comp.amplitude * np.exp(1j * ph))[:, None]




def skew(r) -> np.ndarray:
    """S(r) with S(r) v = r x v."""
    x, y, z = (float(c) for c in r)
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


def point_mass_matrix(m3, r) -> np.ndarray:
    """6x6 generalised mass about O of a translational mass matrix ``m3`` (3x3) attached at ``r`` (from O):
    J^T m3 J with J = [I, -S(r)] (the point's velocity is v_O + omega x r)."""
    J = np.hstack([np.eye(3), -skew(r)])
    return J.T @ np.asarray(m3, dtype=float) @ J


def rigid_mass_matrix(mass, cog, inertia) -> np.ndarray:
    """6x6 mass matrix about O of a rigid body of ``mass`` with centre of gravity ``cog`` (from O) and
    inertia tensor ``inertia`` (3x3) about its centre of gravity."""
    M = point_mass_matrix(mass * np.eye(3), cog)
    M[3:, 3:] += np.asarray(inertia, dtype=float)
    return M


def _rot_y(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def vessel_mass_matrix(barge, water_density, *, added_mass=None) -> np.ndarray:
    """6x6 rigid-body mass of ``barge`` (hull body and crane members at their initial angles) about O,
    hull axes; the composition of :mod:`cranes.engine.assembly` (the body's mass and centre of mass make the
    vessel's rho V and KG; radii of gyration of the body about its own centre of mass). ``added_mass``
    (6,) as the simple hydrodynamics applies it: translations at the body's centre of mass, rotations
    added to its inertia."""
    hull = barge.hull
    m_total = hull.mass if getattr(hull, "mass", None) is not None else water_density * hull.displacement
    m_members = sum(m.mass for m in barge.members)
    m_body = m_total - m_members
    moment = np.zeros(3)
    for m in barge.members:
        th = m.angle(0.0)
        moment += m.mass * (np.array(m.foot) + 0.5 * m.length * np.array([math.cos(th), 0.0, math.sin(th)]))
    cog = np.array([getattr(hull, "lcg", 0.0), getattr(hull, "tcg", 0.0), hull.kg])
    com = (m_total * cog - moment) / m_body
    o = np.array([0.0, 0.0, hull.draft])
    inertia = hull.body_inertia(m_body)
    if added_mass is not None:
        inertia = inertia + np.diag(np.asarray(added_mass, dtype=float)[3:])
    M = rigid_mass_matrix(m_body, com - o, inertia)
    if added_mass is not None:
        M += point_mass_matrix(np.diag(np.asarray(added_mass, dtype=float)[:3]), com - o)
    for m in barge.members:
        th = m.angle(0.0)
        R = _rot_y(-th)
        c = np.array(m.foot) + 0.5 * m.length * np.array([math.cos(th), 0.0, math.sin(th)])
        i_axial = 0.5 * m.mass * m.radius ** 2
        i_tr = m.mass * (m.length ** 2 / 12.0 + m.radius ** 2 / 4.0)
        M += rigid_mass_matrix(m.mass, c - o, R @ np.diag([i_axial, i_tr, i_tr]) @ R.T)
    return M


def heading_rotation(psi) -> np.ndarray:
    """6x6 blockdiag(Rz(psi), Rz(psi)): hull axes -> global axes."""
    c, s = math.cos(psi), math.sin(psi)
    R = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    T = np.zeros((6, 6))
    T[:3, :3] = T[3:, 3:] = R
    return T


def response(omega, mass, added_mass, damping, restoring, excitation) -> np.ndarray:
    """xi (n, 6) complex: the solution of the module docstring's equation at each frequency.

    ``omega`` (n,) rad/s; ``mass`` (6, 6); ``added_mass``, ``damping`` (n, 6, 6) or (6, 6) (constant);
    ``restoring`` (6, 6) (hydrostatics plus mooring); ``excitation`` (n, 6) complex per metre of amplitude.
    """
    w = np.atleast_1d(np.asarray(omega, dtype=float))
    n = w.size
    A = np.broadcast_to(np.asarray(added_mass, dtype=float), (n, 6, 6))
    B = np.broadcast_to(np.asarray(damping, dtype=float), (n, 6, 6))
    X = np.asarray(excitation, dtype=complex).reshape(n, 6)
    Z = (-w[:, None, None] ** 2 * (np.asarray(mass, dtype=float) + A) - 1j * w[:, None, None] * B
         + np.asarray(restoring, dtype=float))
    return np.linalg.solve(Z, X[..., None])[..., 0]


def at_point(xi, r) -> np.ndarray:
    """The translations (n, 3) of the point at ``r`` (from O) from the motions xi (n, 6) about O."""
    xi = np.asarray(xi)
    return xi[:, :3] + np.cross(xi[:, 3:], np.asarray(r, dtype=float))


@dataclass(frozen=True)
class Rao:
    """The response of one barge: ``omega`` (n,), ``heading`` (rad, global direction of travel), ``xi``
    (n, 6) complex motions about O in the barge's heading frame per metre of amplitude (phase relative
    to the incident wave's crest at the global origin), ``com`` (n, 3) complex translations of the barge
    body's centre of mass (what :attr:`cranes.Results.motion` records), the matrices used."""

    omega: np.ndarray
    heading: float
    xi: np.ndarray
    com: np.ndarray
    mass: np.ndarray
    restoring: np.ndarray
    mooring: np.ndarray

    def amplitude(self) -> np.ndarray:
        """|RAO| (n, 6) of the body's centre of mass (translations, m/m) and the rotations (rad/m)."""
        return np.abs(np.concatenate([self.com, self.xi[:, 3:]], axis=1))


def _loads_of(model, name):
    """The model's load provider of class ``name`` (by name: this helper imports no load module)."""
    return next((p for p in model._loads if type(p).__name__ == name), None)


@dataclass(frozen=True)
class RaoMatrices:
    """The frequency-independent terms of the RAO equation (module docstring) of one barge of a built model, hull
    axes, about O: ``mass`` (6, 6) (for ``"simple"`` hydrodynamics with its constant added mass in it),
    ``restoring`` C and ``mooring`` K_m (6, 6), ``damping`` (6, 6) the linear damping the time domain adds to the
    radiation (a "bem" barge's viscous load; a "simple" barge's damping ratios), ``kind`` ("simple" or "bem"),
    ``barge_heading`` psi (rad), ``origin`` O in global axes (3,), ``com`` the barge body's centre of mass from O
    (3,), ``barge_index`` (the model's)."""

    mass: np.ndarray
    restoring: np.ndarray
    mooring: np.ndarray
    damping: np.ndarray
    kind: str
    barge_heading: float
    origin: np.ndarray
    com: np.ndarray
    barge_index: int


def rao_matrices(model, barge: str) -> RaoMatrices:
    """The :class:`RaoMatrices` of ``barge`` of a built (equilibrium found) ``model``: the same matrices the time
    domain integrates (the vessel's rigid mass, the hydrostatic matrix with its couplings, the mooring's tangent
    turned into hull axes, the linear viscous or model damping)."""
    sc = model.scenario
    b = sc.barge(barge)
    asm = model._asm
    bi = asm.barge_index(barge)
    info = asm.barges[bi]
    hs = model.hydrostatics(barge)
    kind = getattr(getattr(b, "hydrodynamics", None), "model", "simple")
    T = heading_rotation(b.heading)
    K_m = T.T @ model.mooring_stiffness(barge) @ T
    C = getattr(hs, "restoring_matrix", None)
    C = np.diag([0.0, 0.0, *hs.restoring, 0.0]) if C is None else np.asarray(C, dtype=float)
    if kind == "simple":
        M = vessel_mass_matrix(b, sc.water_density, added_mass=info.added_mass)
        D = np.diag(hs.damping)
    else:
        M = vessel_mass_matrix(b, sc.water_density)
        visc = _loads_of(model, "ViscousLoad")
        D = np.diag(visc.coefficients(bi)[0]) if visc is not None else np.zeros((6, 6))
    o_global = info.origin + info.Rh @ np.array([0.0, 0.0, b.hull.draft])
    return RaoMatrices(mass=M, restoring=C, mooring=K_m, damping=np.asarray(D, dtype=float), kind=kind,
                       barge_heading=float(b.heading), origin=np.asarray(o_global, dtype=float),
                       com=np.asarray(info.com - np.array([0.0, 0.0, b.hull.draft]), dtype=float), barge_index=bi)


def unit_components(scenario, heading: float, omega, depth) -> wv.WaveComponents:
    """Unit-amplitude, zero-phase wave components at ``omega`` (n,) travelling towards ``heading`` (rad, global):
    what the RAO is per metre of. ``depth``: of the dispersion (the scenario's waves' if given)."""
    w = np.atleast_1d(np.asarray(omega, dtype=float))
    d = scenario.waves.depth if scenario.waves is not None else depth
    return wv.WaveComponents(omega=w, amplitude=np.ones(w.size), phase=np.zeros(w.size),
                             heading=np.full(w.size, float(heading)), k=wv.wavenumber(w, d, scenario.gravity),
                             depth=d, gravity=scenario.gravity)


def solve_rao(mats: RaoMatrices, omega, heading, added_mass, damping, excitation) -> Rao:
    """The :class:`Rao` of the matrices ``mats`` with the radiation ``added_mass``, ``damping`` ((n, 6, 6) or (6, 6))
    and the excitation about O in hull axes ``excitation`` (n, 6) per metre of amplitude at ``omega`` (n,)."""
    w = np.atleast_1d(np.asarray(omega, dtype=float))
    xi = response(w, mats.mass, added_mass, np.asarray(damping, dtype=float) + mats.damping,
                  mats.restoring + mats.mooring, excitation)
    return Rao(omega=w, heading=float(heading), xi=xi, com=at_point(xi, mats.com), mass=mats.mass,
               restoring=mats.restoring, mooring=mats.mooring)


def model_rao(model, barge: str, heading: float, omega, *, database=None, radiation: str = "table") -> Rao:
    """The RAO of ``barge`` of a built (equilibrium found) ``model`` in waves travelling towards ``heading``,
    for the barge's own hydrodynamics (``barge.hydrodynamics.model``):

    - ``"simple"``: the model's constant added mass and linear damping (module docstring);
    - ``"bem"``: A(omega), B(omega) of its database, ``radiation = "table"`` (the database's tables,
      linear in omega) or ``"fit"`` (A_inf plus the state-space fit the time domain integrates,
      :func:`cranes.hydro.radiation.fitted`), plus the model's linear viscous damping.

    ``database``: where X comes from (path or Dataset; default as :mod:`cranes.loads.wave` chooses it).
    The restoring is the model's hydrostatic matrix (couplings included) and the mooring's tangent
    (:func:`rao_matrices`). :func:`cranes.hydro.rao_exact.solved_rao` is the same equation with A, B, X taken at
    a database's own frequencies.
    """
    if radiation not in ("table", "fit"):
        raise CraneInputError(f"radiation must be 'table' or 'fit', got {radiation!r}")
    sc = model.scenario
    b = sc.barge(barge)
    mats = rao_matrices(model, barge)
    coefs = barge_coefficients(b, sc, database)
    w = np.atleast_1d(np.asarray(omega, dtype=float))
    if mats.kind == "simple":
        A, B = np.zeros((6, 6)), np.zeros((6, 6))
    else:
        db = _loads_of(model, "RadiationLoad").database(mats.barge_index)
        if radiation == "fit":
            from .radiation import fitted

            dA, B = fitted(db.fit, w)
            A = db.added_mass_infinite + dA
        else:
            A, B = table_radiation(db.coefs, w)
    comp = unit_components(sc, heading, w, coefs.water_depth)
    T = heading_rotation(mats.barge_heading)
    X = excitation_amplitudes(coefs, comp, position=mats.origin[:2], heading=mats.barge_heading) @ T   # -> hull axes
    return solve_rao(mats, w, heading, A, B, X)


def table_radiation(coefs, omega) -> tuple:
    """(A, B) (n_omega, 6, 6) of a database's radiation tables ``coefs`` (added mass, damping) interpolated
    linearly at ``omega`` (rad/s) and symmetrised: what :func:`model_rao` takes with ``radiation = "table"``."""
    w = np.asarray(omega, dtype=float)

    def sel(arr):
        return np.stack([np.interp(w, coefs.omega, arr[:, i, j]) for i in range(6) for j in range(6)],
                        axis=-1).reshape(w.size, 6, 6)

    A, B = sel(coefs.added_mass), sel(coefs.damping)
    return 0.5 * (A + np.swapaxes(A, 1, 2)), 0.5 * (B + np.swapaxes(B, 1, 2))


@dataclass(frozen=True)
class NaturalPeriods:
    """Undamped natural periods of one barge (rigid crane members, its mooring's tangent), per mode: ``dofs``
    (names of each mode's largest component), ``a_infinite`` (s) with the infinite-frequency added mass (what the
    time domain's mass matrix holds and :meth:`cranes.Model.natural_periods` uses) and ``a_omega`` (s) with the
    added mass at each mode's own frequency (iterated per mode: what a decay shows), longest first."""

    dofs: tuple
    a_infinite: tuple
    a_omega: tuple

    def table(self) -> str:
        rows = ["mode     T (A_inf) s   T (A(omega_n)) s   change"]
        rows += [f"{d:<8} {a:>12.4f}   {b:>16.4f}   {100 * (b / a - 1):+6.2f} %"
                 for d, a, b in zip(self.dofs, self.a_infinite, self.a_omega)]
        return "\n".join(rows)


def natural_periods(model, barge: str, *, database=None) -> NaturalPeriods:
    """The :class:`NaturalPeriods` of ``barge`` of a built (equilibrium found) ``model`` from its database's A(omega)
    (``database``: path or Dataset; default the barge's), its vessel mass and the restoring of :func:`model_rao`."""
    sc = model.scenario
    b = sc.barge(barge)
    hs = model.hydrostatics(barge)
    coefs = barge_coefficients(b, sc, database)
    if coefs.added_mass_infinite is None:
        raise CraneInputError(f"barge {barge!r}: the BEM database has no infinite-frequency added mass")
    T = heading_rotation(b.heading)
    C = getattr(hs, "restoring_matrix", None)
    C = np.diag([0.0, 0.0, *hs.restoring, 0.0]) if C is None else np.asarray(C, dtype=float)
    K = C + T.T @ model.mooring_stiffness(barge) @ T
    idx, _ = _body_dofs(coefs, barge if any("__" in d for d in coefs.dofs) else None)
    sel = np.ix_(idx, idx)
    modes = undamped_modes(vessel_mass_matrix(b, sc.water_density), K, coefs.omega,
                           np.asarray(coefs.added_mass)[:, sel[0], sel[1]], np.asarray(coefs.added_mass_infinite)[sel])
    modes = sorted(modes, key=lambda m: -m.period_infinite)
    names = ("surge", "sway", "heave", "roll", "pitch", "yaw")
    return NaturalPeriods(dofs=tuple(names[m.dof] for m in modes), a_infinite=tuple(m.period_infinite for m in modes),
                          a_omega=tuple(m.period for m in modes))
