"""cranesim plan (issue 24, item 7 in part; cranes/cli/plan.py, cranes/sweep/plan.py, cranes/sweep/plan_file.py):
a small plan of the shipped 1:40 barge run end to end, its outputs checked against each other through Froude
scaling, and the plan file's checks. A few seconds.
"""
import csv
import json
import math
from pathlib import Path

import pytest

from cranes.cli.commands import main
from cranes.sweep.plan_file import PlanFileError, load_plan_file

ROOT = Path(__file__).resolve().parents[1]
EXAMPLE = ROOT / "validation" / "data" / "plans" / "moored_1200_lift.toml"


def _small(tmp_path):
    text = EXAMPLE.read_text(encoding="utf-8")
    text = text.replace('headings_deg = [0.0, 45.0, 90.0, 135.0, 180.0]', 'headings_deg = [0.0, 90.0]')
    text = text.replace('tp = { start = 4.0, stop = 16.0, num = 25 }', 'tp = { start = 6.0, stop = 12.0, num = 4 }')
    text = text.replace('omega = { start = 0.05, stop = 40.0, num = 800 }', 'omega = { start = 0.05, stop = 30.0, num = 400 }')
    text = text.replace('file = "synthetic_3h_3y.csv"', f'file = "{ROOT / "validation/data/metocean/synthetic_3h_3y.csv"}"')
    p = tmp_path / "plan.toml"
    p.write_text(text, encoding="utf-8")
    return p


def test_the_example_plan_loads():
    spec = load_plan_file(EXAMPLE)
    assert spec.scale == 40.0 and spec.t_pop_hours + spec.contingency_hours == 18.0
    assert [c.name for c in spec.criteria] == ["roll", "pitch", "boom_tip_heave", "boom_tip_surge"]
    assert spec.criteria[0].allowed == pytest.approx(math.radians(3.0)) and spec.metocean.is_file()


def test_plan_end_to_end_and_froude_scaling(tmp_path, capsys):
    out = tmp_path / "out"
    assert main([ "plan", str(_small(tmp_path)), "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "(synthetic series)" in printed and "OP_LIM (m) per Tp (s) and heading, full scale" in printed
    for name in ("envelope.csv", "screen.csv", "windows_by_month.csv", "windows.csv", "plan.json", "envelope.png",
                 "windows.png", "report.html"):
        assert (out / name).is_file(), name
    assert "SYNTHETIC metocean series" in (out / "report.html").read_text(encoding="utf-8")
    assert (out / "windows_by_month.csv").read_text().startswith("# metocean series: synthetic")
    summary = json.loads((out / "plan.json").read_text())
    assert summary["reference_hours"] == 18.0 and summary["metocean"]["label"] == "synthetic"
    # the envelope at full scale against the model-scale screen: a rotation's limit is 40 x allowed / (MPM per
    # unit model Hs) at Tp / sqrt(40); a translation's allowed value is first divided by 40
    screen = {(r["response"], float(r["heading_deg"]), round(float(r["tp_model_s"]) * math.sqrt(40.0), 2)):
              float(r["mpm_per_unit_hs_model"]) for r in csv.DictReader((out / "screen.csv").open())}
    allowed = {"roll": ("crane_1200.roll", math.radians(3.0)), "pitch": ("crane_1200.pitch", math.radians(2.0)),
               "boom_tip_heave": ("boom_tip.z", 3.0 / 40.0), "boom_tip_surge": ("boom_tip.x", 3.0 / 40.0)}
    rows = list(csv.DictReader((out / "envelope.csv").open()))
    assert len(rows) == 2 * 4
    for r in rows:
        key = round(float(r["tp_s"]), 2)
        limits = {n: 40.0 * a / screen[(resp, float(r["heading_deg"]), key)] for n, (resp, a) in allowed.items()}
        gov = min(limits, key=limits.get)
        assert float(r["op_lim_hs_m"]) == pytest.approx(min(limits[gov], 5.0), rel=1e-3)
        assert r["governing"] == (gov if limits[gov] <= 5.0 else "none")


@pytest.mark.parametrize("edit, message", [
    (('alpha = 1.0', 'alpha = 1.2'), r"operation\.alpha: must be in \(0, 1\] \(got 1\.2\)"),
    (('alpha = 1.0', 'alpha_table = "none.toml"'), r"operation\.alpha_table: no such file 'none\.toml'"),
    (('t_pop_hours = 12.0', 't_pop_hours = 80.0'), r"operation\.t_pop_hours: 80 h is not below 72 h"),
    (('max_deg = 3.0', 'max_deg = -3.0'), r"criteria\[0\]: give one of max"),
    (('barge = "crane_1200"', 'barge = 7'), r"plan\.barge: required"),
    (('gamma = 3.3', 'gama = 3.3'), r"screen\.gama: unknown key"),
    (('tp = { start = 4.0, stop = 16.0, num = 25 }', 'tp = [8.0, 6.0]'), r"screen\.tp: must be increasing positive"),
])
def test_bad_plan_files_name_the_key_and_value(tmp_path, edit, message):
    p = tmp_path / "bad.toml"
    p.write_text(EXAMPLE.read_text(encoding="utf-8").replace(*edit), encoding="utf-8")
    with pytest.raises(PlanFileError, match=message):
        load_plan_file(p)
