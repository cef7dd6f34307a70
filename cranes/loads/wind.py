"""Wind drag on the hulls' above-water parts with the relative velocity (a Load; issue 24, item 1).

Per barge, in its nominal heading frame, with the wind's speed U(t) at the centre P of the above-water side
(midship, half-way up the freeboard: hull-frame z = (draft + depth) / 2) from its mean profile and its gusts
(:class:`cranes.hydro.wind.Wind`), and the velocity v of P, u = U - v:

    F_x = 1/2 rho_air C_x A_x |u_x| u_x,   F_y = 1/2 rho_air C_y A_y |u_y| u_y,

A_x = breadth x freeboard (frontal), A_y = length x freeboard (lateral), C_x, C_y the wind's ``hull_drag``
(an assumption, 1.0 by default). Acting at P, the force heels and trims the barge through its height above
the centre of gravity. As the current's drag (:mod:`cranes.loads.current`), the implicit step gets the drag's
tangent: the force is linearised at the last accepted velocity and applied as a damper plus a constant load,
and the statics see the mean wind (no gust, v = 0), so the equilibrium carries the wind's mean offset and heel.
Gusts follow the step's end time (prepared after the accepted step).

The crane members (rods of diameter D = 2 x their ``radius`` and length L) carry the cross-flow drag at their
centre, with the relative velocity u = U(z) d - v of the centre (d the wind's direction, z the centre's
height, v its velocity) and its component normal to the member's axis e, u_n = u - (u . e) e:

    F = 1/2 rho_air C_D D L |u_n| u_n,   C_D = MEMBER_DRAG = 1.0

(an assumption: a smooth circular cylinder at subcritical Reynolds numbers; the projected area D L is the
solid rod's, not a lattice boom's). It follows the member as it luffs or slews, and is applied explicitly
(computed from the accepted state after each step: air drag is far too weak to need the implicit tangent);
the statics see the mean wind at rest. The gusts are those at the centre's initial height.

A lifted object with a shape carries, at its centre of gravity, per axis i of its own frame the drag
1/2 rho_air C A_i |u_i| u_i (A_i its shape's projected area along that axis, C = OBJECT_DRAG = 1.0, an
assumption), with its centre's relative velocity, explicitly as the members' (no moment: the shape's centre
is taken at the centre of gravity).
"""
from __future__ import annotations

import numpy as np

import exudyn.itemInterface as eii

from ..engine.load import Load
from ..hydro.drag import MEMBER_DRAG, OBJECT_DRAG, above_water, hull_drag, member_drag, object_drag
from .current import add_drag_point, set_drag

__all__ = ["WindLoad", "above_water", "member_drag", "MEMBER_DRAG", "object_drag", "OBJECT_DRAG"]
# the drag functions live in cranes.hydro.drag (the screen linearises the same ones); re-exported here


class WindLoad(Load):
    """Wind drag on every barge's above-water hull (module docstring)."""

    prepare_after_step = True        # prepare(t) reads t and the accepted state (cranes.engine.load)

    def __init__(self):
        self.items = []
        self.members = []
        self.objects = []

    @classmethod
    def for_scenario(cls, scenario):
        """The hull drag of ``scenario``'s wind, or None without one."""
        wind = getattr(scenario, "wind", None)
        if wind is None or wind.speed == 0.0:
            return None
        return cls()

    def add(self, asm):
        s = asm.scenario
        wind = s.wind
        direction = np.array([np.cos(wind.heading), np.sin(wind.heading), 0.0])
        for barge, info in zip(s.barges, asm.barges):
            a_x, a_y, z_p = above_water(barge.hull)
            p_hull = np.array([0.0, 0.0, z_p])
            height = max(float((info.origin + info.Rh @ p_hull)[2]), 1e-3)      # above the still water
            obj, load = add_drag_point(asm, info, p_hull)
            t_g, u_g = wind.gusts(height)
            self.items.append(dict(obj=obj, load=load, Rh=info.Rh, e=(info.Rh.T @ direction)[:2],
                                   mean=float(wind.mean_speed(height)), gust_t=t_g, gust_u=u_g,
                                   period=float(wind.gust_duration), areas=(a_x, a_y), cd=wind.hull_drag,
                                   damping=np.zeros((6, 6)), force=np.zeros(2), height=height))
        self._rho = wind.air_density
        self._direction = direction
        for j in getattr(asm, "joints", ()):
            barge = s.barge(j["barge"])
            member = next((m for m in barge.members if m.name == j["member"]), None)
            if member is None:          # a slewing house's joint (cranes.engine.lift_bodies): no wind area of its own
                continue
            body = asm.bodies[j["body"]]
            marker = asm.mbs.AddMarker(eii.MarkerBodyPosition(bodyNumber=body.obj, localPosition=[0.0, 0.0, 0.0]))
            height = max(float(body.com[2]), 1e-3)
            t_g, u_g = wind.gusts(height)
            self.members.append(dict(name=f"{barge.name}.{member.name}", body=j["body"], diameter=2.0 * member.radius,
                                     length=member.length, gust_t=t_g, gust_u=u_g, period=float(wind.gust_duration),
                                     load=asm.mbs.AddLoad(eii.LoadForceVector(markerNumber=marker,
                                                                              loadVector=[0.0, 0.0, 0.0])),
                                     force=np.zeros(3)))
        for o in s.objects:
            if o.shape is None:
                continue
            b = asm.body_index(o.name)
            marker = asm.mbs.AddMarker(eii.MarkerBodyPosition(bodyNumber=asm.bodies[b].obj, localPosition=[0.0, 0.0, 0.0]))
            height = max(float(asm.bodies[b].com[2]), 1e-3)
            t_g, u_g = wind.gusts(height)
            self.objects.append(dict(name=o.name, body=b, areas=np.array(o.shape.projected_areas()), gust_t=t_g,
                                     gust_u=u_g, period=float(wind.gust_duration), force=np.zeros(3),
                                     load=asm.mbs.AddLoad(eii.LoadForceVector(markerNumber=marker,
                                                                              loadVector=[0.0, 0.0, 0.0]))))

    def speed(self, item, t: float) -> float:
        """The wind speed (m/s) at the item's centre at time ``t``: mean plus gust (the gust series repeats)."""
        return item["mean"] + float(np.interp(t % item["period"], item["gust_t"], item["gust_u"]))

    def _set(self, asm, t, static):
        for it in self.items:
            u = it["mean"] if static else self.speed(it, t)
            set_drag(asm.mbs, it, u * it["e"], self._rho, static)
        if not self.members and not self.objects:
            return
        wind = asm.scenario.wind
        q = asm.coordinates()
        q_t = None if static else asm.mbs.systemData.GetODE2Coordinates_t()
        for it in self.objects:
            u, R = self._relative_wind(asm, it, wind, q, q_t, t, static)
            it["force"] = object_drag(u, R, self._rho, it["areas"])
            asm.mbs.SetLoadParameter(it["load"], "loadVector", it["force"].tolist())
        for it in self.members:
            u, R = self._relative_wind(asm, it, wind, q, q_t, t, static)
            it["force"] = member_drag(u, R[:, 0], self._rho, it["diameter"], it["length"])
            asm.mbs.SetLoadParameter(it["load"], "loadVector", it["force"].tolist())

    def _relative_wind(self, asm, it, wind, q, q_t, t, static):
        """(the wind's velocity relative to body ``it``'s centre (3,), its rotation): the mean wind at the centre's
        height (plus the gust in a run), less the centre's velocity (none in the statics)."""
        p, R = asm.pose(it["body"], q)
        speed = float(wind.mean_speed(max(float(p[2]), 1e-3)))
        if not static:
            speed += float(np.interp(t % it["period"], it["gust_t"], it["gust_u"]))
        u = speed * self._direction
        if q_t is not None:
            i = asm.q_start[it["body"]]
            u = u - np.asarray(q_t[i:i + 3], dtype=float)
        return u, R

    def start(self, asm):
        self._set(asm, 0.0, False)

    def prepare(self, asm, t):
        self._set(asm, t, asm.static)

    def statics_iteration(self, asm):
        self._set(asm, 0.0, True)

    def statics_end(self, asm):
        self._set(asm, 0.0, True)

    def object_forces(self) -> dict:
        """{object: the drag (3,) N, global frame, last set} on each lifted object with a shape."""
        return {it["name"]: it["force"].copy() for it in self.objects}

    def member_forces(self) -> dict:
        """{member: the drag (3,) N, global frame, last set} on each crane member."""
        return {it["name"]: it["force"].copy() for it in self.members}

    def steady_drag(self) -> list:
        """The mean wind's drag (2,) on each barge at rest, heading frame, N."""
        return [hull_drag(it["mean"] * it["e"], self._rho, it["cd"], it["areas"])[0] for it in self.items]
