"""The lift in the replay (issue 23): lifted objects, hook blocks, hoist wires and slings, posed by the records.

Objects, hook blocks and slewing houses are bodies of :class:`cranes.Results` like the barges: their
recorded motion is the centre of mass's offset from the nominal pose in the body's heading frame H and
the rotation H^T R R0^T H (:mod:`cranes.output.replay` poses every body that way). Their nominal poses
are derived from the scenario exactly as :mod:`cranes.engine.lift_bodies` builds them:

- an object: centre of mass at ``position + R0 cog``, R0 its initial rotation, H the rotation about z
  by its initial yaw;
- a hook block: where the assembly builds it (cranes.engine.mass_properties.hook_start), R0 = H = I;
- a slewing house: at its pedestal, R0 the hull's heading turned by the initial slew angle, H the
  hull's heading; the members of a slewing barge hang on it (placed by
  :func:`cranes.engine.mass_properties.member_placement`).

Drawn: each object's shape outline (a box's 12 edges; a cylinder's two rims of 8 points and 4 of its
generators; a mesh's vertices and the edges of its faces; an object without a shape: a marker at its centre
of gravity), each hook block (a marker),
each hoist wire (member tip to block) and each sling (its top end, on a hook block or on an object's
point, to its lift point). The traces are plain plotly dicts (plotly is imported by the replay only).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..engine.kinematics import rot_z
from ..engine.mass_properties import hook_start, member_placement
from ..scenario.mesh_shape import Mesh

__all__ = ["LiftScene", "lift_nominal", "lift_scene", "lift_traces", "outline_edges", "outline_points"]


@dataclass(frozen=True)
class LiftScene:
    """The lift's global geometry at selected records (m).

    Attributes
    ----------
    object_names : tuple of str
    outlines : tuple of ndarray (k, n_points, 3)
        Each object's outline points (:func:`outline_points`), posed.
    edges : tuple of tuple of (int, int)
        Per object, the outline points joined by the drawing (none for an object without a shape).
    hook_names : tuple of str
    hooks : tuple of ndarray (k, 3)
        Each hook block's position.
    hoists : tuple of ndarray (k, 2, 3)
        Each hoist wire: member tip, hook block (the hooks' order).
    sling_names : tuple of str
    slings : tuple of ndarray (k, 2, 3)
        Each sling: top end (hook block or an object's point), lift point.
    """

    object_names: tuple = ()
    outlines: tuple = ()
    edges: tuple = ()
    hook_names: tuple = ()
    hooks: tuple = ()
    hoists: tuple = ()
    sling_names: tuple = ()
    slings: tuple = ()

    def points(self) -> list:
        """Every drawn point, (n, 3) arrays (for the replay's axes)."""
        return [a.reshape(-1, 3) for a in self.outlines + self.hooks + self.hoists + self.slings]


def outline_points(obj) -> np.ndarray:
    """The points drawn for an object, its frame, m: a mesh's vertices, else its outline points
    (:meth:`cranes.scenario.lifting.LiftObject.points`: a box's or cylinder's corners, or the centre of gravity)."""
    return obj.shape.vertex_array() if isinstance(obj.shape, Mesh) else obj.points()


def outline_edges(shape) -> tuple:
    """(i, j) pairs of the outline points (:func:`outline_points`) the drawing joins: a box's 12 edges (its bottom
    four corners first, then the top four), a cylinder's rims (8 points each) and 4 generators, a mesh's face
    edges (:meth:`cranes.scenario.mesh_shape.Mesh.edges`); () for None."""
    if shape is None:
        return ()
    if isinstance(shape, Mesh):
        return shape.edges()
    n = len(shape.corners()) // 2                                  # points per ring: 4 (box) or 8 (cylinder)
    ring = [(i, (i + 1) % n) for i in range(n)]
    up = range(n) if n == 4 else range(0, n, 2)
    return tuple(ring + [(n + i, n + j) for i, j in ring] + [(i, n + i) for i in up])


def lift_nominal(scenario) -> dict:
    """name -> (c0, R0, H) of the lift's bodies (slewing houses, objects, hooks) and of the members of slewing
    barges, as :mod:`cranes.engine.lift_bodies` and the assembly build them."""
    out = {}
    for barge in scenario.barges:
        if barge.slewing is None:
            continue
        Rh = rot_z(barge.heading)
        origin = np.array([barge.position[0], barge.position[1], -barge.hull.draft])
        ped = np.array(barge.slewing.pedestal, dtype=float)
        out[f"{barge.name}.house"] = (origin + Rh @ ped, Rh @ rot_z(float(barge.slewing.schedule()(0.0))), Rh)
        for m in barge.members:
            foot_l, _, R_l = member_placement(barge, m)
            Rm, foot = Rh @ R_l, origin + Rh @ foot_l
            out[f"{barge.name}.{m.name}"] = (foot + Rm @ np.array([0.5 * m.length, 0.0, 0.0]), Rm, Rh)
    for o in scenario.objects:
        R = o.rotation_matrix()
        out[o.name] = (np.array(o.position) + R @ np.array(o.cog), R, rot_z(o.rotation[2]))
    for h in scenario.hooks:
        out[h.name] = (hook_start(scenario, h), np.eye(3), np.eye(3))
    return out


def lift_scene(scenario, pose) -> LiftScene:
    """The :class:`LiftScene` of ``scenario`` from ``pose`` ({body name: function of body-frame points (n, 3)
    relative to its centre of mass -> (k, n, 3) global points}, :func:`cranes.output.replay._posed`)."""
    objects = {o.name: o for o in scenario.objects}
    outlines = tuple(pose[o.name](outline_points(o) - np.array(o.cog)) for o in scenario.objects)
    hooks, hoists = [], []
    for h in scenario.hooks:
        length = scenario.barge(h.barge).member(h.member).length
        block = pose[h.name]([[0.0, 0.0, 0.0]])
        hooks.append(block[:, 0])
        hoists.append(np.concatenate([pose[f"{h.barge}.{h.member}"]([[0.5 * length, 0.0, 0.0]]), block], axis=1))
    slings = []
    for sl in scenario.slings:
        if sl.hook is not None:
            top = pose[sl.hook]([[0.0, 0.0, 0.0]])
        else:
            upper = objects[sl.top_object]
            top = pose[upper.name]([np.subtract(sl.top_point, upper.cog)])
        lower = objects[sl.object]
        slings.append(np.concatenate([top, pose[lower.name]([np.subtract(sl.point, lower.cog)])], axis=1))
    return LiftScene(object_names=tuple(objects), outlines=outlines,
                     edges=tuple(outline_edges(o.shape) for o in scenario.objects),
                     hook_names=tuple(h.name for h in scenario.hooks), hooks=tuple(hooks), hoists=tuple(hoists),
                     sling_names=tuple(sl.name for sl in scenario.slings), slings=tuple(slings))


def _lines(segments):
    """x, y, z lists of the segments (each (2, 3) or more points) separated by None."""
    xs, ys, zs = [], [], []
    for p in segments:
        p = np.round(p, 5)
        xs += p[:, 0].tolist() + [None]
        ys += p[:, 1].tolist() + [None]
        zs += p[:, 2].tolist() + [None]
    return xs, ys, zs


def lift_traces(ls: LiftScene, i: int) -> list:
    """The lift's plotly traces (dicts) for frame ``i``: 'lifted objects' (outline edges), 'objects' centres'
    (markers of the objects without a shape), 'hook blocks' (markers), 'hoist wires', 'slings'; [] without a
    lift. The same traces in every frame (animation frames replace them one for one)."""
    if not (ls.object_names or ls.hook_names):
        return []
    traces = []
    edges = [o[i][[a, b]] for o, e in zip(ls.outlines, ls.edges) for a, b in e]
    x, y, z = _lines(edges)
    traces.append(dict(type="scatter3d", x=x, y=y, z=z, mode="lines", name="lifted objects",
                       line=dict(color="seagreen", width=6), hoverinfo="name"))
    bare = np.array([o[i][0] for o, e in zip(ls.outlines, ls.edges) if not e]).reshape(-1, 3)
    traces.append(dict(type="scatter3d", x=bare[:, 0].round(5).tolist(), y=bare[:, 1].round(5).tolist(),
                       z=bare[:, 2].round(5).tolist(), mode="markers", name="objects without a shape (centre of gravity)",
                       marker=dict(color="seagreen", size=6, symbol="diamond"), hoverinfo="name",
                       showlegend=bool(len(bare))))
    blocks = np.array([h[i] for h in ls.hooks]).reshape(-1, 3)
    traces.append(dict(type="scatter3d", x=blocks[:, 0].round(5).tolist(), y=blocks[:, 1].round(5).tolist(),
                       z=blocks[:, 2].round(5).tolist(), mode="markers", name="hook blocks",
                       text=list(ls.hook_names), marker=dict(color="goldenrod", size=6), hoverinfo="text"))
    x, y, z = _lines([w[i] for w in ls.hoists])
    traces.append(dict(type="scatter3d", x=x, y=y, z=z, mode="lines", name="hoist wires",
                       line=dict(color="dimgray", width=3), hoverinfo="name"))
    x, y, z = _lines([s[i] for s in ls.slings])
    traces.append(dict(type="scatter3d", x=x, y=y, z=z, mode="lines", name="slings",
                       line=dict(color="royalblue", width=3), hoverinfo="name"))
    return traces
