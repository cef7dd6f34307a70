"""First-order wave excitation on each barge from its BEM database's X(omega, heading) (a Load).

For every wave component i (omega_i, amplitude a_i, phase phi_i, direction beta_i; :mod:`cranes.waves`)
and every barge, the complex amplitude of the excitation about the database's reference point O (the
free surface above the hull's keel origin, midship) is precomputed once:

    C_i = a_i X(omega_i, beta_i - psi) e^{i (k_i (x_O cos beta_i + y_O sin beta_i) + phi_i)}

(psi the barge's nominal heading, X interpolated linearly in omega and in heading), turned into global
axes; each step then costs one complex exponential per component and a (6 x n) product:
F(t) = r(t) Re(sum_i C_i e^{-i omega_i t}), r the ramp. The force acts at O (fixed in the hull) and the
moment about it, in global axes, as Exudyn loads (time-dependent only: exact inside the implicit step,
set before each step at its end time). The excitation is linear: it is taken at the nominal pose
(first-order theory), so the barge's own displacement does not change its phase.

Databases (:mod:`cranes.bem`): Capytaine's convention Re(X e^{-i omega t}) with the incident elevation
Re(a e^{i k . x} e^{-i omega t}), the one :mod:`cranes.waves` uses. A single-body database holds
the hull at heading 0 (wave directions relative to the hull); its headings 0..180 deg are mirrored to
180..360 deg for a port-starboard symmetric hull (sway, roll, yaw change sign). A multibody database
(``cranesim hydro --together``) is in global axes with global wave directions and phases; the barge's
dofs are those named ``<barge>__Surge`` ... . Frequencies below the database's lowest take its lowest
frequency's X; above its highest the excitation is taken as zero (short waves: the shipped databases
end at 12.8 rad/s, where |X| is below 2 % of its peak) and the energy left out is reported.

Which database: the one given to the constructor, else the barge's ``hydrodynamics.database``, else
the shipped database of the paper's barge of the same name (``validation/data/bem/<name>.nc``). A
database of the same hull at another scale (or density) is Froude-scaled to the barge
(:func:`barge_coefficients`).
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import exudyn.itemInterface as eii
from numba import njit

from . import waves as wv
from .errors import CraneInputError
from .loads import Load

__all__ = ["WaveExcitationLoad", "sea_loads", "excitation_at", "barge_database", "barge_coefficients", "excitation_amplitudes", "SHIPPED_BEM"]

SHIPPED_BEM = Path(__file__).resolve().parent.parent / "validation" / "data" / "bem"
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
    r = scenario.water_density / coefs.water_density
    if abs(s - 1.0) < 1e-9 and abs(r - 1.0) < 1e-12:
        return coefs
    n = len(coefs.dofs)
    rot = np.array([1.0 if (i % 6) < 3 else 0.0 for i in range(n)])
    ex = np.where(rot > 0, s ** 2, s ** 3)                  # force or moment per metre of amplitude
    mm = np.outer(np.where(rot > 0, 1.0, s), np.where(rot > 0, 1.0, s)) * s ** 3
    scale = lambda a, f: None if a is None else np.asarray(a) * f
    return replace(coefs, omega=coefs.omega / math.sqrt(s), excitation=scale(coefs.excitation, r * ex),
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


def excitation_at(coefs, omega, heading, *, body=None, mirror=True) -> np.ndarray:
    """X (n, 6) complex at frequencies ``omega`` (n,) and wave directions ``heading`` (n,) (rad, in the
    database's frame), linear in both; zero above the database's frequencies, the lowest one's below."""
    if coefs.excitation is None:
        raise CraneInputError("the BEM database has no excitation_force (it was solved without diffraction)")
    idx, multi = _body_dofs(coefs, body) if body is not None else (np.arange(6), False)
    b, x = _heading_table(coefs, idx, mirror and not multi)
    w = np.asarray(coefs.omega, dtype=float)
    om = np.atleast_1d(np.asarray(omega, dtype=float))
    hd = np.mod(np.broadcast_to(np.asarray(heading, dtype=float), om.shape), 2 * math.pi)
    jw = np.clip(np.searchsorted(w, om) - 1, 0, w.size - 2)
    fw = np.clip((om - w[jw]) / (w[jw + 1] - w[jw]), 0.0, 1.0)
    jb = np.clip(np.searchsorted(b, hd, side="right") - 1, 0, b.size - 2)
    fb = (hd - b[jb]) / (b[jb + 1] - b[jb])
    out = ((1 - fw)[:, None] * ((1 - fb)[:, None] * x[jw, jb] + fb[:, None] * x[jw, jb + 1])
           + fw[:, None] * ((1 - fb)[:, None] * x[jw + 1, jb] + fb[:, None] * x[jw + 1, jb + 1]))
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
    c, s = math.cos(heading), math.sin(heading)
    R = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    x = np.concatenate([x[:, :3] @ R.T, x[:, 3:] @ R.T], axis=1)
    ph = comp.k * (position[0] * np.cos(comp.heading) + position[1] * np.sin(comp.heading)) + comp.phase
    return x * (comp.amplitude * np.exp(1j * ph))[:, None]


@njit(cache=True)
def _sea_forces(e, c_re, c_im, A, TT, rows, r, out):  # pragma: no cover (compiled)
    """out[b] = r Re(C[b] e) (6 per barge; C = c_re + i c_im); then for each drift row d (barge rows[d]):
    out[rows[d], (0, 1, 5)] += r^2 Re((TT[d] z) conj(sum z)), z = A[d] e (Newman, cranes.drift_load)."""
    nb, n = c_re.shape[0], e.shape[0]
    er, ei = e.real, e.imag
    for b in range(nb):
        for k in range(6):
            acc = 0.0
            for i in range(n):
                acc += c_re[b, k, i] * er[i] - c_im[b, k, i] * ei[i]
            out[b, k] = r * acc
    for d in range(A.shape[0]):
        zr_sum, zi_sum = 0.0, 0.0
        a0r, a0i, a1r, a1i, a2r, a2i = 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
        for i in range(n):
            ar, ai = A[d, i].real, A[d, i].imag
            zr = ar * er[i] - ai * ei[i]
            zi = ar * ei[i] + ai * er[i]
            zr_sum += zr
            zi_sum += zi
            a0r += TT[d, 0, i] * zr
            a0i += TT[d, 0, i] * zi
            a1r += TT[d, 1, i] * zr
            a1i += TT[d, 1, i] * zi
            a2r += TT[d, 2, i] * zr
            a2i += TT[d, 2, i] * zi
        g = r * r
        b = rows[d]        # Re((x + iy)(zr - i zi)) = x zr + y zi
        out[b, 0] += g * (a0r * zr_sum + a0i * zi_sum)
        out[b, 1] += g * (a1r * zr_sum + a1i * zi_sum)
        out[b, 5] += g * (a2r * zr_sum + a2i * zi_sum)


class Phasor:
    """e^{-i omega_i t} of a sea's components and its ramp factor, computed once per time and shared by the
    sea's loads (excitation and drift) within a step."""

    RESYNC = 1000
    """Steps of incremental rotation e(t + h) = e(t) e^{-i omega h} between exact evaluations (round-off ~1e-13)."""

    def __init__(self, comp: wv.WaveComponents):
        self.comp = comp
        self._w = np.asarray(comp.omega, dtype=float)
        self._t = None
        self._e = None
        self._r = 1.0
        self._h = None
        self._rot = None
        self._count = 0

    def at(self, t: float) -> tuple:
        """(ramp factor, e^{-i omega t} (n,)) at ``t`` (one complex product per component for a step of the
        same size as the last one, an exact exponential otherwise and every RESYNC steps)."""
        if t != self._t:
            h = None if self._t is None else t - self._t
            if h is not None and self._h is not None and abs(h - self._h) <= 1e-12 * max(1.0, abs(t)) \
                    and self._count < self.RESYNC:
                np.multiply(self._e, self._rot, out=self._e)
                self._count += 1
            else:
                self._e = np.exp(-1j * self._w * t)
                if h is not None and h > 0:
                    self._h, self._rot = h, np.exp(-1j * self._w * h)
                self._count = 0
            ramp = self.comp.ramp
            if t < 0.0:
                self._r = 0.0
            elif ramp > 0.0 and t < ramp:
                self._r = 0.5 * (1.0 - math.cos(math.pi * t / ramp))
            else:
                self._r = 1.0
            self._t = t
        return self._r, self._e


class WaveExcitationLoad(Load):
    """First-order wave excitation of every barge (module docstring).

    ``databases``: optional {barge name: path or Dataset}. ``components``: optional
    :class:`cranes.waves.WaveComponents` (default those of the scenario's ``waves``).
    """

    def __init__(self, databases=None, components=None, phasor=None):
        self.databases = dict(databases or {})
        self.comp = components if phasor is None else phasor.comp
        self.phasor = phasor
        self.items = []           # per barge: dict(C=(n, 6), force load, torque load)
        self._w = None
        self.left_out = {}
        self._drift = None        # an attached DriftLoad (Newman): its force goes through this load's kernel

    def add(self, asm):
        s = asm.scenario
        if self.comp is None:
            if s.waves is None:
                raise CraneInputError("WaveExcitationLoad needs a scenario with waves (or components)")
            self.comp = wv.components(s.waves, gravity=s.gravity)
        if self.phasor is None:
            self.phasor = Phasor(self.comp)
        self._w = np.asarray(self.comp.omega, dtype=float)
        mbs = asm.mbs
        for bi, (barge, info) in enumerate(zip(s.barges, asm.barges)):
            coefs = barge_coefficients(barge, s, self.databases.get(barge.name))
            body_name = getattr(getattr(barge, "hydrodynamics", None), "body", None)
            names = list(coefs.dofs)
            if any("__" in d for d in names):
                body_name = body_name or barge.name
            else:
                body_name = None
            o_hull = np.array([0.0, 0.0, barge.hull.draft])
            o_global = info.origin + info.Rh @ o_hull
            C = excitation_amplitudes(coefs, self.comp, position=o_global[:2], heading=barge.heading, body=body_name)
            above = self._w > float(coefs.omega[-1]) * (1 + 1e-12)
            self.left_out[barge.name] = float(0.5 * np.sum(self.comp.amplitude[above] ** 2) / max(self.comp.m0, 1e-300))
            body = asm.bodies[info.body]
            local = (o_hull - info.com).tolist()
            mk = mbs.AddMarker(eii.MarkerBodyRigid(bodyNumber=body.obj, localPosition=local))
            lf = mbs.AddLoad(eii.LoadForceVector(markerNumber=mk, loadVector=[0.0, 0.0, 0.0]))
            lt = mbs.AddLoad(eii.LoadTorqueVector(markerNumber=mk, loadVector=[0.0, 0.0, 0.0]))
            self.items.append(dict(C=np.ascontiguousarray(C.T), force=lf, torque=lt, barge=bi))
        C3 = np.array([it["C"] for it in self.items]).reshape(len(self.items), 6, self._w.size)
        self._c_re, self._c_im = np.ascontiguousarray(C3.real), np.ascontiguousarray(C3.imag)
        self._exc = np.zeros((len(self.items), 6))
        self._drift_arrays = (np.zeros((0, self._w.size), complex), np.zeros((0, 3, self._w.size)),
                              np.zeros(0, dtype=np.int64))

    def attach_drift(self, drift) -> bool:
        """Let this load apply ``drift``'s Newman force in its own compiled step (same phasor, same markers):
        one kernel call and one Exudyn update per barge and step for both. False if they do not share a phasor."""
        if drift.phasor is not self.phasor or drift.mode != "newman":
            return False
        self._drift = drift
        row_of = {it["barge"]: j for j, it in enumerate(self.items)}
        n = self._w.size
        self._drift_arrays = (np.array([it["A"] for it in drift.items], dtype=complex).reshape(len(drift.items), n),
                              np.array([it["TT"] for it in drift.items], dtype=float).reshape(len(drift.items), 3, n),
                              np.array([row_of[it["barge"]] for it in drift.items], dtype=np.int64))
        return True

    def excitation(self, t: float) -> list:
        """The excitation (6,) of each barge at time ``t`` (global axes, about O), N and N m."""
        r, e = self.phasor.at(t)
        # one (6 x n) product per barge: a stacked (6b x n) one crosses OpenBLAS's threading threshold and
        # was 400x slower on a loaded 2-core machine (measured 505 us against 1.3 us)
        return [r * (item["C"] @ e).real for item in self.items]

    def prepare(self, asm, t):
        mbs = asm.mbs
        out = self._exc
        if asm.static:
            out[:] = 0.0
        else:
            r, e = self.phasor.at(t)
            _sea_forces(e, self._c_re, self._c_im, *self._drift_arrays[:2], self._drift_arrays[2], r, out)
        for item, f in zip(self.items, out.tolist()):
            mbs.SetLoadParameter(item["force"], "loadVector", f[:3])
            mbs.SetLoadParameter(item["torque"], "loadVector", f[3:])

    def statics_iteration(self, asm):
        self.prepare(asm, 0.0)

    def static_problems(self, asm, *, failed):
        return [f"wave excitation of barge {name!r}: {100 * frac:.2g} % of the sea's variance lies above the BEM "
                f"database's highest frequency and excites nothing" for name, frac in self.left_out.items()
                if frac > 0.01 and not failed]


def sea_loads(scenario) -> list:
    """The load providers of the sea for ``scenario``: wave excitation (and drift) with waves, hull drag with
    a current; none in still water (what :func:`cranes.model.load_providers` appends)."""
    out = []
    if scenario is None:
        return out
    if scenario.waves is not None:
        phasor = Phasor(wv.components(scenario.waves, gravity=scenario.gravity))
        out.append(WaveExcitationLoad(phasor=phasor))
        mode = scenario.waves.drift
        if mode == "auto":
            from .drift_load import _same_scale, kochin_path
            paths = [kochin_path(b) for b in scenario.barges]
            ok = [p is not None and _same_scale(p, b) for p, b in zip(paths, scenario.barges)]
            mode = "newman" if any(ok) else "none"
        if mode != "none":
            from .drift_load import DriftLoad
            out.append(DriftLoad(mode, phasor=phasor))
    if scenario.current is not None and scenario.current.speed > 0:
        from .current_load import CurrentLoad
        out.append(CurrentLoad())
    return out
