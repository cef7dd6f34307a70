"""The structure of cranes/ after splitting Model (issue 9, section 1): imports run one way, no module
reaches into another's private state, only the assembly builds bodies and joints, and a load provider
added from outside gets every hook of the interface (cranes.loads) at the documented moments."""
from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import cranes
from cranes.loads import Load

PACKAGE = Path(cranes.__file__).parent

# layer of each module of the split: a module may import only modules of a lower layer
LAYERS = {"model": 4, "timeloop": 3, "statics": 3, "hydrostatic_load": 2, "mooring_coupling": 2, "wires": 2,
          "dynamic_lines": 2, "dynamic_deck": 2, "wave_load": 2, "drift_load": 2, "current_load": 2, "radiation_load": 2,
          "viscous_load": 2, "loads": 1, "assembly": 1}
SPLIT = tuple(LAYERS)


def _intra_imports(name, top_level=False):
    """Modules of the cranes package that cranes/<name>.py imports (at any depth of the file, or only
    at its top level)."""
    tree = ast.parse((PACKAGE / f"{name}.py").read_text())
    out = set()
    for node in (tree.body if top_level else ast.walk(tree)):
        if isinstance(node, ast.ImportFrom) and node.level == 1:
            if node.module:
                out.add(node.module.split(".")[0])
            else:
                out.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and (node.module or "").startswith("cranes."):
            out.add(node.module.split(".")[1])
    return out


def test_the_split_modules_exist_and_are_small():
    for name in SPLIT:
        n = len((PACKAGE / f"{name}.py").read_text().splitlines())
        assert n < 400, f"cranes/{name}.py has {n} lines"


def test_imports_run_one_way_model_timeloop_statics_loads_assembly():
    for name, layer in LAYERS.items():
        for dep in _intra_imports(name):
            if dep in LAYERS:
                assert LAYERS[dep] < layer, f"cranes.{name} (layer {layer}) imports cranes.{dep} (layer {LAYERS[dep]})"
    # the helpers below the split import none of it
    for path in PACKAGE.glob("*.py"):
        # the orchestrators above the model: the CLI, the replay and the sweep runner (it builds models)
        if path.stem in LAYERS or path.stem in ("__init__", "__main__", "cli", "replay", "_cli_plots", "sweep"):
            continue
        assert not _intra_imports(path.stem) & set(LAYERS), path.name


def test_no_import_time_cycle_in_the_package():
    """(The split modules have no cycle at any depth: the layer test above. Elsewhere two function-level
    imports, scenario_file <-> scenario_writer, are not import-time cycles.)"""
    graph = {p.stem: _intra_imports(p.stem, top_level=True) - {"__init__"} for p in PACKAGE.glob("*.py") if p.stem != "__init__"}
    state = {}

    def visit(n, path):
        if state.get(n) == 1:
            raise AssertionError(f"import cycle: {' -> '.join(path + [n])}")
        if state.get(n) == 2:
            return
        state[n] = 1
        for d in graph.get(n, ()):
            visit(d, path + [n])
        state[n] = 2

    for n in graph:
        visit(n, [])


@pytest.mark.parametrize("name", SPLIT)
def test_each_module_imports_alone(name):
    """A fresh interpreter imports the module with the package's __init__ NOT run first (a stub package):
    it must bring in its own dependencies, and an import cycle would fail on a partly initialised module."""
    code = (f"import sys, types; pkg = types.ModuleType('cranes'); pkg.__path__ = [{str(PACKAGE)!r}]; "
            f"sys.modules['cranes'] = pkg; import importlib; importlib.import_module('cranes.{name}'); "
            f"print(sorted(m for m in sys.modules if m.startswith('cranes.')))")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    loaded = {m.split(".")[1] for m in ast.literal_eval(r.stdout.strip().splitlines()[-1])}
    # it loads only what lies below it
    assert all(LAYERS[m] < LAYERS[name] for m in loaded & set(LAYERS) - {name}), (name, loaded)


def test_no_module_reaches_into_another_objects_private_state():
    """``x._name`` only on ``self`` (module-level private helpers and Exudyn's API excepted)."""
    for name in SPLIT:
        tree = ast.parse((PACKAGE / f"{name}.py").read_text())
        for node in ast.walk(tree):
            if isinstance(node, ast.Attribute) and node.attr.startswith("_") and not node.attr.startswith("__"):
                owner = node.value
                ok = isinstance(owner, ast.Name) and owner.id == "self"
                ok = ok or (isinstance(owner, ast.Attribute) and isinstance(owner.value, ast.Name)
                            and owner.value.id == "self" and name == "model")   # Model's own parts
                assert ok, f"cranes/{name}.py line {node.lineno}: .{node.attr} on {ast.unparse(owner)}"


def test_only_the_assembly_creates_bodies_and_joints():
    for path in PACKAGE.glob("*.py"):
        text = path.read_text()
        for item in ("CreateRigidBody", "ObjectJointGeneric", "CreateRevoluteJoint"):
            if path.stem != "assembly":
                assert item not in text, f"{path.name} uses {item}"
    # and the time loop and the statics add no items at all
    for name in ("timeloop", "statics", "model"):
        text = (PACKAGE / f"{name}.py").read_text()
        assert "itemInterface" not in text and "AddObject" not in text and "AddLoad" not in text, name


class Spy(Load):
    """A load that adds nothing and records when each hook is called."""

    def __init__(self):
        self.calls = []

    def add(self, asm):
        self.calls.append(("add", len(asm.bodies)))

    def setup(self, asm, loads):
        self.calls.append(("setup", len(loads)))

    def start(self, asm):
        self.calls.append(("start", asm.static))

    def prepare(self, asm, t):
        self.calls.append(("prepare", t))

    def update(self, asm, t):
        self.calls.append(("update", t))

    def refresh(self, asm):
        self.calls.append(("refresh", None))

    def statics_begin(self, asm):
        self.calls.append(("statics_begin", asm.static))

    def statics_end(self, asm):
        self.calls.append(("statics_end", None))


def test_a_load_added_from_outside_gets_every_hook_and_changes_nothing():
    sc = cranes.load_scenario("moored_2000")
    plain = cranes.build(sc)
    plain.equilibrium()
    # the same records as the run below: every record re-solves every line (the relinearisation
    # distance of the coupling), so another record interval changes the run at round-off
    ref = plain.simulate(0.1, 0.01, record_interval=0.05)
    spy = Spy()
    m = cranes.Model(sc, extra_loads=[spy])
    assert spy.calls == [("add", 3), ("setup", len(cranes.model.load_providers()) + 1)]
    eq = m.equilibrium()
    kinds = [c[0] for c in spy.calls[2:]]
    assert kinds[0] == "statics_begin" and spy.calls[2][1] is True
    # one default statics iteration (prepare(0), update(0), refresh) per outer iteration, then the end,
    # then one settle at the equilibrium
    assert kinds[1:] == ["prepare", "update", "refresh"] * eq.iterations + ["statics_end", "prepare", "update",
                                                                          "refresh"]
    spy.calls.clear()
    res = m.simulate(0.1, 0.01, record_interval=0.05)
    np.testing.assert_array_equal(res.motion, ref.motion)
    assert spy.calls[0] == ("start", True)
    assert spy.calls[1] == ("prepare", 0.0)
    updates = [t for k, t in spy.calls if k == "update"]
    prepares = [t for k, t in spy.calls if k == "prepare"]
    # update at t = 0, then after each of the 10 accepted steps (the step-end times)
    assert updates == pytest.approx([0.0] + [0.01 * k for k in range(1, 11)], abs=1e-12)
    # prepare at the start, then before each step with the step's END time
    assert prepares[0] == 0.0 and prepares[1:11] == pytest.approx([0.01 * k for k in range(1, 11)], abs=1e-12)
    # refresh only when a record is due: at t = 0 (twice: start and record), 0.05, 0.1
    assert sum(1 for k, _ in spy.calls if k == "refresh") == 4
