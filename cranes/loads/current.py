"""Current drag on the hulls with the relative velocity (a Load).

Per barge, in its nominal heading frame (x forward, y to port), with the current's velocity U taken at
mid-draft (its depth profile, :class:`cranes.hydro.waves.Current`) and the velocity v of the waterplane
centre O, u = U - v:

    F_x = 1/2 rho C_x A_x |u_x| u_x,   F_y = 1/2 rho C_y A_y |u_y| u_y,

A_x = breadth x draft (frontal), A_y = length x draft (lateral), C_x, C_y the scenario's
``current.hull_drag_coefficients``, acting at O (no yaw moment: the hull's centre of lateral area
is midship for these symmetric hulls; the hull's yaw is neglected in the areas).

The implicit step gets the drag's tangent: after every accepted step the force is linearised at the
current velocity v0, F(v) ~ F(v0) - D (v - v0) with D = diag(rho C_x A_x |u_x0|, rho C_y A_y |u_y0|),
and applied as a damper with matrix D (an Exudyn ``RigidBodySpringDamper`` from the ground at O's
nominal pose, heading frame, zero stiffness) plus a constant load F(v0) + D v0 at O. In the statics
(v = 0) this is the steady drag 1/2 rho C A |U| U, so the equilibrium carries the current's offset.
"""
from __future__ import annotations

import numpy as np
import exudyn as exu
import exudyn.itemInterface as eii
from exudyn.rigidBodyUtilities import HomogeneousTransformation

from ..engine.load import Load
from ..hydro.drag import hull_drag

__all__ = ["CurrentLoad", "hull_drag", "add_drag_point", "set_drag", "mooring_current", "lines_in_current"]


def add_drag_point(asm, info, p_hull) -> tuple:
    """(connector, load) for a quadratic drag acting at the hull-frame point ``p_hull`` of barge ``info``: a
    zero-stiffness ``RigidBodySpringDamper`` from the ground (heading frame, at the point's nominal pose) to the
    point, which carries the drag's tangent as a damper, and a force load at the point for the rest."""
    mbs, body = asm.mbs, asm.bodies[info.body]
    p_nominal = info.origin + info.Rh @ p_hull
    m0 = mbs.AddMarker(eii.MarkerBodyRigid(bodyNumber=asm.ground,
                                           localHT=HomogeneousTransformation(info.Rh, p_nominal.tolist())))
    m1 = mbs.AddMarker(eii.MarkerBodyRigid(bodyNumber=body.obj, localPosition=(p_hull - info.com).tolist()))
    obj = mbs.AddObject(eii.ObjectConnectorRigidBodySpringDamper(markerNumbers=[m0, m1], stiffness=np.zeros((6, 6)),
                                                                 damping=np.zeros((6, 6))))
    mp = mbs.AddMarker(eii.MarkerBodyPosition(bodyNumber=body.obj, localPosition=(p_hull - info.com).tolist()))
    return obj, mbs.AddLoad(eii.LoadForceVector(markerNumber=mp, loadVector=[0.0, 0.0, 0.0]))


def set_drag(mbs, item, flow, rho, static) -> None:
    """Linearise the drag of ``item`` (``obj``, ``load``, ``Rh``, ``cd``, ``areas``, ``damping``: from
    :func:`add_drag_point`) at the point's current velocity v0 in the ``flow`` (2,) (heading frame, m/s):
    F(v) ~ F(v0) - D (v - v0), D the damper's matrix and F(v0) + D v0 the load; v0 = 0 in the statics.
    Stores the drag at v0 as ``item["force"]``."""
    v = np.zeros(2)
    if not static:
        v = np.asarray(mbs.GetObjectOutput(item["obj"], exu.OutputVariableType.VelocityLocal), dtype=float)[:2]
    f, dfdv = hull_drag(np.asarray(flow, dtype=float) - v, rho, item["cd"], item["areas"])
    c = -dfdv                                     # damper: -c v, so the load carries F0 + c v0
    item["damping"][0, 0], item["damping"][1, 1] = c
    item["force"] = f
    mbs.SetObjectParameter(item["obj"], "damping", item["damping"])
    mbs.SetLoadParameter(item["load"], "loadVector",
                         (item["Rh"] @ np.array([f[0] + c[0] * v[0], f[1] + c[1] * v[1], 0.0])).tolist())


class CurrentLoad(Load):
    """Current drag on every barge's hull (module docstring)."""

    def __init__(self):
        self.items = []

    @classmethod
    def for_scenario(cls, scenario):
        """The hull drag of ``scenario``'s current, or None without one."""
        if scenario is None or scenario.current is None or scenario.current.speed == 0.0:
            return None
        return cls()

    def add(self, asm):
        s = asm.scenario
        cur = s.current
        for barge, info in zip(s.barges, asm.barges):
            hull = barge.hull
            obj, load = add_drag_point(asm, info, np.array([0.0, 0.0, hull.draft]))
            u_global = cur.velocity(-0.5 * hull.draft)
            self.items.append(dict(obj=obj, load=load, Rh=info.Rh, U=(info.Rh.T @ u_global)[:2],
                                   areas=(hull.breadth * hull.draft, hull.length * hull.draft),
                                   cd=cur.hull_drag_coefficients, damping=np.zeros((6, 6)), force=np.zeros(2)))
        self._rho = s.water_density

    def _set(self, asm, static):
        for it in self.items:
            set_drag(asm.mbs, it, it["U"], self._rho, static)

    def start(self, asm):
        self._set(asm, False)

    def update(self, asm, t):
        self._set(asm, asm.static)

    def statics_iteration(self, asm):
        self._set(asm, True)

    def statics_end(self, asm):
        self._set(asm, True)

    def steady_drag(self) -> list:
        """The drag (2,) on each barge at rest, heading frame, N."""
        return [hull_drag(it["U"], self._rho, it["cd"], it["areas"])[0] for it in self.items]


def mooring_current(current):
    """The :class:`mooring.current.Current` of a :class:`cranes.hydro.waves.Current` (its depth profile as (z, factor)
    pairs, z up), or None for no current."""
    import mooring.current as mc

    if current is None or current.speed == 0.0:
        return None
    profile = None
    if current.profile_depths:
        profile = tuple((-d, f) for d, f in zip(reversed(current.profile_depths), reversed(current.profile_factors)))
    return mc.Current.from_heading(current.speed, current.heading, profile)


def lines_in_current(scenario):
    """``scenario`` with its catenary lines carrying the scenario's current (Morison drag per element,
    :mod:`mooring.current`); unchanged without a current. Spring lines have no drag; dynamic (MoorDyn)
    lines carry it too: :mod:`cranes.loads.dynamic_lines` passes it to MoorDyn."""
    import dataclasses

    import mooring

    cur = mooring_current(getattr(scenario, "current", None))
    if cur is None:
        return scenario
    lines = tuple(dataclasses.replace(ln, line=dataclasses.replace(ln.line, current=cur))
                  if isinstance(ln.line, mooring.CatenaryLine) else ln
                  for ln in scenario.lines)
    return dataclasses.replace(scenario, lines=lines)
