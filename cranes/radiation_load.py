"""The radiation terms of the Cummins equation for barges with ``hydrodynamics.model = "bem"``.

    (M + A_inf) x'' + mu(t) + C x = F,     mu(t) = int_0^t K(t - tau) x'(tau) dtau

(Cummins 1962) with the infinite-frequency added mass A_inf (6 x 6, couplings included; the symmetric
part of the database's) and the memory force mu from a state-space fit of K (Perez & Fossen,
:func:`cranes.radiation.fit_radiation`: x_r' = a x_r + b u, mu = c x_r), identified from the
database's B(omega) and A(omega) - A_inf.

Coupling into the implicit integrator (no lag, no Python in Newton's loop): the memory states are
advanced exactly over each step with the velocity u linear in the step (:func:`cranes.radiation.discretise`):
x_r(t+h) = phi x_r(t) + g0 u(t) + g1 u(t+h). The memory force at the step's end is then a known part,
-c (phi x_r + g0 u(t)), plus -c g1 u(t+h): the first is a constant force during the step, the
second a constant damping matrix, both on one ``ObjectGenericODE2`` per barge whose mass matrix
carries A_inf (mapped onto the barge node by :mod:`cranes.body_map`). Newton thus sees the memory's
exact tangent; after each accepted step the states are advanced with the step's end velocity.
Stepping costs one (n_x x n_x) matrix-vector product per barge (41 to 48 states for the paper's
hulls).
"""
from __future__ import annotations

import functools
import math
import os
from pathlib import Path

import numpy as np
import exudyn.itemInterface as eii

from .body_map import mode_map
from .errors import CraneInputError
from .loads import Load

__all__ = ["RadiationLoad", "barge_database", "BargeDatabase"]

DOFS = ("Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw")


class BargeDatabase:
    """One barge's hydrodynamic coefficients (cranes.bem.HydroCoefficients), its radiation fit and its A_inf."""

    def __init__(self, coefs, fit, path):
        self.coefs, self.fit, self.path = coefs, fit, path
        a_inf = coefs.added_mass_infinite
        self.added_mass_infinite = 0.5 * (a_inf + a_inf.T)


@functools.lru_cache(maxsize=16)
def _load(path: str, mtime: float, body: str | None):
    from . import bem, radiation        # bem imports capytaine (the "hydro" extra)

    ds = bem.load_database(path)
    coefs = bem.coefficients(ds)
    names = list(coefs.dofs)
    if names != list(DOFS):
        prefix = f"{body}__" if body else None
        keep = [i for i, n in enumerate(names) if prefix and n.startswith(prefix)]
        if len(keep) != 6:
            bodies = sorted({n.split("__")[0] for n in names if "__" in n})
            raise CraneInputError(f"BEM database {path!r} holds the bodies {bodies!r}: hydrodynamics.body={body!r} "
                                  "must name one of them (solving the barges together is read per body: "
                                  "their interaction terms are not used)")
        coefs = _select(coefs, keep)
    if coefs.added_mass_infinite is None:
        raise CraneInputError(f"BEM database {path!r} has no infinite-frequency added mass: solve it with "
                              "cranesim hydro (infinite_frequency=True)")
    fit = radiation.fit_radiation(coefs)
    return coefs, fit


def _select(coefs, keep):
    from dataclasses import replace

    ix = np.ix_(keep, keep)
    return replace(coefs, added_mass=coefs.added_mass[:, ix[0], ix[1]], damping=coefs.damping[:, ix[0], ix[1]],
                   added_mass_infinite=None if coefs.added_mass_infinite is None
                   else coefs.added_mass_infinite[ix],
                   excitation=None if coefs.excitation is None else coefs.excitation[:, :, keep],
                   dofs=DOFS)


def barge_database(barge, scenario) -> BargeDatabase:
    """The database of a "bem" barge, checked against the scenario (depth, density, gravity)."""
    hd = barge.hydrodynamics
    path = Path(hd.database)
    if not path.is_file():
        raise CraneInputError(f"barge {barge.name!r}: hydrodynamics.database={str(path)!r} not found")
    coefs, fit = _load(str(path.resolve()), os.path.getmtime(path), hd.body or barge.name)
    for what, got, want in (("water density", coefs.water_density, scenario.water_density),
                            ("gravity", coefs.gravity, scenario.gravity)):
        if not math.isclose(got, want, rel_tol=1e-6):
            raise CraneInputError(f"barge {barge.name!r}: the BEM database {str(path)!r} was solved for {what} "
                                  f"{got!r}, the scenario has {want!r}")
    return BargeDatabase(coefs, fit, path)


class _Item:
    __slots__ = ("barge", "obj", "theta", "idx", "db", "x", "u", "t", "disc", "h", "zero")

    def __init__(self, barge, obj, theta, idx, db):
        self.barge, self.obj, self.theta, self.idx, self.db = barge, obj, theta, idx, db
        self.x = np.zeros(db.fit.n_states)
        self.u = np.zeros(6)
        self.t = 0.0
        self.disc = {}
        self.h = None
        self.zero = np.zeros(7)


class RadiationLoad(Load):
    """A_inf and the radiation memory of every "bem" barge (module docstring)."""

    def __init__(self):
        self.items: list[_Item] = []

    def add(self, asm):
        s, mbs = asm.scenario, asm.mbs
        for b, (barge, info) in enumerate(zip(s.barges, asm.barges)):
            if barge.hydrodynamics.model != "bem":
                continue
            db = barge_database(barge, s)
            body = asm.bodies[info.body]
            ep0 = np.asarray(mbs.GetNodeParameter(body.node, "referenceCoordinates"), dtype=float)[3:7]
            theta = mode_map(ep0, info.Rh, info.Rh @ info.o_local)
            mass = theta.T @ db.added_mass_infinite @ theta
            zeros = np.zeros((7, 7))
            obj = mbs.AddObject(eii.ObjectGenericODE2(nodeNumbers=[body.node], massMatrix=mass, stiffnessMatrix=zeros,
                                                      dampingMatrix=zeros, forceVector=np.zeros(7)))
            self.items.append(_Item(b, obj, theta, None, db))

    def setup(self, asm, loads):
        for item in self.items:
            start = asm.mbs.GetNodeODE2Index(asm.bodies[asm.barges[item.barge].body].node)
            item.idx = np.arange(start, start + 7)

    def added_mass_infinite(self, barge: int) -> np.ndarray | None:
        for item in self.items:
            if item.barge == barge:
                return item.db.added_mass_infinite
        return None

    def database(self, barge: int):
        for item in self.items:
            if item.barge == barge:
                return item.db
        return None

    def _velocity(self, asm, item):
        return item.theta @ asm.mbs.systemData.GetODE2Coordinates_t()[item.idx]

    def _step(self, item, h):
        key = round(h, 12)
        disc = item.disc.get(key)
        if disc is None:
            from .radiation import discretise

            if len(item.disc) > 8:
                item.disc.clear()
            disc = item.disc[key] = discretise(item.db.fit, h)
        return disc

    def start(self, asm):
        for item in self.items:
            item.x[:] = 0.0                # the memory starts empty: the body was at rest before t = 0
            item.t = 0.0
            item.u = self._velocity(asm, item)
            item.h = None

    def prepare(self, asm, t):
        mbs = asm.mbs
        for item in self.items:
            h = t - item.t
            if h <= 0.0:
                continue
            disc = self._step(item, h)
            if item.h != disc.dt:
                mbs.SetObjectParameter(item.obj, "dampingMatrix", item.theta.T @ disc.damping_step @ item.theta)
                item.h = disc.dt
            known = -(disc.c @ (disc.phi @ item.x + disc.g0 @ item.u))
            mbs.SetObjectParameter(item.obj, "forceVector", item.theta.T @ known)

    def update(self, asm, t=0.0):
        if asm.static:
            return
        for item in self.items:
            u1 = self._velocity(asm, item)
            h = t - item.t
            if h > 0.0:
                disc = self._step(item, h)
                item.x = disc.phi @ item.x + disc.g0 @ item.u + disc.g1 @ u1
                item.t = t
            item.u = u1

    def memory_force(self, barge: int) -> np.ndarray:
        """The current radiation memory force -c x_r on ``barge`` (heading frame, at the database's
        reference point), N and N m; zeros for a barge without BEM hydrodynamics."""
        for item in self.items:
            if item.barge == barge:
                return -(item.db.fit.c @ item.x)
        return np.zeros(6)

    def statics_begin(self, asm):
        for item in self.items:
            asm.mbs.SetObjectParameter(item.obj, "forceVector", item.zero)
            asm.mbs.SetObjectParameter(item.obj, "dampingMatrix", np.zeros((7, 7)))
            item.h = None

    def statics_iteration(self, asm):
        """Nothing moves in the statics: the memory is empty."""
