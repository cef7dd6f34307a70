"""A sweep's cases keep the files their base scenario names (issue 21 item 4).

Each case's scenario is written into DIR/cases/; a relative file name copied as it stands resolved
from there (``barges[0].hydrodynamics.database: file not found (looked for 'sweep1/cases/bem/...')``).
No simulation and no dask: plan_sweep only writes and reads the cases (well under a few seconds).
"""
import shutil
from pathlib import Path

import pytest

from cranes.scenario._paths import FILE_KEYS, absolute_paths
from cranes.sweep.file import load_sweep_file, parse_key_path
from cranes.sweep.dataset import plan_sweep

ROOT = Path(__file__).resolve().parents[1]
SHIPPED = ROOT / "validation" / "data" / "scenarios"
BEM = ROOT / "validation" / "data" / "bem" / "crane_2000.nc"


def _base_with_database(folder: Path, db_text: str) -> Path:
    """moored_2000 with a BEM database named ``db_text`` (relative to ``folder``)."""
    src = (SHIPPED / "moored_2000.toml").read_text()
    src = src.replace("\n[[barges.members]]", f'\n[barges.hydrodynamics]\nmodel = "bem"\ndatabase = "{db_text}"\n'
                      "\n[[barges.members]]", 1)
    folder.mkdir(parents=True, exist_ok=True)
    p = folder / "base.toml"
    p.write_text(src)
    return p


SWEEP = """
[sweep]
base = "../scenario/base.toml"
[sweep.set]
"simulation.t_end" = 0.1
[[parameters]]
key = "barges[0].hull.kg"
values = [0.3, 0.31]
"""


def test_the_base_scenarios_database_resolves_from_its_own_folder(tmp_path):
    (tmp_path / "scenario" / "bem").mkdir(parents=True)
    shutil.copy(BEM, tmp_path / "scenario" / "bem" / "barge.nc")
    _base_with_database(tmp_path / "scenario", "bem/barge.nc")
    (tmp_path / "sweeps").mkdir()
    f = tmp_path / "sweeps" / "s.toml"
    f.write_text(SWEEP)
    plan = plan_sweep(load_sweep_file(f), tmp_path / "sweeps" / "out")
    assert not plan.done, [r["error"] for r in plan.done.values()]      # no case failed to load
    assert len(plan.todo) == 2
    for task in plan.todo:
        db = task.document.scenario.barges[0].hydrodynamics.database
        assert Path(db) == (tmp_path / "scenario" / "bem" / "barge.nc").resolve()


def test_a_relative_database_that_a_parameter_sets_resolves_from_the_sweep_files_folder(tmp_path):
    (tmp_path / "scenario" / "bem").mkdir(parents=True)
    shutil.copy(BEM, tmp_path / "scenario" / "bem" / "barge.nc")
    _base_with_database(tmp_path / "scenario", "bem/barge.nc")
    (tmp_path / "sweeps" / "dbs").mkdir(parents=True)
    shutil.copy(BEM, tmp_path / "sweeps" / "dbs" / "other.nc")
    f = tmp_path / "sweeps" / "s.toml"
    f.write_text(SWEEP.replace('key = "barges[0].hull.kg"\nvalues = [0.3, 0.31]',
                               'key = "barges[0].hydrodynamics.database"\nvalues = ["dbs/other.nc", '
                               f'"{(tmp_path / "scenario" / "bem" / "barge.nc").as_posix()}"]'))
    plan = plan_sweep(load_sweep_file(f), tmp_path / "sweeps" / "out")
    assert not plan.done, [r["error"] for r in plan.done.values()]
    got = [Path(t.document.scenario.barges[0].hydrodynamics.database) for t in plan.todo]
    assert got == [(tmp_path / "sweeps" / "dbs" / "other.nc").resolve(),
                   (tmp_path / "scenario" / "bem" / "barge.nc").resolve()]


def _get(doc, key):
    """The value at a FILE_KEYS key path (first entry of an array) of a plain document."""
    node = doc
    for part in parse_key_path(key):
        node = node[0] if isinstance(part, tuple) else node[part]
    return node


DOC = {"mooring_deck": {"file": "decks/lines.txt"},
       "barges": [{"name": "b", "hull": {"shape": {"mesh": "meshes/hull.gdf"}},
                   "hydrodynamics": {"database": "bem/b.nc"}}],
       "objects": [{"name": "module", "shape": {"type": "mesh", "file": "meshes/module.obj"}}]}


@pytest.mark.parametrize("key", FILE_KEYS)
def test_every_file_key_is_made_absolute_and_an_absolute_one_is_kept(tmp_path, key):
    out = absolute_paths(DOC, tmp_path)
    assert Path(_get(out, key)) == (tmp_path / _get(DOC, key)).resolve()
    again = absolute_paths(out, tmp_path / "elsewhere")                   # absolute: unchanged
    assert _get(again, key) == _get(out, key)


def test_a_deck_given_as_a_string_and_values_of_the_wrong_type(tmp_path):
    assert absolute_paths({"mooring_deck": "lines.txt"}, tmp_path) == {"mooring_deck": str(tmp_path / "lines.txt")}
    bad = {"mooring_deck": {"file": 3}, "barges": [{"hydrodynamics": {"database": ["x"]}}, "not a table"]}
    assert absolute_paths(bad, tmp_path) == bad            # left for the scenario reader to report


def test_the_input_document_is_not_changed(tmp_path):
    import copy

    before = copy.deepcopy(DOC)
    absolute_paths(DOC, tmp_path)
    assert DOC == before
