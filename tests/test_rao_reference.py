"""The independent RAO reference of issue 25 item 3 (validation.rao_reference, cranes.hydro.rao_exact): the solved
RAO's equation against model_rao on the same database, its refusals, the shipped reference file against the
inputs it states, and the reference's code path on a coarse mesh (the full solve: make_rao_reference.py)."""
import json
import math
import warnings

import numpy as np
import pytest

pytest.importorskip("capytaine")

import cranes
from cranes.hydro import bem, rao, rao_exact
from validation import rao_reference
from validation import waves as study

SHIPPED = rao.SHIPPED_BEM / "crane_1200.nc"


@pytest.fixture(scope="module")
def model():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", cranes.CraneWarning)
        m = cranes.build(study._bem_scenario("crane_1200"))
        m.equilibrium()
    return m


@pytest.mark.parametrize("heading_deg", [0.0, 90.0])
def test_solved_rao_equals_model_rao_on_the_databases_own_grid(model, heading_deg):
    """At a database's own frequencies and headings model_rao's interpolations return the solved values, so the
    two are the same equation with the same matrices: equal to rounding (1e-9)."""
    ds = bem.load_database(SHIPPED)
    w = ds["omega"].values
    a = rao.model_rao(model, "crane_1200", math.radians(heading_deg), w, radiation="table")
    b = rao_exact.solved_rao(model, "crane_1200", math.radians(heading_deg), ds)
    assert np.max(np.abs(a.xi - b.xi)) <= 1e-9 * np.max(np.abs(a.xi))
    assert np.max(np.abs(a.com - b.com)) <= 1e-9 * np.max(np.abs(a.com))
    # a selection by period picks the same rows
    c = rao_exact.solved_rao(model, "crane_1200", math.radians(heading_deg), ds, periods=[2 * math.pi / w[7]])
    assert np.allclose(c.xi[0], b.xi[7], rtol=0, atol=1e-12 * np.max(np.abs(b.xi)))


def test_solved_rao_refuses_what_was_not_solved(model):
    ds = bem.load_database(SHIPPED)
    with pytest.raises(cranes.CraneInputError, match=r"period 0\.7 s"):
        rao_exact.solved_rao(model, "crane_1200", 0.0, ds, periods=[0.7])
    with pytest.raises(cranes.CraneInputError, match=r"heading 10\.0 deg"):
        rao_exact.solved_rao(model, "crane_1200", math.radians(10.0), ds)


def test_the_shipped_reference_is_what_its_inputs_say():
    """The file holds the stated mesh (4576 hull panels, not the shipped database's 2100; with its lid), the study's
    periods and headings, and the input hash of this code's inputs for them (it came from solve_reference)."""
    ds = rao_reference.load_reference()
    spec = rao_reference.hull_input("crane_1200", rao_reference.RESOLUTION, rao_reference.PERIODS)
    assert ds.attrs["input_hash"] == spec.key()
    body = json.loads(ds.attrs["inputs"])["bodies"][0]
    assert body["resolution"] == [40, 16, 9] and body["lid"] is True
    shipped = json.loads(bem.load_database(SHIPPED).attrs["inputs"])["bodies"][0]
    assert shipped["resolution"] != body["resolution"]
    assert ds.sizes["face__crane_1200"] == 4576 and bem.load_database(SHIPPED).sizes["face__crane_1200"] == 2100
    assert np.allclose(np.sort(rao_reference.periods_of(ds)), np.sort(rao_reference.PERIODS), rtol=1e-12)
    assert np.allclose(np.degrees(ds["wave_direction"].values), [0.0, 90.0])
    assert min(rao_reference.PERIODS) == pytest.approx(2 * math.pi / bem.default_omegas()[-1], rel=1e-12)
    per = json.loads(ds.attrs["solve_seconds_per_frequency"])
    assert len(per) == len(rao_reference.PERIODS) and min(per) > 0


def test_reference_code_path_on_a_coarse_mesh(tmp_path, model):
    """solve_reference as the shipped file was made, on a 144-panel mesh at one period: the parts are reused
    (an interrupted run resumes to the same numbers), and the solved RAO on it is the same physics as the shipped
    database's: beam-sea sway and heave at 2 s (above their periods, mostly stiffness and Froude-Krylov) within 3 %;
    roll, whose moments a draft of 2 panels resolves crudely, was 5.7 % low (1.051 against 1.114 rad/m): 10 %."""
    kw = dict(resolution=(6, 3, 2), periods=(2.0,), parts_dir=tmp_path / "parts")
    first = rao_reference.solve_reference("crane_1200", **kw)
    again = rao_reference.solve_reference("crane_1200", **kw)
    assert first.attrs["input_hash"] == again.attrs["input_hash"]
    assert np.array_equal(first["excitation_force"].values, again["excitation_force"].values)
    assert first.sizes["face__crane_1200"] == 144 and "added_mass_infinite" not in first
    coarse = rao_exact.solved_rao(model, "crane_1200", math.pi / 2, first).amplitude()[0]
    shipped = rao.model_rao(model, "crane_1200", math.pi / 2, [math.pi], radiation="table").amplitude()[0]
    for j, tol in ((1, 0.03), (2, 0.03), (3, 0.10)):
        assert coarse[j] == pytest.approx(shipped[j], rel=tol), j


def test_reference_rule_by_hand():
    """P per kind over the band; checked where a motion passes 5 % of P at some period; denominators max(|x|, 5 % P)."""
    amp = np.array([[1.0, 0.0, 0.02, 0.0, 4.0, 0.1],
                    [0.5, 0.01, 0.2, 0.0, 10.0, 0.3]])
    checked, scale = study.reference_rule(amp, 0.05)
    assert checked[0].tolist() == [True, False, True, False, True, False]
    assert checked[1].tolist() == checked[0].tolist()
    assert scale[0].tolist() == [1.0, 0.05, 0.05, 0.5, 4.0, 0.5]
    assert scale[1].tolist() == [0.5, 0.05, 0.2, 0.5, 10.0, 0.5]
