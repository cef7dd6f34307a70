"""First-order wave excitation on each barge from its BEM database's X(omega, heading) (a Load).

For every wave component i (omega_i, amplitude a_i, phase phi_i, direction beta_i; :mod:`cranes.hydro.waves`)
and every barge, the complex amplitude of the excitation about the database's reference point O (the
free surface above the hull's keel origin, midship) is precomputed once:

    C_i = a_i X(omega_i, beta_i - psi) e^{i (k_i (x_O cos beta_i + y_O sin beta_i) + phi_i)}

(psi the barge's nominal heading, X between the database's frequencies and headings as
:func:`cranes.hydro.rao.excitation_at` interpolates it: relative to the incident wave at a point along the wave's
direction, cubic in omega, linear in heading), turned into global axes; each step then costs one complex
exponential per component and a (6 x n) product:
F(t) = r(t) Re(sum_i C_i e^{-i omega_i t}), r the ramp. The force acts at O (fixed in the hull) and the
moment about it, in global axes, as Exudyn loads (time-dependent only: exact inside the implicit step,
set before each step at its end time). The excitation is linear: it is taken at the nominal pose
(first-order theory), so the barge's own displacement does not change its phase.

Databases (:mod:`cranes.hydro.bem`): Capytaine's convention Re(X e^{-i omega t}) with the incident elevation
Re(a e^{i k . x} e^{-i omega t}), the one :mod:`cranes.hydro.waves` uses. A single-body database holds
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

from ..hydro import waves as wv
from ..errors import CraneInputError
from ..engine.load import Load
from ..hydro.rao import (SHIPPED_BEM, barge_coefficients, barge_database, database_length, excitation_amplitudes,
                         excitation_at)
from ..hydro.waves import Phasor

__all__ = ["WaveExcitationLoad", "excitation_at", "barge_database", "barge_coefficients", "excitation_amplitudes", "SHIPPED_BEM"]

@njit(cache=True, fastmath={"reassoc", "contract"})
def _sea_forces(e, rot, rotate, c_re, c_im, A, TT, rows, r, out):  # pragma: no cover (compiled)
    """First, where ``rotate``, e *= rot in place (the phasor's step, cranes.hydro.waves.Phasor.pending); then
    out[b] = r Re(C[b] e) (6 per barge; C = c_re + i c_im); then for each drift row d (barge rows[d]):
    out[rows[d], (0, 1, 5)] += r^2 Re((TT[d] z) conj(sum z)), z = A[d] e (Newman, cranes.loads.drift).

    Its sums over the components may be reassociated (``fastmath`` reassoc and contract only: NaN and
    infinity keep their meaning) so that they vectorise: 5.4 -> 2.7 us per call for 400 components and
    two barges, the same forces to round-off (~1e-15 of the largest)."""
    nb, n = c_re.shape[0], e.shape[0]
    if rotate:
        for i in range(n):
            e[i] *= rot[i]
    for b in range(nb):
        for k in range(6):
            acc = 0.0
            for i in range(n):
                acc += c_re[b, k, i] * e[i].real - c_im[b, k, i] * e[i].imag
            out[b, k] = r * acc
    for d in range(A.shape[0]):
        zr_sum, zi_sum = 0.0, 0.0
        a0r, a0i, a1r, a1i, a2r, a2i = 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
        for i in range(n):
            er, ei = e[i].real, e[i].imag
            ar, ai = A[d, i].real, A[d, i].imag
            zr = ar * er - ai * ei
            zi = ar * ei + ai * er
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


class WaveExcitationLoad(Load):
    """First-order wave excitation of every barge (module docstring).

    ``databases``: optional {barge name: path or Dataset}. ``components``: optional
    :class:`cranes.hydro.waves.WaveComponents` (default those of the scenario's ``waves``).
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

    @classmethod
    def for_scenario(cls, scenario):
        """The load of ``scenario``'s waves (sharing its components' phasor), or None in still water."""
        if scenario is None or scenario.waves is None:
            return None
        return cls(phasor=Phasor(wv.components(scenario.waves, gravity=scenario.gravity)))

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

    prepare_after_step = True        # prepare(t) reads only t (cranes.engine.load.Load): no pre-step callback

    def prepare(self, asm, t):
        mbs = asm.mbs
        out = self._exc
        if asm.static:
            out[:] = 0.0
        else:
            r, e, rot, rotate = self.phasor.pending(t)      # the phasor's step is taken by the kernel
            _sea_forces(e, rot if rotate else e, rotate, self._c_re, self._c_im, *self._drift_arrays[:2],
                        self._drift_arrays[2], r, out)
        for item, f in zip(self.items, out.tolist()):
            mbs.SetLoadParameter(item["force"], "loadVector", f[:3])
            mbs.SetLoadParameter(item["torque"], "loadVector", f[3:])

    def statics_iteration(self, asm):
        self.prepare(asm, 0.0)

    def static_problems(self, asm, *, failed):
        return [f"wave excitation of barge {name!r}: {100 * frac:.2g} % of the sea's variance lies above the BEM "
                f"database's highest frequency and excites nothing" for name, frac in self.left_out.items()
                if frac > 0.01 and not failed]

