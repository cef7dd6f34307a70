"""Unilateral contact of lifted objects with surfaces (a barge's deck, a fixed platform, the seabed): a load
provider (issue 23).

Each contact point is Exudyn's ``CartesianSpringDamper`` between a marker on the surface (ground, or the
barge body for a deck) and the object's point, compression only (in a run by a law evaluated in the Newton
iterations, :mod:`cranes.loads._unilateral`; in the statics by switching between the outer iterations):
normal stiffness k and damping c along the global z (a deck's tilt of a few degrees is neglected in the
contact's direction), and, with friction, a tangential
stick spring of the same stiffness whose anchor slides so that its force stays within mu N (elastic-
plastic Coulomb friction: it holds an object at rest on a heeled deck, which a velocity-regularised
friction cannot). A point's connector is on while the point is over the surface's extent (decided at the
step's start), and its surface marker follows it until it touches.

Channels: ``contact_force`` (normal force per point, N; names 'object@surface:i'), ``clearance`` (per
contact: over the surface, the lowest of the object's outline points above it; beside a bounded surface, the
distance from the outline to its rectangle, m). Lift-off (all of an
object's points on a surface free) and set-down are reported as they happen.
"""
from __future__ import annotations

import math

import numpy as np
import exudyn.itemInterface as eii

from ..engine.load import Load
from . import _contact_jit as _cjit
from ._unilateral import compression_only
from ..scenario.lifting import surface_level

__all__ = ["Contacts", "REACH", "REACH_TIME"]

REACH = 0.01
"""m: in a run, a point's connector is on while the point is over its surface and less than ``REACH + REACH_TIME x``
its approach speed above it (or below it). Farther up its compression-only law gives no force anyway; off, it costs
nothing per step and its surface marker need not follow it (issue 23, "Speed"). A point found below its surface
while its connector was off (it came closer than that within one step) is reported (:meth:`Contacts.problems`)."""

REACH_TIME = 0.1
"""s: see :data:`REACH` (ten steps of dt = 0.01 s)."""



def _bounds(extent):
    """A surface's rectangle (x_min, x_max, y_min, y_max), unbounded (None): the whole plane."""
    return tuple(extent) if extent is not None else (-math.inf, math.inf, -math.inf, math.inf)


def _work(n):
    """The work arrays of :func:`cranes.loads._contact_jit.gaps` for n points."""
    return (np.zeros((n, 3)), np.zeros((n, 3)), np.zeros(n), np.zeros(n, dtype=np.bool_), np.zeros(n), np.zeros((3, 3)),
            np.zeros((3, 3)))


class Contacts(Load):
    """Every contact of the scenario. ``pairs``: one dict per contact (object body, surface, its points'
    indices, outline points, whether it touches)."""

    prepare_after_step = True        # prepare(t) reads only the accepted state (cranes.engine.load): no pre-step callback

    def __init__(self):
        self.points: list[dict] = []
        self.pairs: list[dict] = []
        self._said = set()

    def add(self, asm):
        s, mbs = asm.scenario, asm.mbs
        objects = {o.name: o for o in s.objects}
        surfaces = {x.name: x for x in s.surfaces}
        barges = {b.name: b for b in s.barges}
        for c in s.contacts:
            o, surf = objects[c.object], surfaces[c.surface]
            body = asm.body_index(o.name)
            pts = np.array(c.points) if c.points is not None else o.shape.bottom_points()
            first = len(self.points)
            if surf.kind == "deck":
                bi = asm.barge_index(surf.barge)
                base, level = asm.bodies[asm.barges[bi].body], surf.level if surf.level is not None else \
                    barges[surf.barge].hull.depth
            else:
                bi, base, level = None, None, surface_level(surf, barges)
            R = o.rotation_matrix()
            for i, p in enumerate(pts):
                local = np.asarray(p, dtype=float) - np.array(o.cog)
                start = asm.bodies[body].com + R @ local
                m1 = mbs.AddMarker(eii.MarkerBodyPosition(bodyNumber=asm.bodies[body].obj, localPosition=local.tolist()))
                if base is None:
                    m0 = mbs.AddMarker(eii.MarkerBodyPosition(bodyNumber=asm.ground,
                                                              localPosition=[start[0], start[1], level]))
                else:
                    m0 = mbs.AddMarker(eii.MarkerBodyPosition(bodyNumber=base.obj, localPosition=[0.0, 0.0, 0.0]))
                kt = c.stiffness if c.friction > 0 else 0.0
                conn = mbs.AddObject(eii.ObjectConnectorCartesianSpringDamper(
                    markerNumbers=[m0, m1], stiffness=[kt, kt, c.stiffness], damping=[0.0, 0.0, c.damping],
                    offset=[0.0, 0.0, 0.0], activeConnector=False))
                self.points.append(dict(name=f"{c.name}:{i}", index=len(self.points), obj=conn, m0=m0, body=body,
                                        local=local, spec=c,
                                        surface=surf, barge=bi, level=level, active=False, offset=np.zeros(3)))
            extent = surf.extent
            if extent is None and surf.kind == "deck":            # a deck covers its hull
                hull = barges[surf.barge].hull
                extent = (-0.5 * hull.length, 0.5 * hull.length, -0.5 * hull.breadth, 0.5 * hull.breadth)
            self.pairs.append(dict(name=c.name, body=body, outline=o.points() - np.array(o.cog), surface=surf, barge=bi,
                                   level=level, points=range(first, len(self.points)), touching=None, extent=extent))
        if self.points:
            self._law_fn = compression_only(mbs)

    def idle(self, asm):
        return not self.points

    def periods(self, asm) -> dict:
        """Each object's period on its contact points' normal stiffness (for the time-step check), s."""
        objects = {o.name: o for o in asm.scenario.objects}
        out = {}
        for c in asm.scenario.contacts:
            o = objects[c.object]
            n = len(c.points) if c.points is not None else len(o.shape.bottom_points())
            out[f"object {c.object!r} on {c.surface!r}"] = 2 * math.pi * math.sqrt(o.mass / (n * c.stiffness))
        return out

    def setup(self, asm, loads):
        n = len(self.points)
        self._local = np.array([p["local"] for p in self.points], dtype=float).reshape(n, 3)
        self._p_start = np.array([asm.q_start[p["body"]] for p in self.points], dtype=np.int64)
        self._p_ref = np.array([asm.q_ref[p["body"]] for p in self.points], dtype=float).reshape(n, 7)
        decks = [asm.barges[p["barge"]] if p["barge"] is not None else None for p in self.points]
        self._s_start = np.array([asm.q_start[d.body] if d is not None else -1 for d in decks], dtype=np.int64)
        self._s_ref = np.array([asm.q_ref[d.body] if d is not None else np.zeros(7) for d in decks],
                               dtype=float).reshape(n, 7)
        self._s_com = np.array([d.com if d is not None else np.zeros(3) for d in decks], dtype=float).reshape(n, 3)
        self._level = np.array([p["level"] for p in self.points], dtype=float)
        extent = {}
        for pair in self.pairs:
            for i in pair["points"]:
                extent[i] = _bounds(pair["extent"])
        self._extent = np.array([extent[i] for i in range(n)], dtype=float).reshape(n, 4)
        self._work = _work(n)
        # the connectors' friction offsets as one array (each point's "offset" a view of its row) and the surface
        # markers' local positions (start() reads them from Exudyn; _touch() moves them): their stretches in one call
        self._offset = np.zeros((n, 3))
        for i, p in enumerate(self.points):
            self._offset[i] = p["offset"]
            p["offset"] = self._offset[i]
        self._m0 = np.zeros((n, 3))
        self._dv = (np.zeros((n, 3)), np.zeros((n, 3)))
        self._active = np.array([p["active"] for p in self.points], dtype=np.bool_)
        self._switching = (np.zeros(n, dtype=np.bool_), np.zeros(n, dtype=np.int64))
        # the objects' outlines against their surfaces (the clearances), in the same arrays
        outline = [(pair, o) for pair in self.pairs for o in pair["outline"]]
        m = len(outline)
        deck = [asm.barges[pair["barge"]] if pair["barge"] is not None else None for pair, _ in outline]
        self._outline = dict(
            p_start=np.array([asm.q_start[pair["body"]] for pair, _ in outline], dtype=np.int64),
            p_ref=np.array([asm.q_ref[pair["body"]] for pair, _ in outline], dtype=float).reshape(m, 7),
            local=np.array([o for _, o in outline], dtype=float).reshape(m, 3),
            s_start=np.array([asm.q_start[d.body] if d is not None else -1 for d in deck], dtype=np.int64),
            s_ref=np.array([asm.q_ref[d.body] if d is not None else np.zeros(7) for d in deck], dtype=float).reshape(m, 7),
            s_com=np.array([d.com if d is not None else np.zeros(3) for d in deck], dtype=float).reshape(m, 3),
            level=np.array([pair["level"] for pair, _ in outline], dtype=float),
            extent=np.array([_bounds(pair["extent"]) for pair, _ in outline], dtype=float).reshape(m, 4),
            first=np.cumsum([0] + [len(pair["outline"]) for pair in self.pairs]).astype(np.int64), work=_work(m))
        self.late, self._late_said, self._ran = 0, 0, False

    def start(self, asm):
        """A run: the compression-only law in the Newton iterations (cranes.loads._unilateral); a point's connector is
        on while the point is over its surface (its extent), and its surface marker follows it until it touches."""
        self._said = set()
        self.late, self._late_said, self._ran = 0, 0, False
        for i, p in enumerate(self.points):
            self._m0[i] = asm.mbs.GetMarkerParameter(p["m0"], "localPosition")
        for pair in self.pairs:
            pair["touching"] = None
        self._set_law(asm, True)

    def _set_law(self, asm, run: bool):
        for p in self.points:
            asm.mbs.SetObjectParameter(p["obj"], "springForceUserFunction", self._law_fn if run else 0)

    def save_state(self, asm) -> dict:
        return {"offsets": np.array([p["offset"] for p in self.points]).reshape(-1, 3),
                "active": np.array([p["active"] for p in self.points], dtype=float)}

    def restore_state(self, asm, state):
        for p, off, a in zip(self.points, state["offsets"], state["active"]):
            p["offset"][:] = off
            self._switch(asm, p, bool(a))
            asm.mbs.SetObjectParameter(p["obj"], "offset", p["offset"].tolist())

    # ------------------------------------------------------------------ geometry
    def _gaps(self, asm, q, qt=None):
        """Every contact point at once (:func:`cranes.loads._contact_jit.gaps`): (global points (n, 3), heights above
        their surfaces' planes (n,), the points beneath them in their surfaces' frames (n, 3), whether each is over its
        surface (n,), normal velocities relative to the surfaces (n,; zero where ``qt`` is None)). The arrays are
        reused by the next call."""
        pos, under, gap, inside, vn, R, Rs = self._work
        if qt is None:
            qt = np.zeros_like(q)
        _cjit.gaps(q, qt, self._p_start, self._p_ref, self._local, self._s_start, self._s_ref, self._s_com,
                   self._level, self._extent, pos, under, gap, inside, vn, R, Rs)
        return pos, gap, under, inside, vn

    def resting_bodies(self, asm, within: float = 0.01) -> set:
        """Bodies with a contact point over its surface and less than ``within`` m above it (or below) now: objects
        that start on a support (the rigging's statics do not hang them on their slings, cranes.loads.rigging)."""
        _, gap, _, inside, _ = self._gaps(asm, asm.coordinates())
        return {p["body"] for p, g, i in zip(self.points, gap.tolist(), inside.tolist()) if i and g < within}

    def _switch(self, asm, p, active):
        if active != p["active"]:
            asm.mbs.SetObjectParameter(p["obj"], "activeConnector", active)
            p["active"] = active
            self._active[p["index"]] = active

    def prepare(self, asm, t):
        """Each point on while it is below its surface (and over it); in a run while it is within reach of it
        (:data:`REACH`), the law being compression-only. At touch-down (and while it approaches within reach) the
        surface marker is put under the point, where the friction's stick anchor starts."""
        if not self.points:
            return
        static = asm.static
        q = asm.coordinates()
        X, gap, under, inside, vn = self._gaps(asm, q, None if static else asm.mbs.systemData.GetODE2Coordinates_t())
        on, todo = self._switching
        for i in todo[:_cjit.switches(gap, vn, inside, self._active, static, REACH, REACH_TIME, on, todo)].tolist():
            # statics: on while below the surface (switched between the iterations); a run: while within reach (the
            # law is compression-only), the marker put under the point until it touches (the stick anchor)
            p, o = self.points[i], bool(on[i])
            if o and (not p["active"] or (not static and gap[i] > 0.0)):
                if not static and not p["active"] and gap[i] < 0.0 and self._ran:
                    self.late += 1          # it came within reach and through its surface in one step
                self._touch(asm, p, X[i], under[i])
            self._switch(asm, p, o)
        self._ran = not static

    def _touch(self, asm, p, x, under):
        """Touch-down: the surface marker under the point, the stick anchor there."""
        mbs = asm.mbs
        if p["barge"] is None:
            at = [float(x[0]), float(x[1]), p["level"]]
        else:
            at = (under - asm.barges[p["barge"]].com).tolist()     # from the barge body's centre of mass
        mbs.SetMarkerParameter(p["m0"], "localPosition", at)
        self._m0[p["index"]] = at
        if p["offset"].any():        # (a point in the air is touched every step: its offset is already 0)
            p["offset"][:] = 0.0
            mbs.SetObjectParameter(p["obj"], "offset", [0.0, 0.0, 0.0])

    def update(self, asm, t):
        """Friction: a stick anchor whose force exceeds mu N slides to the friction cone's edge."""
        held = [(i, p) for i, p in enumerate(self.points) if p["active"] and p["spec"].friction != 0.0]
        if not held:                # (off: more than REACH above its surface)
            return
        mbs = asm.mbs
        d, v = self._stretches(asm)
        for i, p in held:
            dz = float(d[i, 2])
            if dz >= 0.0:
                continue
            spec = p["spec"]
            mu, k = spec.friction, spec.stiffness
            normal = max(0.0, -(k * dz + spec.damping * float(v[i, 2])))
            tang = k * math.hypot(float(d[i, 0]), float(d[i, 1]))
            if tang > mu * normal:
                scale = 1.0 - (mu * normal) / tang
                p["offset"][:2] += scale * d[i, :2]
                mbs.SetObjectParameter(p["obj"], "offset", p["offset"].tolist())

    def _stretches(self, asm):
        """Every point's connector at once: (p1 - p0 - offset, v1 - v0) (n, 3), global, as Exudyn's Displacement and
        Velocity outputs of a ``CartesianSpringDamper`` (the offset taken off: checked, p1 - p0 = 0.1 with an offset
        0.05 reads 0.05) from :func:`cranes.loads._contact_jit.stretches`; the arrays are reused by the next call."""
        d, v = self._dv
        pos, under, gap, inside, vn, R, Rs = self._work
        _cjit.stretches(asm.coordinates(), asm.mbs.systemData.GetODE2Coordinates_t(), self._p_start, self._p_ref,
                        self._local, self._s_start, self._s_ref, self._m0, self._offset, d, v, R, Rs)
        return d, v

    def statics_begin(self, asm):
        self._set_law(asm, False)
        self._first = True

    def statics_iteration(self, asm):
        """As a run's step; in the first equilibrium iteration a point that starts within 1 cm above its surface is
        on too (an object placed on its support, not exactly at its settled height, is drawn onto it)."""
        self.prepare(asm, 0.0)
        if getattr(self, "_first", False):
            self._first = False
            X, gap, under, inside, _ = self._gaps(asm, asm.coordinates())
            for i, p in enumerate(self.points):
                if inside[i] and 0.0 <= gap[i] < 0.01:
                    self._touch(asm, p, X[i], under[i])
                    self._switch(asm, p, True)
        self.update(asm, 0.0)

    # ------------------------------------------------------------------ outputs
    def _in_touch(self, asm):
        """Per point: its connector's (displacement, velocity) (:meth:`_stretches`) where it is on, else None. (Its
        displacement is the global one from its surface marker, which on a heeled deck differs from the height along
        the deck's normal by the heel times how far the point slid from its stick anchor: the law's own.)"""
        d, v = self._stretches(asm)
        return [(d[i].copy(), v[i].copy()) if p["active"] else None for i, p in enumerate(self.points)]

    def normal_forces(self, asm) -> np.ndarray:
        out = np.zeros(len(self.points))
        for i, (p, dv) in enumerate(zip(self.points, self._in_touch(asm))):
            if dv is not None and dv[0][2] < 0.0:
                d, v = dv
                out[i] = max(0.0, -(p["spec"].stiffness * d[2] + p["spec"].damping * v[2]))
        return out

    def clearances(self, asm) -> np.ndarray:
        """Per contact, the gap between the object's outline and the surface, m: over the surface the height of the
        lowest outline point above it (negative: into it); beside it (a bounded surface: a deck, a platform) the
        distance from the nearest outline point to the surface's rectangle (so a module hanging beside a platform,
        below its level, is not read as inside it). :func:`cranes.loads._contact_jit.clearances`."""
        o = self._outline
        q = asm.coordinates()
        pos, under, gap, inside, vn, R, Rs = o["work"]
        _cjit.gaps(q, np.zeros_like(q), o["p_start"], o["p_ref"], o["local"], o["s_start"], o["s_ref"], o["s_com"],
                   o["level"], o["extent"], pos, under, gap, inside, vn, R, Rs)
        out = np.zeros(len(self.pairs))
        _cjit.clearances(under, gap, o["extent"], o["first"], out)
        return out

    def names(self):
        return {"contact_names": tuple(p["name"] for p in self.points),
                "clearance_names": tuple(pair["name"] for pair in self.pairs)}

    def channel_shapes(self):
        return {"contact_force": (len(self.points),), "clearance": (len(self.pairs),)}

    def record(self, asm):
        return {"contact_force": self.normal_forces(asm), "clearance": self.clearances(asm)}

    def problems(self, asm, t):
        out = []
        if self.late > self._late_said:
            out.append(f"{self.late - self._late_said} contact point(s) reached their surface while their connector was "
                       f"off, by t={t:.4g} s (each came closer than REACH = {REACH:g} m + REACH_TIME = {REACH_TIME:g} s x "
                       "its approach speed within one step: the time step is too long for the contact)")
            self._late_said = self.late
        dv = self._in_touch(asm) if self.pairs else []
        for pair in self.pairs:
            touching = any(dv[i] is not None and dv[i][0][2] < 0.0 for i in pair["points"])
            was = pair["touching"]
            pair["touching"] = touching
            key = (pair["name"], touching)
            if was is None or was == touching or key in self._said:
                continue
            self._said.add(key)        # the first lift-off and set-down of each contact (all: cranes.output.lift)
            obj, surf = pair["name"].split("@")
            out.append(f"object {obj!r} {'set down on' if touching else 'lifted off'} {surf!r} at t={t:.4g} s")
        return out

