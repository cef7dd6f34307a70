"""A mesh shape for lifted objects (issue 23): a closed surface of triangles and quads in the object's frame, and
a reader of Wavefront OBJ files (``v`` and ``f`` lines).

A :class:`Mesh` offers what :class:`cranes.scenario.lifting.Box` and ``Cylinder`` offer (``corners``,
``bottom_points``, ``projected_areas``) and the solid's volume, centroid and inertia (a uniform solid of the
shape: the default inertia of an object that gives none). The surface must be closed and consistently
oriented (every edge shared by exactly two faces running it in opposite directions); faces wound inward
(a negative signed volume) are taken as they are: the volume and inertia divide by the signed volume, the
areas take the normals' magnitudes.
"""
from __future__ import annotations

import math
import numbers
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from scipy.spatial import ConvexHull, QhullError

from ..errors import CraneInputError

__all__ = ["Mesh", "MAX_CORNERS", "MAX_BOTTOM", "read_obj"]

MAX_CORNERS = 128
"""At most this many outline points (``Mesh.corners``): a mesh of more vertices gives its convex hull's
vertices, and a hull of more gives its support points along this many fixed directions."""
MAX_BOTTOM = 8
"""At most this many default contact points (``Mesh.bottom_points``)."""
BOTTOM_BAND = 1e-3
"""The default contact points are the vertices within this fraction of the mesh's size (its bounding box's
diagonal) of the lowest vertex."""


class _FaceError(CraneInputError):
    """A problem of faces, worded by ``text(base, label)``: vertex numbers from ``base``, ``label(k)`` naming face k
    (so that the OBJ reader can name the lines and count from 1)."""

    def __init__(self, text):
        self.text = text
        super().__init__(text(0, lambda k: f"mesh.faces[{k}]"))


def _integer(x) -> bool:
    return isinstance(x, numbers.Integral) and not isinstance(x, bool)


def _vertices(value) -> np.ndarray:
    if isinstance(value, (str, bytes)) or not hasattr(value, "__len__"):
        raise CraneInputError(f"mesh.vertices must be a list of [x, y, z] points (m), got {value!r}")
    rows = []
    for i, p in enumerate(value):
        ok = not isinstance(p, (str, bytes)) and hasattr(p, "__len__") and len(p) == 3 and all(
            isinstance(x, numbers.Real) and not isinstance(x, bool) for x in p)
        if not ok or not all(math.isfinite(float(x)) for x in p):
            raise CraneInputError(f"mesh.vertices[{i}] must be 3 finite numbers [x, y, z] (m), got {p!r}")
        rows.append([float(x) for x in p])
    if len(rows) < 4:
        raise CraneInputError(f"a mesh needs at least 4 vertices (a tetrahedron), got {len(rows)}")
    return np.array(rows, dtype=float)


def _faces(value, n: int) -> list:
    if isinstance(value, (str, bytes)) or not hasattr(value, "__len__"):
        raise CraneInputError(f"mesh.faces must be a list of triangles or quads (vertex indices), got {value!r}")
    out = []
    for k, f in enumerate(value):
        if isinstance(f, (str, bytes)) or not hasattr(f, "__len__") or len(f) not in (3, 4) or not all(
                _integer(i) for i in f):
            raise _FaceError(lambda b, name, k=k, f=f: f"{name(k)} must be a triangle or a quad: 3 or 4 vertex "
                                                       f"indices, got {repr(f) if b == 0 else [j + b for j in f]}")
        f = tuple(int(i) for i in f)
        bad = [i for i in f if not 0 <= i < n]
        if bad:
            raise _FaceError(lambda b, name, k=k, f=f, i=bad[0]: f"{name(k)} = {[j + b for j in f]!r}: index {i + b} "
                                                                 f"is out of range (the mesh has {n} vertices, {b} "
                                                                 f"to {n - 1 + b})")
        if len(set(f)) != len(f):
            raise _FaceError(lambda b, name, k=k, f=f: f"{name(k)} = {[j + b for j in f]!r} is degenerate: it "
                                                       f"repeats a vertex")
        out.append(f)
    if len(out) < 4:
        raise CraneInputError(f"a closed mesh needs at least 4 faces, got {len(out)}")
    return out


def _triangles(faces) -> np.ndarray:
    """(m, 3) vertex indices: triangles as given, a quad (a, b, c, d) as (a, b, c) and (a, c, d)."""
    tri = []
    for f in faces:
        tri.append(f[:3])
        if len(f) == 4:
            tri.append((f[0], f[2], f[3]))
    return np.array(tri, dtype=np.int64)


def _check_closed(faces) -> None:
    """Every edge in exactly two faces, once each way (a closed, consistently oriented surface)."""
    seen = {}
    for k, f in enumerate(faces):
        for a, b in zip(f, f[1:] + f[:1]):
            if (a, b) in seen:
                raise _FaceError(lambda o, name, a=a, b=b, j=seen[(a, b)], k=k: (
                    f"mesh faces are not consistently oriented (or an edge has more than two faces): edge "
                    f"({a + o}, {b + o}) runs the same way in {name(j)} and {name(k)}"))
            seen[(a, b)] = k
    for (a, b), k in seen.items():
        if (b, a) not in seen:
            raise _FaceError(lambda o, name, a=a, b=b, k=k: f"the mesh is not a closed surface: edge ({a + o}, "
                                                            f"{b + o}) of {name(k)} belongs to no other face")


def _solid(v, tri):
    """Signed volume V, first moment int x dV and second moments S = int x x^T dV about the origin, by the
    divergence theorem: a tetrahedron (origin, a, b, c) per triangle, of signed volume det[a b c] / 6, first
    moment V s / 4 and int x x^T dV = V / 20 (a a^T + b b^T + c c^T + s s^T), s = a + b + c."""
    a, b, c = v[tri[:, 0]], v[tri[:, 1]], v[tri[:, 2]]
    vol = np.einsum("ij,ij->i", a, np.cross(b, c)) / 6.0
    s = a + b + c
    outer = lambda x: np.einsum("ni,nj->nij", x, x)   # noqa: E731
    S = np.einsum("n,nij->ij", vol, outer(a) + outer(b) + outer(c) + outer(s)) / 20.0
    return float(vol.sum()), (vol[:, None] * s).sum(axis=0) / 4.0, S


def _support_directions(n: int) -> np.ndarray:
    """The 6 axis directions, the 8 diagonals and a Fibonacci spiral: n unit vectors."""
    axes = np.vstack([np.eye(3), -np.eye(3)])
    diag = np.array([(x, y, z) for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], dtype=float) / math.sqrt(3.0)
    m = n - 14
    k = np.arange(m) + 0.5
    z = 1.0 - 2.0 * k / m
    phi = k * math.pi * (3.0 - math.sqrt(5.0))
    r = np.sqrt(1.0 - z * z)
    return np.vstack([axes, diag, np.column_stack([r * np.cos(phi), r * np.sin(phi), z])])


def _corners(v) -> np.ndarray:
    if len(v) <= MAX_CORNERS:
        return v
    hull = v[np.sort(ConvexHull(v, qhull_options="QJ").vertices)]      # joggled: fast on many coplanar points
    if len(hull) <= MAX_CORNERS:
        return hull
    pick = np.unique(np.argmax(hull @ _support_directions(MAX_CORNERS).T, axis=0))
    return hull[pick]


def _bottom(v, size) -> np.ndarray:
    low = v[v[:, 2] <= v[:, 2].min() + BOTTOM_BAND * size]
    if len(low) >= 3:
        try:
            ring = ConvexHull(low[:, :2]).vertices            # counterclockwise
        except QhullError:                                    # collinear: the line's two ends
            ring = None
        if ring is not None:
            ring = np.roll(ring, -int(np.argmin(ring)))        # start at the first vertex of the mesh's order
            if len(ring) > MAX_BOTTOM:
                ring = ring[np.round(np.arange(MAX_BOTTOM) * len(ring) / MAX_BOTTOM).astype(int)]
            return low[ring]
    if len(low) == 1:
        return low
    d = low[:, :2] - low[0, :2]
    u = d[int(np.argmax(np.einsum("ij,ij->i", d, d)))]
    t = d @ u
    return low[sorted({int(np.argmin(t)), int(np.argmax(t))})]


@dataclass(frozen=True)
class Mesh:
    """A closed surface: ``vertices`` ((n, 3) points in the object's frame, m) and ``faces`` (triangles or quads
    as tuples of 0-based vertex indices; a quad (a, b, c, d) is taken as the triangles (a, b, c) and (a, c, d),
    which matters only if it is not flat), checked here: finite vertices, at least 4, every one used; indices
    in range, no face repeating a vertex or of zero area; a closed, consistently oriented surface enclosing a
    volume.

    - :meth:`corners`: the outline points for contacts, clearances and the check that objects do not start inside
      each other: the vertices; a mesh of more than :data:`MAX_CORNERS` gives its convex hull's vertices (the
      extreme points along any direction are among them), and a hull of more than that its support points along
      :data:`MAX_CORNERS` fixed directions (every direction lies within 0.24 rad of one of them): the outline's
      extreme along a direction (its lowest point, as the body turns) then falls short of the true one by up to
      about 3 % of the hull's radius (measured: 2.9 % on a sphere of 3122 vertices, 0.3 % on a 256-sided prism);
    - :meth:`bottom_points`: the default contact points: the vertices within :data:`BOTTOM_BAND` of the mesh's
      size of its lowest one, reduced to the corners of their outline seen from above (counterclockwise), at
      most :data:`MAX_BOTTOM` of them evenly along it; two (the ends) if they lie on a line, one if alone;
    - :meth:`projected_areas`: 1/2 sum_f |n_f . e| A_f along e = x, y, z, the silhouette's area for a convex
      mesh (each line along e pierces it twice); a concave one counts the parts that hide each other twice
      (an upper bound);
    - ``volume``, ``centroid``, :meth:`unit_inertia`: the uniform solid's, by the divergence theorem.
    """

    vertices: tuple
    faces: tuple
    _v: np.ndarray = field(init=False, repr=False, compare=False, default=None)
    _derived: dict = field(init=False, repr=False, compare=False, default=None)

    def __post_init__(self):
        v = _vertices(self.vertices)
        faces = _faces(self.faces, len(v))
        size = float(np.linalg.norm(v.max(axis=0) - v.min(axis=0)))
        tri = _triangles(faces)
        cross = np.cross(v[tri[:, 1]] - v[tri[:, 0]], v[tri[:, 2]] - v[tri[:, 0]])
        face_area = np.zeros(len(faces))
        np.add.at(face_area, np.repeat(np.arange(len(faces)), [len(f) - 2 for f in faces]),
                  0.5 * np.linalg.norm(cross, axis=1))
        for k in np.flatnonzero(face_area <= 1e-12 * size * size):
            f, area = faces[k], face_area[k]
            raise _FaceError(lambda b, name, k=int(k), f=f, area=area: (
                f"{name(k)} = {[j + b for j in f]!r} is degenerate: its area is {area:.3g} m^2 (its vertices lie "
                f"on a line)"))
        unused = sorted(set(range(len(v))) - {i for f in faces for i in f})
        if unused:
            raise CraneInputError(f"mesh.vertices[{unused[0]}] = {v[unused[0]].tolist()!r} is in no face "
                                  f"({len(unused)} unused vertices)")
        _check_closed(faces)
        V, first, S = _solid(v, tri)
        if not abs(V) > 1e-9 * size ** 3:
            raise CraneInputError(f"the mesh encloses no volume (signed volume {V:.3g} m^3 for a size of {size:.3g} m)")
        centroid = first / V
        Sc = S / V - np.outer(centroid, centroid)             # per unit volume, about the centroid
        J = np.trace(Sc) * np.eye(3) - Sc
        areas = tuple(float(0.25 * np.abs(cross[:, k]).sum()) for k in range(3))
        v.setflags(write=False)
        object.__setattr__(self, "vertices", tuple(tuple(p) for p in v.tolist()))
        object.__setattr__(self, "faces", tuple(faces))
        object.__setattr__(self, "_v", v)
        object.__setattr__(self, "_derived", dict(volume=abs(V), centroid=centroid, inertia=0.5 * (J + J.T),
                                                  areas=areas, corners=_corners(v), bottom=_bottom(v, size),
                                                  triangles=tri))

    def vertex_array(self) -> np.ndarray:
        """(n, 3) vertices, m (a copy)."""
        return self._v.copy()

    def corners(self) -> np.ndarray:
        """Outline points, m (the vertices, or at most :data:`MAX_CORNERS` of the convex hull's: class doc)."""
        return self._derived["corners"].copy()

    def bottom_points(self) -> np.ndarray:
        """The default contact points (at most :data:`MAX_BOTTOM` of the lowest vertices: class doc), m."""
        return self._derived["bottom"].copy()

    def projected_areas(self) -> tuple:
        """Areas seen along the frame's x, y, z, m^2 (exact for a convex mesh: class doc)."""
        return self._derived["areas"]

    @property
    def volume(self) -> float:
        """The enclosed volume, m^3."""
        return self._derived["volume"]

    @property
    def centroid(self) -> np.ndarray:
        """The enclosed solid's centroid, object frame, m."""
        return self._derived["centroid"].copy()

    def unit_inertia(self) -> np.ndarray:
        """The uniform solid's inertia tensor per unit mass about its centroid, object axes, m^2."""
        return self._derived["inertia"].copy()

    def edges(self) -> tuple:
        """The faces' edges (each once, (i, j) with i < j; a quad's four sides, not its diagonal), sorted."""
        return tuple(sorted({(min(a, b), max(a, b)) for f in self.faces for a, b in zip(f, f[1:] + f[:1])}))

    def contains(self, p, margin: float = 0.0) -> bool:
        """Whether the point p (object frame, m) lies inside the closed surface and farther than ``margin`` from
        it (the winding number, sum of the triangles' solid angles / 4 pi, and the distance to the triangles)."""
        p = np.asarray(p, dtype=float)
        tri = self._derived["triangles"]
        a, b, c = (self._v[tri[:, k]] - p for k in range(3))
        la, lb, lc = (np.linalg.norm(x, axis=1) for x in (a, b, c))
        num = np.einsum("ij,ij->i", a, np.cross(b, c))
        den = (la * lb * lc + np.einsum("ij,ij->i", a, b) * lc + np.einsum("ij,ij->i", a, c) * lb
               + np.einsum("ij,ij->i", b, c) * la)
        winding = float(np.sum(2.0 * np.arctan2(num, den))) / (4.0 * math.pi)
        return abs(winding) > 0.5 and _distance(a, b, c) > margin


def _segment_distance(a, b) -> np.ndarray:
    """Distance from the origin to the segments a-b (rows), m."""
    d = b - a
    t = np.clip(-np.einsum("ij,ij->i", a, d) / np.maximum(np.einsum("ij,ij->i", d, d), 1e-300), 0.0, 1.0)
    return np.linalg.norm(a + t[:, None] * d, axis=1)


def _distance(a, b, c) -> float:
    """Least distance from the origin to the triangles (a, b, c) (rows: vertices relative to the point), m."""
    n = np.cross(b - a, c - a)
    n /= np.linalg.norm(n, axis=1)[:, None]
    h = np.einsum("ij,ij->i", a, n)                          # the plane's signed distance
    q = h[:, None] * n                                       # the point's projection, relative to the point
    inside = np.ones(len(a), dtype=bool)
    for u, w in ((a, b), (b, c), (c, a)):
        inside &= np.einsum("ij,ij->i", np.cross(w - u, q - u), n) >= 0.0
    edge = np.minimum.reduce([_segment_distance(a, b), _segment_distance(b, c), _segment_distance(c, a)])
    return float(np.min(np.where(inside, np.abs(h), edge)))


_IGNORED = {"vn", "vt", "vp", "o", "g", "s", "mtllib", "usemtl", "l"}


def read_obj(path) -> Mesh:
    """A :class:`Mesh` from a Wavefront OBJ file: its ``v x y z`` lines (a fourth number, w, must be 1; six are
    x y z and a colour, which is ignored) and ``f`` lines of 3 or 4 vertices (``i``, ``i/t``, ``i//n`` or
    ``i/t/n``; 1-based, or negative: counted back from the last vertex read). Normals, texture coordinates,
    groups, smoothing, materials and polylines (``vn vt vp o g s mtllib usemtl l``) are ignored; any other
    statement is an error. Errors name the file and the line."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8-sig")
    except (OSError, UnicodeDecodeError) as exc:
        raise CraneInputError(f"mesh file {str(path)!r} cannot be read: {exc}") from None
    vertices, faces, lines = [], [], []
    for n, raw in enumerate(text.splitlines(), start=1):
        words = raw.split("#", 1)[0].split()
        if not words or words[0] in _IGNORED:
            continue
        where = f"mesh file {str(path)!r} line {n}"
        if words[0] == "v":
            try:
                xyz = [float(x) for x in words[1:]]
            except ValueError:
                raise CraneInputError(f"{where}: a vertex is 'v x y z' (numbers), got {raw.strip()!r}") from None
            if len(xyz) not in (3, 4, 6) or (len(xyz) == 4 and xyz[3] != 1.0) or not all(map(math.isfinite, xyz)):
                raise CraneInputError(f"{where}: a vertex is 'v x y z' (finite; w = 1 if given, or x y z r g b), "
                                      f"got {raw.strip()!r}")
            vertices.append(xyz[:3])
        elif words[0] == "f":
            try:
                idx = [int(w.split("/", 1)[0]) for w in words[1:]]
            except ValueError:
                raise CraneInputError(f"{where}: a face is 'f i j k [l]' (vertex numbers from 1, or i/t/n), got "
                                      f"{raw.strip()!r}") from None
            if 0 in idx:
                raise CraneInputError(f"{where}: vertex numbers start at 1 (0 is none), got {raw.strip()!r}")
            if any(-i > len(vertices) for i in idx):
                raise CraneInputError(f"{where}: a negative vertex number counts back from the {len(vertices)} "
                                      f"vertices read so far, got {raw.strip()!r}")
            faces.append(tuple(i - 1 if i > 0 else len(vertices) + i for i in idx))
            lines.append(n)
        else:
            raise CraneInputError(f"{where}: unknown statement {words[0]!r} (a mesh reads v and f lines)")
    if not faces:
        raise CraneInputError(f"mesh file {str(path)!r} has no faces ('f' lines)")
    for k, f in enumerate(faces):
        bad = [i for i in f if i >= len(vertices)]
        if bad:
            raise CraneInputError(f"mesh file {str(path)!r} line {lines[k]}: vertex number {bad[0] + 1} is out of "
                                  f"range (the file has {len(vertices)} vertices, 1 to {len(vertices)})")
    try:
        return Mesh(tuple(map(tuple, vertices)), tuple(faces))
    except _FaceError as exc:
        raise CraneInputError(f"mesh file {str(path)!r}: " + exc.text(1, lambda k: f"line {lines[k]} (face {k + 1})")
                              ) from None
    except CraneInputError as exc:
        raise CraneInputError(f"mesh file {str(path)!r}: {exc}") from None
