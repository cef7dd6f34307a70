"""A mesh shape for lifted objects (issue 23 item 1; cranes.scenario.mesh_shape): its volume, centroid, inertia and
projected areas against closed forms (a box, a regular N-gon prism, a cylinder within the discretisation error),
a box given as a mesh against the Box in a lift (the same equilibrium, contact points and run), the OBJ reader,
the scenario file's mesh and its bad input, the inside check and the replay's edges.

The lift: the box module of tests/_lift_case.py (0.4 x 0.3 x 0.2 m, 6.25 kg, four slings from a hook block on the
moored 2000-ton model crane) resting partly on a platform, written as a scenario file here.
"""
from __future__ import annotations

import math
import re
import warnings
from pathlib import Path

import numpy as np
import pytest

import cranes
from cranes.errors import CraneInputError
from cranes.output.replay import scene
from cranes.output.replay_lift import outline_edges, outline_points
from cranes.scenario.file import load_scenario_file
from cranes.scenario.lifting import Box, Cylinder, LiftObject, _shape_radii
from cranes.scenario.mesh_shape import MAX_BOTTOM, MAX_CORNERS, Mesh, read_obj

ROOT = Path(__file__).resolve().parents[1]
MOORED = ROOT / "validation" / "data" / "scenarios" / "moored_2000.toml"
DOC = ROOT / "docs" / "scenario_format.md"

# a box's six faces as quads wound outward, on Box.corners() (bottom four counterclockwise from above, then the top)
BOX_QUADS = ((0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7))


def box_mesh(box: Box, triangles=False, order=None) -> Mesh:
    """The box as a mesh: its corners (in ``order``, a permutation) and its faces (quads, or two triangles each)."""
    v = box.corners()
    faces = [t for q in BOX_QUADS for t in ([q[:3], (q[0], q[2], q[3])] if triangles else [q])]
    if order is not None:
        new = {old: k for k, old in enumerate(order)}
        v, faces = v[list(order)], [tuple(new[i] for i in f) for f in faces]
    return Mesh(v.tolist(), faces)


def prism(n: int, r: float, length: float) -> Mesh:
    """A regular n-gon prism inscribed in a cylinder of radius r along z from 0 to ``length`` (a vertex at angle 0),
    its caps fans of triangles about their centres, wound outward."""
    a = 2 * math.pi * np.arange(n) / n
    ring = np.column_stack([r * np.cos(a), r * np.sin(a), np.zeros(n)])
    v = np.vstack([ring, ring + [0, 0, length], [[0, 0, 0], [0, 0, length]]])
    c0, c1 = 2 * n, 2 * n + 1
    faces = []
    for i in range(n):
        j = (i + 1) % n
        faces += [(i, j, n + j, n + i), (c0, j, i), (c1, n + i, n + j)]
    return Mesh(v.tolist(), faces)


# --- closed forms ------------------------------------------------------------------------------------------------

def test_a_box_mesh_has_the_box_s_volume_centroid_areas_and_inertia():
    box = Box(2.0, 3.0, 1.5)
    for mesh in (box_mesh(box), box_mesh(box, triangles=True, order=[5, 2, 7, 0, 3, 6, 1, 4])):
        assert mesh.volume == pytest.approx(9.0, rel=1e-14)
        assert mesh.centroid == pytest.approx([0.0, 0.0, 0.75], abs=1e-14)
        assert mesh.projected_areas() == pytest.approx(box.projected_areas(), rel=1e-14)
        # a uniform box about its centroid: (b^2 + h^2) / 12, (a^2 + h^2) / 12, (a^2 + b^2) / 12 per unit mass
        J = mesh.unit_inertia()
        assert np.diag(J) == pytest.approx([(9 + 2.25) / 12, (4 + 2.25) / 12, (4 + 9) / 12], rel=1e-13)
        assert np.abs(J - np.diag(np.diag(J))).max() < 1e-14
        assert np.sqrt(np.diag(J)) == pytest.approx(_shape_radii(box), rel=1e-13)
    # as an object's default inertia: the same tensor as the Box's
    with_box = LiftObject("m", 500.0, (0, 0, 0), shape=box)
    with_mesh = LiftObject("m", 500.0, (0, 0, 0), shape=box_mesh(box, triangles=True))
    assert with_mesh.inertia_tensor == pytest.approx(with_box.inertia_tensor, rel=1e-13, abs=1e-12)
    assert with_mesh.inertia is None and with_mesh.radii_of_gyration is None      # the inputs stay as given


def test_a_turned_and_shifted_box_mesh_has_the_turned_tensor_about_its_centroid():
    """Vertices R x + d: the centroid is R c + d and the tensor R J R^T (its off-diagonal terms included)."""
    box = Box(2.0, 3.0, 1.5)
    c, s = math.cos(0.4), math.sin(0.4)
    R = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]]) @ np.array([[1, 0, 0], [0, math.cos(1.1), -math.sin(1.1)],
                                                                [0, math.sin(1.1), math.cos(1.1)]])
    d = np.array([10.0, -4.0, 2.5])
    turned = Mesh((box.corners() @ R.T + d).tolist(), BOX_QUADS)
    J0 = np.diag([(9 + 2.25) / 12, (4 + 2.25) / 12, (4 + 9) / 12])
    assert turned.centroid == pytest.approx(R @ [0, 0, 0.75] + d, abs=1e-12)
    assert turned.unit_inertia() == pytest.approx(R @ J0 @ R.T, abs=1e-12)
    assert turned.volume == pytest.approx(9.0, rel=1e-12)


def test_faces_wound_inward_give_the_same_solid():
    box = Box(2.0, 3.0, 1.5)
    inward = Mesh(box.corners().tolist(), [f[::-1] for f in BOX_QUADS])
    outward = box_mesh(box)
    assert inward.volume == pytest.approx(outward.volume, rel=1e-14)
    assert inward.unit_inertia() == pytest.approx(outward.unit_inertia(), rel=1e-13)
    assert inward.projected_areas() == pytest.approx(outward.projected_areas(), rel=1e-14)


@pytest.mark.parametrize("n", [64, 256])
def test_a_regular_prism_against_its_closed_forms_and_the_cylinder(n):
    """The n-gon prism (theta = 2 pi / n): polygon area A = n r^2 sin(theta) / 2, per unit mass I_zz = r^2 (2 +
    cos theta) / 6 (the triangles from the centre: A r^2 (2 + cos theta) / 6 each) and I_xx = I_zz / 2 + L^2 / 12;
    silhouette along x: the y extent 2 r (n divisible by 4) times L. The cylinder's 2 r L, pi r^2 and radii are
    met within the discretisation: A / (pi r^2) = sin(theta) / theta, I_zz / (r^2 / 2) = (2 + cos theta) / 3."""
    r, L = 0.7, 3.0
    th = 2 * math.pi / n
    mesh = prism(n, r, L)
    area = n * r * r * math.sin(th) / 2
    izz = r * r * (2 + math.cos(th)) / 6
    assert mesh.volume == pytest.approx(area * L, rel=1e-12)
    assert mesh.centroid == pytest.approx([0, 0, L / 2], abs=1e-12)
    assert mesh.projected_areas() == pytest.approx((2 * r * L, 2 * r * L, area), rel=1e-12)
    assert np.diag(mesh.unit_inertia()) == pytest.approx([izz / 2 + L * L / 12, izz / 2 + L * L / 12, izz], rel=1e-12)
    # against the cylinder, within the discretisation error (bounded by theta^2 / 6 and theta^2 / 6)
    cyl = Cylinder(r, L)
    ax, ay, az = mesh.projected_areas()
    assert (ax, ay) == pytest.approx(cyl.projected_areas()[:2], rel=1e-12)
    assert abs(az / cyl.projected_areas()[2] - 1) <= th * th / 6
    radii = np.sqrt(np.diag(mesh.unit_inertia()))
    assert np.abs(radii / np.array(_shape_radii(cyl)) - 1).max() <= th * th / 6 / 2 + 1e-12


def test_a_concave_mesh_counts_the_hidden_parts_twice():
    """Two unit cubes 1 m apart along x (one closed surface of two parts): seen along x they hide each other, and
    1/2 sum |n . e| A counts both (2 m^2, the silhouette is 1 m^2): the convexity assumption of the docstring.
    Along y and z, the two silhouettes are apart: 2 m^2, exact."""
    cube = Box(1.0, 1.0, 1.0).corners()
    two = Mesh(np.vstack([cube, cube + [2.0, 0, 0]]).tolist(),
               list(BOX_QUADS) + [tuple(i + 8 for i in f) for f in BOX_QUADS])
    assert two.projected_areas() == pytest.approx((2.0, 2.0, 2.0), rel=1e-14)
    assert two.volume == pytest.approx(2.0, rel=1e-14) and two.centroid == pytest.approx([1.0, 0, 0.5], abs=1e-14)
    assert two.contains([1.0, 0, 0.5]) is False and two.contains([2.0, 0, 0.5]) is True


# --- outline and contact points ----------------------------------------------------------------------------------

def _rows(a):
    return sorted(map(tuple, np.round(np.asarray(a), 12).tolist()))


def test_corners_and_bottom_points_of_a_box_mesh_are_the_box_s():
    box = Box(0.4, 0.3, 0.2)
    mesh = box_mesh(box, triangles=True, order=[6, 1, 4, 3, 0, 7, 2, 5])
    assert _rows(mesh.corners()) == _rows(box.corners())
    assert _rows(mesh.bottom_points()) == _rows(box.bottom_points())
    assert len(mesh.bottom_points()) == 4


def sphere(n: int, r: float) -> Mesh:
    """A latitude-longitude sphere about the origin: n - 1 rings of 2 n points, quads between them, triangle fans
    at the poles, wound outward."""
    th = np.linspace(0.0, math.pi, n + 1)[1:-1]
    ph = np.linspace(0.0, 2 * math.pi, 2 * n, endpoint=False)
    v = [[r * math.sin(t) * math.cos(p), r * math.sin(t) * math.sin(p), r * math.cos(t)] for t in th for p in ph]
    v += [[0.0, 0.0, r], [0.0, 0.0, -r]]
    m, top, bottom = 2 * n, len(v) - 2, len(v) - 1
    faces = [(top, j, (j + 1) % m) for j in range(m)]
    faces += [((i + 1) * m + j, (i + 1) * m + (j + 1) % m, i * m + (j + 1) % m, i * m + j)
              for i in range(n - 2) for j in range(m)]
    faces += [(bottom, (n - 2) * m + (j + 1) % m, (n - 2) * m + j) for j in range(m)]
    return Mesh(v, faces)


@pytest.mark.parametrize("mesh, r", [(prism(256, 0.7, 3.0), 0.7), (sphere(40, 2.0), 2.0)])
def test_a_large_mesh_keeps_a_bounded_outline_with_its_extremes(mesh, r):
    """514 vertices (the prism) or 3122 (the sphere): at most MAX_CORNERS of the hull's vertices, the axis extremes
    among them, and along any direction the outline reaches within the docstring's 3 % of the radius of the true
    extreme (measured over 5000 directions: the sphere 2.92 %, the prism 0.27 %)."""
    pts, v = mesh.corners(), mesh.vertex_array()
    assert len(v) > MAX_CORNERS >= len(pts)
    for k in range(3):
        assert pts[:, k].min() == v[:, k].min() and pts[:, k].max() == v[:, k].max()
    rng = np.random.default_rng(1)
    e = rng.normal(size=(5000, 3))
    e /= np.linalg.norm(e, axis=1)[:, None]
    gap = (v @ e.T).max(axis=0) - (pts @ e.T).max(axis=0)
    assert gap.min() >= 0.0 and gap.max() <= 0.03 * r


def test_a_large_mesh_rests_on_eight_points_of_its_bottom_rim():
    r = 0.7
    mesh = prism(256, r, 3.0)
    bottom = mesh.bottom_points()
    assert len(bottom) == MAX_BOTTOM
    assert np.all(bottom[:, 2] == 0.0) and np.hypot(bottom[:, 0], bottom[:, 1]) == pytest.approx(r, rel=1e-12)


def test_the_inside_check_of_a_mesh_object():
    """A mesh object overlapping a box one is an error; stacked on it (touching) it is not."""
    s = load_scenario_file(MOORED)
    from dataclasses import replace
    a = LiftObject("a", 1.0, position=(5.0, 5.0, 0.5), shape=box_mesh(Box(0.4, 0.4, 0.2), triangles=True))
    b = LiftObject("b", 1.0, position=(5.1, 5.1, 0.6), shape=Box(0.4, 0.4, 0.2))
    with pytest.raises(CraneInputError, match="objects 'a' and 'b' start inside each other"):
        replace(s, objects=(a, b))
    with pytest.raises(CraneInputError, match="objects 'b' and 'a' start inside each other .*other's mesh"):
        replace(s, objects=(b, a))
    replace(s, objects=(a, replace(b, position=(5.0, 5.0, 0.7))))          # stacked, touching: fine
    m = a.shape
    assert m.contains([0.0, 0.0, 0.1], 1e-3) and not m.contains([0.0, 0.0, 0.0005], 1e-3)
    assert m.contains([0.0, 0.0, 0.0005]) and not m.contains([0.0, 0.0, -0.0005]) and not m.contains([0.3, 0, 0.1])


# --- the lift: a box as a mesh -----------------------------------------------------------------------------------

LIFT = """
[[hooks]]
name = "hook"
barge = "crane_2000"
member = "boom"
mass = 0.1
length = 0.6
wire_ea = 2.0e5
falls = 4
winch = { target = 0.52, start = 0.2, max_speed = 0.1, max_acceleration = 0.5 }

[[objects]]
name = "module"
mass = 6.25
position = [1.0, -1.616, 0.347]
cog = [0.0, 0.0, 0.1]
SHAPE

[[surfaces]]
name = "platform"
kind = "platform"
level = 0.30

[[contacts]]
object = "module"
surface = "platform"
stiffness = 1.0e4
damping = 100.0
friction = 0.3

[wind]
speed = 8.0
heading_deg = 30.0
profile = "uniform"
""" + "".join(f"""
[[slings]]
name = "s{i}"
hook = "hook"
object = "module"
point = [{x}, {y}, 0.2]
length = 0.5
ea = 1.0e5
""" for i, (x, y) in enumerate(((-0.2, -0.15), (0.2, -0.15), (0.2, 0.15), (-0.2, 0.15))))

ORDER = [6, 1, 4, 3, 0, 7, 2, 5]


def _obj_text(mesh: Mesh) -> str:
    """An OBJ file of the mesh: 'v' lines, 'f' lines in the i/t/n form, a comment and a normal."""
    out = ["# the module as a mesh", "o module", "vn 0 0 1"]
    out += [f"v {x!r} {y!r} {z!r}" for x, y, z in mesh.vertices]
    out += ["f " + " ".join(f"{i + 1}/1/1" for i in f) for f in mesh.faces]
    return "\n".join(out) + "\n"


def _lift_file(tmp_path, shape_line, name):
    p = tmp_path / f"{name}.toml"
    p.write_text(MOORED.read_text() + LIFT.replace("SHAPE", shape_line))
    return p


@pytest.fixture(scope="module")
def box_and_mesh_runs(tmp_path_factory):
    """The lift with the Box, and with the same box as a triangulated, renumbered mesh read from an OBJ file:
    (scenario, equilibrium, results) each, 1 s at dt = 0.01 s (the winch starts at 0.2 s)."""
    tmp = tmp_path_factory.mktemp("mesh_lift")
    (tmp / "meshes").mkdir()
    (tmp / "meshes" / "module.obj").write_text(_obj_text(box_mesh(Box(0.4, 0.3, 0.2), triangles=True, order=ORDER)))
    out = []
    for name, line in (("box", 'shape = { type = "box", length = 0.4, breadth = 0.3, height = 0.2 }'),
                       ("mesh", 'shape = { type = "mesh", file = "meshes/module.obj" }')):
        sc = load_scenario_file(_lift_file(tmp, line, name))
        m = cranes.build(sc)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", cranes.CraneWarning)
            eq = m.equilibrium()
            res = m.simulate(1.0, 0.01, record_interval=0.01)
        out.append((sc, eq, res))
    return out


def _by_point(scenario, forces):
    """{contact point (object frame, rounded): its force} of the scenario's one contact."""
    pts = scenario.objects[0].shape.bottom_points()
    return {tuple(np.round(p, 9)): f for p, f in zip(pts, np.asarray(forces))}


def test_a_box_as_a_mesh_hangs_and_rests_as_the_box(box_and_mesh_runs):
    (sb, eb, rb), (sm, em, rm) = box_and_mesh_runs
    assert isinstance(sm.objects[0].shape, Mesh) and len(sm.objects[0].shape.faces) == 12
    weight = (6.25 + 0.1) * sb.gravity
    assert 0.3 * weight < eb.hook_load[0] < weight                     # partly on the platform, partly on the hook
    assert em.hook_load == pytest.approx(eb.hook_load, rel=1e-9)
    assert em.sling_tension == pytest.approx(eb.sling_tension, rel=1e-9)
    assert em.motion == pytest.approx(eb.motion, rel=1e-9, abs=1e-12)
    fb, fm = _by_point(sb, eb.contact_force), _by_point(sm, em.contact_force)
    assert sorted(fm) == sorted(fb) and len(fb) == 4                    # the same four contact points
    for p in fb:
        assert fm[p] == pytest.approx(fb[p], rel=1e-9)
    assert em.clearance == pytest.approx(eb.clearance, rel=1e-9, abs=1e-12)


def test_a_box_as_a_mesh_lifts_off_as_the_box(box_and_mesh_runs):
    """The winch hoists from 0.2 s: the module leaves the platform at 0.80 s and is 2.1 cm clear at 1 s, the same
    records with the mesh (measured: 5e-11 relative on the hook load, its contact points summed in another
    order)."""
    (sb, eb, rb), (sm, em, rm) = box_and_mesh_runs
    assert rm.hook_load == pytest.approx(rb.hook_load, rel=1e-9)
    assert rm.sling_tension == pytest.approx(rb.sling_tension, rel=1e-9, abs=1e-9)
    assert rm.motion == pytest.approx(rb.motion, rel=1e-9, abs=1e-12)
    assert rm.clearance == pytest.approx(rb.clearance, rel=1e-9, abs=1e-12)
    assert rm.contact_force.sum(axis=0) == pytest.approx(rb.contact_force.sum(axis=0), rel=1e-9, abs=1e-9)
    off = [r.time[np.argmax(r.contact_force.sum(axis=0) == 0.0)] for r in (rb, rm)]
    assert off[0] == off[1] and 0.7 < off[0] < 0.9
    assert rb.clearance[0, -1] > 0.02


def test_the_replay_draws_the_mesh_s_edges(box_and_mesh_runs):
    """The triangulated box: 12 box edges and 6 face diagonals, joined between its posed vertices; its drawn bottom
    is the recorded clearance above the platform."""
    (sb, eb, rb), (sm, em, rm) = box_and_mesh_runs
    mesh = sm.objects[0].shape
    edges = outline_edges(mesh)
    assert edges == mesh.edges() and len(edges) == 18
    v = mesh.vertex_array()
    lengths = sorted(round(float(np.linalg.norm(v[a] - v[b])), 9) for a, b in edges)
    diag = [round(math.hypot(*d), 9) for d in ((0.4, 0.3), (0.4, 0.2), (0.3, 0.2))]
    assert lengths == sorted([0.4] * 4 + [0.3] * 4 + [0.2] * 4 + diag * 2)
    assert outline_edges(box_mesh(Box(0.4, 0.3, 0.2))) == tuple(sorted(
        (min(a, b), max(a, b)) for a, b in outline_edges(Box(0.4, 0.3, 0.2))))    # quads: the box's 12 edges
    geo = scene(rm, sm)
    outline = geo.lift.outlines[0]
    assert outline.shape == (len(rm.time), 8, 3) and geo.lift.edges[0] == edges
    assert np.array_equal(outline_points(sm.objects[0]), v)
    assert outline[:, :, 2].min(axis=1) - 0.30 == pytest.approx(rm.clearance[0], abs=1e-12)
    for a, b in edges:                                               # rigid: every drawn edge keeps its length
        assert np.linalg.norm(outline[:, a] - outline[:, b], axis=1) == pytest.approx(np.linalg.norm(v[a] - v[b]),
                                                                                     abs=1e-12)


# --- the scenario file and the OBJ reader ------------------------------------------------------------------------

def _docs_block(marker):
    (block,) = [b for b in re.findall(r"```(?:toml|text)\n(.*?)```", DOC.read_text(), re.S) if marker in b]
    return block


def test_the_documented_mesh_object_loads_with_its_hand_numbers(tmp_path):
    """docs/scenario_format.md's module with a roof ridge, inline and as its OBJ file: a 0.4 x 0.3 x 0.2 m box
    (0.024 m^3) under a 0.1 m ridge along x (a prism of 0.4 x 0.3 x 0.1 / 2 = 0.006 m^3): centroid height
    (0.024 x 0.1 + 0.006 x (0.2 + 0.1 / 3)) / 0.03, areas 0.3 x 0.2 + 0.3 x 0.1 / 2 (along x), 0.4 x 0.3 (along y
    and z)."""
    inline = _docs_block("[objects.shape]")
    (tmp_path / "module.obj").write_text(_docs_block("# module.obj"))
    file_line = 'shape = { type = "mesh", file = "module.obj" }'
    assert f"`{file_line}`" in DOC.read_text()
    file_form = inline.split("[objects.shape]")[0] + file_line + "\n"
    shapes = []
    for k, block in enumerate((inline, file_form)):
        p = tmp_path / f"s{k}.toml"
        p.write_text(MOORED.read_text() + "\n" + block)
        (obj,) = load_scenario_file(p).objects
        shapes.append(obj.shape)
    a, b = shapes
    assert a == b
    assert a.volume == pytest.approx(0.030, rel=1e-12)
    assert a.centroid == pytest.approx([0.0, 0.0, (0.024 * 0.1 + 0.006 * (0.2 + 0.1 / 3)) / 0.030], abs=1e-12)
    assert a.projected_areas() == pytest.approx((0.075, 0.12, 0.12), rel=1e-12)
    assert len(a.corners()) == 10 and len(a.bottom_points()) == 4


def test_an_obj_file_with_quads_slashes_and_negative_numbers(tmp_path):
    box = Box(2.0, 3.0, 1.5)
    lines = ["mtllib x.mtl", "g box"] + [f"v {x} {y} {z}" for x, y, z in box.corners()] + ["vt 0 0", "s off"]
    forms = ["{}", "{}/1", "{}//1", "{}/1/1"]
    lines += ["f " + " ".join(forms[k % 4].format(i + 1) for i in f) for k, f in enumerate(BOX_QUADS[:5])]
    lines += ["f " + " ".join(str(i - 8) for i in BOX_QUADS[5])]       # -8 is the first of the 8 vertices
    p = tmp_path / "box.obj"
    p.write_text("\n".join(lines) + "\n")
    assert read_obj(p) == box_mesh(box)


@pytest.mark.parametrize("text, match", [
    ("v 0 0 0\nv 1 0 0\nv 0 1 zero\n", r"line 3: a vertex is 'v x y z' \(numbers\), got 'v 0 1 zero'"),
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 5\n", r"line 6: vertex number 5 is out of range \(the file "
                                                               r"has 4 vertices, 1 to 4\)"),
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 1 3\n",
     r"line 9 \(face 4\) = \[1, 1, 3\] is degenerate: it repeats a vertex"),
    ("v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 3 1 4\n",
     r"line 5 \(face 1\) = \[1, 3, 2\] is degenerate: its area is 0 m\^2"),
    ("".join(f"v {x} {y} {z}\n" for x, y, z in Box(1.0, 1.0, 1.0).corners())    # a cube without its top
     + "".join("f " + " ".join(str(i + 1) for i in f) + "\n" for f in BOX_QUADS if f != (4, 5, 6, 7)),
     r"not a closed surface: edge \(\d, \d\) of line 1[0-3] \(face [2-5]\) belongs to no other face"),
    ("v 0 0 0\nf 0 1 2\n", r"line 2: vertex numbers start at 1"),
    ("v 0 0 0\nvx 1 2 3\n", r"line 2: unknown statement 'vx'"),
    ("v 0 0 0 2\n", r"line 1: a vertex is 'v x y z' \(finite; w = 1"),
    ("v 0 0 0\nf 1 -2 1\n", r"line 2: a negative vertex number counts back from the 1 vertices"),
    ("v 0 0 0\n", "has no faces"),
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv 1 1 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\nf 1 2 3 4 5\n",
     r"line 10 \(face 5\) must be a triangle or a quad: 3 or 4 vertex indices, got \[1, 2, 3, 4, 5\]"),
])
def test_a_bad_obj_file_is_an_error_naming_the_line(tmp_path, text, match):
    p = tmp_path / "bad.obj"
    p.write_text(text)
    with pytest.raises(CraneInputError, match=match) as e:
        read_obj(p)
    assert "bad.obj" in str(e.value)


TETRA = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]]
TETRA_FACES = [[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]]


def test_a_tetrahedron_is_the_smallest_mesh():
    t = Mesh(TETRA, TETRA_FACES)
    assert t.volume == pytest.approx(1 / 6, rel=1e-14) and t.centroid == pytest.approx([0.25] * 3, rel=1e-14)
    assert t.projected_areas() == pytest.approx((0.5, 0.5, 0.5), rel=1e-14)


@pytest.mark.parametrize("vertices, faces, match", [
    (TETRA[:3], TETRA_FACES, r"a mesh needs at least 4 vertices \(a tetrahedron\), got 3"),
    (TETRA, TETRA_FACES[:3] + [[0, 3, 4]], r"mesh.faces\[3\] = \[0, 3, 4\]: index 4 is out of range \(the mesh has 4 "
                                           r"vertices, 0 to 3\)"),
    (TETRA, TETRA_FACES[:3] + [[0, 3, 3]], r"mesh.faces\[3\] = \[0, 3, 3\] is degenerate: it repeats a vertex"),
    ([[0, 0, 0], [1, 0, 0], [2, 0, 0], [0, 0, 1]], TETRA_FACES, r"mesh.faces\[0\] = \[0, 2, 1\] is degenerate: its "
                                                                r"area is 0 m\^2 \(its vertices lie on a line\)"),
    (TETRA, TETRA_FACES[:3] + [[0, 2, 3]], r"not consistently oriented .* edge \(0, 2\) runs the same way in "
                                           r"mesh.faces\[0\] and mesh.faces\[3\]"),
    (TETRA, TETRA_FACES[:3] + [[0, 3, 2, 1, 0]], r"mesh.faces\[3\] must be a triangle or a quad"),
    (TETRA + [[5, 5, 5]], TETRA_FACES, r"mesh.vertices\[4\] = \[5.0, 5.0, 5.0\] is in no face"),
    (TETRA[:3] + [[0, 0, float("nan")]], TETRA_FACES, r"mesh.vertices\[3\] must be 3 finite numbers"),
    ([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], [[0, 1, 2], [0, 2, 3], [1, 0, 3], [1, 3, 2]],
     r"the mesh encloses no volume \(signed volume 0 m\^3"),            # a square, both sides: closed, flat
    (TETRA, "faces", "mesh.faces must be a list of triangles or quads"),
])
def test_a_bad_mesh_is_an_error_naming_the_item(vertices, faces, match):
    with pytest.raises(CraneInputError, match=match):
        Mesh(vertices, faces)


def test_mesh_problems_in_a_scenario_file_are_named_at_their_keys(tmp_path):
    text = MOORED.read_text() + """
[[objects]]
name = "a"
mass = 1.0
position = [5.0, 5.0, 1.0]
[objects.shape]
type = "mesh"
vertices = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]]
faces = [[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 7]]

[[objects]]
name = "b"
mass = 1.0
position = [8.0, 5.0, 1.0]
shape = { type = "mesh", file = "missing.obj" }

[[objects]]
name = "c"
mass = 1.0
position = [8.0, 8.0, 1.0]
shape = { type = "mesh", vertices = [[0, 0, 0]] }

[[objects]]
name = "d"
mass = 1.0
position = [8.0, 8.0, 1.0]
shape = { type = "mesh", file = "bad.obj" }
"""
    (tmp_path / "bad.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 9\n")
    p = tmp_path / "s.toml"
    p.write_text(text)
    with pytest.raises(cranes.ScenarioFileError) as e:
        load_scenario_file(p)
    got = {q.key: q.message for q in e.value.problems}
    assert "index 7 is out of range" in got["objects[0].shape"]
    assert "file not found" in got["objects[1].shape.file"] and str(tmp_path / "missing.obj") in \
        got["objects[1].shape.file"]
    assert "is required" in got["objects[2].shape.faces"]
    assert "line 8: vertex number 9 is out of range" in got["objects[3].shape.file"]
