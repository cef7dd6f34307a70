"""Time-domain confirmations of a plan (issue 24, item 5; cranes/sweep/confirm.py): which sea states are confirmed,
how the TD limit replaces the screen's, the excursions, and the lift example plan
(validation/data/plans/lift_module_plan.toml) end to end in a short form (one sea state, two seeds of 10 s at
the scenario's scale, through a local Dask cluster: about a minute); the full example is marked slow.
"""
import csv
import json
import math
from pathlib import Path

import numpy as np
import pytest

from cranes.cli.commands import main
from cranes.errors import CraneInputError
from cranes.hydro.screening import Screen
from cranes.output.operability_envelope import Criterion, operability_envelope
from cranes.sweep.confirm import Confirmation, _limit_hs, confirmed_envelope, excursion, select_sea_states
from cranes.sweep.plan_file import load_plan_file

ROOT = Path(__file__).resolve().parents[1]
EXAMPLE = ROOT / "validation" / "data" / "plans" / "lift_module_plan.toml"


def _screen(unit):
    """A screen of one response whose MPM per unit Hs is ``unit`` (n_headings, n_tp), Hs 1..4 m."""
    unit = np.asarray(unit, dtype=float)
    hs = np.array([1.0, 2.0, 3.0, 4.0])
    mpm = unit[None, ..., None] * hs
    return Screen(names=("r",), hs=hs, tp=np.arange(1.0, unit.shape[1] + 1), headings=np.zeros(unit.shape[0]),
                  gamma=3.3, duration=100.0, sigma=mpm / 3, tz=np.ones_like(mpm), mpm=mpm,
                  per_unit_hs=unit[None] / 3)


def test_the_sea_states_within_the_margin_nearest_first():
    sc = _screen([[1.0, 0.5]])                       # u = hs (Tp 1), hs / 2 (Tp 2) for allowed 1
    got = select_sea_states(sc, [Criterion("r", 1.0)], 0.3, 10)
    assert got == [(0, 0, 0), (0, 1, 1)]             # u = 1 exactly at (Tp 1, Hs 1) and (Tp 2, Hs 2)
    got = select_sea_states(sc, [Criterion("r", 2.5)], 0.3, 10)    # u = 0.4, 0.8, 1.2, 1.6 / 0.2, ... 0.8
    assert got == [(0, 0, 1), (0, 0, 2), (0, 1, 3)]  # |u - 1| = 0.2, 0.2, 0.2 (stable order)
    assert select_sea_states(sc, [Criterion("r", 2.5)], 0.3, 1) == [(0, 0, 1)]
    with pytest.raises(CraneInputError, match="margin"):
        select_sea_states(sc, [Criterion("r", 1.0)], 1.5, 3)


def test_the_td_limit_between_and_beyond_the_confirmed_sea_states():
    assert _limit_hs([1.0, 2.0], [0.8, 1.2]) == pytest.approx(1.5)          # linear between the bracketing pair
    assert _limit_hs([2.0, 1.0], [1.2, 0.8]) == pytest.approx(1.5)          # in any order
    assert _limit_hs([1.0], [0.5]) == pytest.approx(2.0)                    # one: Hs / u
    assert _limit_hs([1.0, 2.0], [0.2, 0.9]) == pytest.approx(2.0 / 0.9)    # none brackets: the nearest to 1


def _confirmation(i, j, k, hs, td, name="c", fd=1.0):
    return Confirmation(hs=hs, tp=1.0, heading=0.0, i=i, j=j, k=k, fd={name: fd}, td={name: td},
                        td_error={name: 0.0}, allowed={name: 1.0}, maxima={name: (td, td)}, seeds=2, failed=(),
                        wall_seconds=(1.0, 1.0), cpu_seconds=(1.0, 1.0), run_seconds=10.0)


def test_the_envelope_takes_the_td_limit_where_it_ran():
    sc = _screen([[1.0, 0.5]])
    env = operability_envelope(sc, [Criterion("r", 1.0, name="c")])
    assert env.hs_limit.tolist() == [[1.0, 2.0]]
    new, source = confirmed_envelope(env, [_confirmation(0, 1, 1, 2.0, 1.25)])     # TD 25 % above its limit
    assert source.tolist() == [["FD", "TD"]]
    assert new.hs_limit[0, 0] == 1.0 and new.hs_limit[0, 1] == pytest.approx(2.0 / 1.25)
    assert new.governing[0, 1] == "c" and env.hs_limit[0, 1] == 2.0              # the screen's is kept apart
    two = [_confirmation(0, 1, 0, 1.0, 0.5), _confirmation(0, 1, 1, 2.0, 1.5)]    # bracketing: linear in Hs
    assert confirmed_envelope(env, two)[0].hs_limit[0, 1] == pytest.approx(1.5)


def test_excursions_from_the_static_value_after_the_ramp():
    t = np.linspace(0.0, 10.0, 101)
    x = 5.0 + np.where(t < 2.0, 3.0 * np.sin(t), np.sin(t))      # a large swing inside the ramp is left out
    assert excursion(t, x, 2.0) == pytest.approx(1.0, abs=2e-3)
    assert excursion(t, x, 2.0, down=True) == pytest.approx(1.0, abs=2e-3)
    assert excursion(t, x, 0.0) == pytest.approx(3.0 * math.sin(1.6), rel=1e-3)   # the ramp's at t = 1.6 s
    with pytest.raises(CraneInputError, match="before the ramp"):
        excursion(t, x, 20.0)


def test_the_example_plan_loads():
    spec = load_plan_file(EXAMPLE)
    assert spec.confirm is not None and spec.confirm.seeds == 4
    assert spec.confirm.run_seconds == pytest.approx(1200.0 / math.sqrt(40.0))
    kinds = {c.name: c.kind for c in spec.criteria}
    assert kinds["hook_daf"] == "daf" and kinds["sling_slack"] == "slack" and kinds["module_swing"] == "max"


def _short(tmp_path):
    text = EXAMPLE.read_text(encoding="utf-8")
    text = text.replace('scenario = "lift_module_hanging.toml"', f'scenario = "{EXAMPLE.parent / "lift_module_hanging.toml"}"')
    text = text.replace('headings_deg = [0.0, 45.0, 90.0]', 'headings_deg = [90.0]')
    text = text.replace('tp = { start = 4.0, stop = 14.0, num = 11 }', 'tp = [8.0, 9.0]')
    text = text.replace('hs = { start = 0.25, stop = 3.0, num = 12 }', 'hs = [1.0, 2.0]')
    text = text.replace('omega = { start = 0.3, stop = 40.0, num = 800 }', 'omega = { start = 0.3, stop = 30.0, num = 300 }')
    text = text.replace('margin = 0.15', 'margin = 0.9').replace('max_cases = 6', 'max_cases = 1')
    text = text.replace('seeds = 4', 'seeds = 2').replace('run_seconds = 1200.0', 'run_seconds = 63.3')
    text = text.replace('file = "synthetic_3h_3y.csv"', f'file = "{ROOT / "validation/data/metocean/synthetic_3h_3y.csv"}"')
    p = tmp_path / "plan.toml"
    p.write_text(text, encoding="utf-8")
    return p


def test_the_lift_plan_end_to_end_with_one_confirmation(tmp_path, capsys):
    out = tmp_path / "out"
    assert main(["plan", str(_short(tmp_path)), "--out", str(out)]) == 0
    captured = capsys.readouterr()
    assert "confirmation 2/2" in captured.err and "time-domain confirmations (1 sea states" in captured.out
    rows = list(csv.DictReader(l for l in (out / "fd_vs_td.csv").open(encoding="utf-8") if not l.startswith("#")))
    names = [r["criterion"] for r in rows]
    assert names[:2] == ["hook_daf", "sling_slack:sling_1"] and "roll" in names
    summary = json.loads((out / "plan.json").read_text(encoding="utf-8"))
    env = summary["envelope"]
    (j,) = [j for j, _ in enumerate(env["tp_s"]) if env["source"][0][j] == "TD"]
    assert float(rows[0]["tp_s"]) == pytest.approx(env["tp_s"][j], rel=1e-3)
    # the TD cell: each criterion's Hs where the line from (0, u0) (the wind's utilisation without waves) through
    # the one confirmed sea state's u = TD / allowed reaches 1, the least of them (full scale)
    lam = 40.0
    u0 = summary["confirmations"]["sea_states"][0]["no_waves_utilisation"]
    assert set(u0) == {r["criterion"] for r in rows} and all(0 < v < 1 for v in u0.values())
    limits = {}
    for r in rows:
        u, z = float(r["td_mpm"]) / float(r["allowed"]), u0[r["criterion"]]
        limits[r["criterion"]] = float(r["hs_model_m"]) * (1 - z) / (u - z) * lam if u > z else math.inf
    assert env["hs_limit_m"][0][j] == pytest.approx(min(min(limits.values()), 2.0), rel=1e-3)
    for r in rows:
        maxima = [float(v) for v in r["seed_maxima"].split()]
        assert len(maxima) == 2 and all(v >= 0 for v in maxima), r
    cases = sorted((out / "confirm").glob("*.toml"))
    assert len(cases) == 2 and "hs = " in cases[0].read_text(encoding="utf-8")
    conf = summary["confirmations"]
    assert conf["cases"] == 1 and conf["seeds"] == 2 and conf["median_cpu_seconds_per_simulated_hour"] > 0
    assert (out / "fd_vs_td.png").stat().st_size > 1000 and "Time-domain confirmations" in \
        (out / "report.html").read_text(encoding="utf-8")


@pytest.mark.slow
def test_the_whole_lift_example_plan(tmp_path):
    """The shipped example as it is (6 sea states x 4 seeds of 1200 s full scale: about 8 CPU minutes), every run
    ok (on main between the moving touchdown and 4694aee one of them, 45 deg, Tp 6 s, Hs 1 m, seed 3, stopped with
    a SolverError at its last step; it runs again on 4694aee)."""
    out = tmp_path / "out"
    assert main(["plan", str(EXAMPLE), "--out", str(out)]) == 0
    summary = json.loads((out / "plan.json").read_text(encoding="utf-8"))
    conf = summary["confirmations"]
    assert conf["cases"] == 6 and conf["seeds"] == 24
    assert all(not s["failed"] for s in conf["sea_states"])
    assert all(math.isfinite(v) for s in conf["sea_states"] for v in s["td_mpm"].values())
    assert sum(v == "TD" for row in summary["envelope"]["source"] for v in row) == 6
