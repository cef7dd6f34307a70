"""cranesim sweep on a real local Dask cluster: records, reruns, failures, the dataset, the report,
bit-identical cases, the limits' arithmetic, and a cluster that listens on the loopback interface only.

Tiny cases (the 1200-ton model barge on its springs for 1 s): the module costs about 10-15 s, most
of it starting the local cluster's worker processes.
"""
import json
import math
import socket

import numpy as np
import pytest

pytest.importorskip("distributed")
xr = pytest.importorskip("xarray")

from cranes import Results, build                                            # noqa: E402
from cranes.cli.commands import main                                                  # noqa: E402
from cranes.scenario.file import load_scenario_document                      # noqa: E402
from cranes.sweep.case import evaluate_limits                                     # noqa: E402

SWEEP = """
[sweep]
name = "tiny"
base = "moored_1200"
combine = "zip"
[sweep.set]
"simulation.dt" = 0.01
[[parameters]]
key = "lines[*].stiffness"
name = "stiffness_scale"
scale = true
values = [1.0, 1.1, 1.0, -1.0]
[[parameters]]
key = "simulation.displacements[0].roll_deg"
name = "roll_deg"
values = [1.0, 0.5, 1.0, 1.0]
unit = "deg"
[[parameters]]
key = "simulation.t_end"
name = "t_end"
values = [1.0, 1.0, 0.5, 1.0]
[outputs]
time_series = true
[[limits]]
name = "tension"
kind = "line_tension"
max = 8.6
window = [0.8, 1.0]
[[limits]]
name = "roll"
kind = "body_motion"
bodies = "crane_1200"
dof = "roll"
max_abs_deg = 0.8
"""


@pytest.fixture(scope="module")
def swept(tmp_path_factory):
    d = tmp_path_factory.mktemp("sweep")
    f = d / "tiny.toml"
    f.write_text(SWEEP)
    code = main(["sweep", str(f), "--out", str(d / "out"), "--workers", "2", "--quiet"])
    return f, d / "out", code


def _records(out):
    return {p.stem: json.loads(p.read_text()) for p in sorted((out / "cases").glob("*.json"))}


def test_records_dataset_and_failures(swept):
    f, out, code = swept
    assert code == 1                                   # two cases failed (reported, not fatal)
    recs = _records(out)
    assert len(recs) == 4
    by_index = {int(k.split("-")[0]): r for k, r in recs.items()}
    assert [by_index[i]["status"] for i in range(4)] == ["ok", "ok", "failed", "failed"]
    assert "window [0.8, 1.0] s holds no recorded time" in by_index[2]["error"]         # failed on the worker
    assert "invalid scenario" in by_index[3]["error"] and "stiffness" in by_index[3]["error"]
    assert by_index[0]["pid"] != __import__("os").getpid()                           # ran in a worker process
    ds = xr.open_dataset(out / "sweep.nc").load()
    assert ds["status"].dims == ("case",) and list(ds["status"].values) == ["ok", "ok", "failed", "failed"]
    np.testing.assert_array_equal(ds["roll_deg"].values, [1.0, 0.5, 1.0, 1.0])
    assert list(ds["line"].values) == ["MF01", "MF02", "MF03", "MF04"]
    assert np.isnan(ds["line_tension_max"].values[2:]).all() and np.isfinite(ds["line_tension_max"].values[:2]).all()
    # the dataset holds exactly what the records say
    np.testing.assert_array_equal(ds["line_tension_max"].values[0],
                                  by_index[0]["outputs"]["line_tension"]["stats"]["max"])
    assert ds["roll_utilisation"].values[0] == by_index[0]["limits"]["roll"]["utilisation"]
    # roll: 1 deg start > 0.8 deg fails, 0.5 deg passes (free decay from the start)
    assert list(ds["roll_pass"].values[:2]) == [False, True]
    assert ds["roll_utilisation"].values[0] == pytest.approx(1.0 / 0.8, rel=1e-9)
    rows = (out / "summary.csv").read_text().splitlines()
    assert len(rows) == 5 and rows[0].startswith("case_id,stiffness_scale,roll_deg,t_end,status,operable")
    assert rows[3].split(",")[4] == "failed"


def test_case_alone_is_bit_identical_to_the_sweep(swept):
    _, out, _ = swept
    recs = _records(out)
    for cid, rec in recs.items():
        if rec["status"] != "ok":
            continue
        doc = load_scenario_document(out / "cases" / f"{cid}.toml")          # run alone, in this process
        model = build(doc.scenario)
        model.equilibrium(tolerance=1e-9)
        for d in doc.run.displacements:
            model.displace(d.barge, surge=d.surge, sway=d.sway, heave=d.heave, roll=d.roll, pitch=d.pitch,
                           yaw=d.yaw)
        alone = model.simulate(doc.run.t_end, doc.run.dt)
        inside = Results.from_npz(out / "cases" / f"{cid}.npz")
        for name in ("time", "motion", "fairlead_tension", "anchor_tension", "fairlead_position"):
            assert np.array_equal(getattr(alone, name), getattr(inside, name)), (cid, name)
        assert rec["outputs"]["line_tension"]["stats"]["max"] == alone.fairlead_tension.max(axis=1).tolist()
        assert rec["outputs"]["line_tension"]["stats"]["std"] == alone.fairlead_tension.std(axis=1).tolist()


def test_rerun_skips_done_cases_and_retries_failed(swept, capsys):
    f, out, _ = swept
    before = _records(out)
    log = (out / "completed.log").read_text().splitlines()
    capsys.readouterr()
    assert main(["sweep", str(f), "--out", str(out), "--workers", "1"]) == 1
    err = capsys.readouterr().err
    assert "4 cases, 2 already done" in err and "1 to run" in err       # the invalid scenario fails at once
    after = _records(out)
    added = (out / "completed.log").read_text().splitlines()[len(log):]
    assert sorted(a.split()[0] for a in added) == sorted(k for k, r in before.items() if r["status"] != "ok")
    for k, r in before.items():
        if r["status"] == "ok":
            assert after[k] == r                          # untouched


def test_zarr_copy_is_identical(swept, tmp_path):
    pytest.importorskip("zarr")
    from cranes.sweep.dataset import write_dataset

    _, out, _ = swept
    ds = xr.open_dataset(out / "sweep.nc").load()
    write_dataset(ds, tmp_path, zarr=True)
    assert xr.open_zarr(tmp_path / "sweep.zarr").load().identical(ds)


def test_report_page(swept):
    _, out, _ = swept
    assert main(["sweep-report", str(out)]) == 0
    page = (out / "report.html").read_text()
    assert page.count("data:image/png;base64,") == 3     # operable + two limits
    assert "Operability table" in page and "tension u" in page and "window [0.8, 1.0]" in page


def _fake_results(t, fairlead, anchor, wires, motion):
    n = len(t)
    return Results(time=t, body_names=("b", "tower"), motion=motion, line_names=("L1", "L2"),
                   fairlead_tension=fairlead, anchor_tension=anchor, fairlead_position=np.zeros((2, n, 3)),
                   wire_names=("w",), wire_tension=wires, shape_time=np.zeros(0),
                   line_shapes=(np.zeros((0, 2, 3)), np.zeros((0, 2, 3))))


def test_limit_arithmetic_on_known_histories():
    t = np.linspace(0.0, 10.0, 1001)
    fair = np.vstack([50 + 10 * np.sin(t), 40 + 0 * t])
    anch = fair - 5.0
    anch[1, 700] = 90.0                                   # an anchor-end peak governs line L2
    wire = np.array([100.0 - 8.0 * t])                    # 100 N falling to 20 N
    motion = np.zeros((2, t.size, 6))
    motion[1, :, 4] = 0.02 * np.sin(2.0 * t)              # pitch rate 0.04 cos(2t): |max| 0.04 rad/s at t = 0
    res = _fake_results(t, fair, anch, wire, motion)
    always = [-math.inf, math.inf]
    limits = ({"name": "T", "kind": "line_tension", "window": always, "bounds": {"L1": 80.0, "L2": 100.0}},
              {"name": "W", "kind": "wire_slack", "window": [0.0, 5.0], "names": ["w"], "min_fraction": 0.5},
              {"name": "Wall", "kind": "wire_slack", "window": always, "names": ["w"], "min_fraction": 0.5},
              {"name": "R", "kind": "body_motion", "window": [1.0, 10.0], "names": ["b", "tower"], "dof": "pitch",
               "measure": "rate", "max_abs": 0.05})
    out = evaluate_limits(res, limits)
    assert out["T"]["governing"] == "L2" and out["T"]["utilisation"] == pytest.approx(0.9) and out["T"]["pass"]
    assert out["W"]["utilisation"] == pytest.approx(40.0 / 50.0) and out["W"]["pass"]       # 60 N at 5 s
    assert out["Wall"]["utilisation"] == pytest.approx(80.0 / 50.0) and not out["Wall"]["pass"]
    # from t = 1 s the largest |0.04 cos 2t| on the grid is at t = pi (0.04), not t = 0
    assert out["R"]["governing"] == "tower" and out["R"]["value"] == pytest.approx(0.04, rel=1e-3)
    assert out["R"]["pass"]


def _non_loopback_ipv4():
    import psutil

    for addrs in psutil.net_if_addrs().values():
        for a in addrs:
            if a.family == socket.AF_INET and not a.address.startswith("127."):
                return a.address
    return None


def _listening(pids) -> set:
    import psutil

    out = set()
    for pid in pids:
        for c in psutil.Process(pid).net_connections(kind="inet"):
            if c.status == psutil.CONN_LISTEN:
                out.add((pid, c.laddr.ip, c.laddr.port))
    return out


def test_local_cluster_listens_on_loopback_only():
    import os

    import psutil
    from distributed import Client

    from cranes.sweep.dask_engine import local_cluster

    ip = _non_loopback_ipv4()
    if ip is None:
        pytest.skip("this machine has no non-loopback IPv4 address to try")
    before = _listening([os.getpid()])
    with local_cluster(1) as cluster, Client(cluster) as client:
        info = client.scheduler_info()
        pids = [os.getpid()] + [c.pid for c in psutil.Process().children(recursive=True)]
        sockets = _listening(pids) - before
        ports = {p for _, _, p in sockets}
        # the scheduler, the worker and its nanny (and their HTTP servers) are among them
        for a in [cluster.scheduler.address] + list(info["workers"]) + [w["nanny"] for w in info["workers"].values()]:
            assert a.startswith("tcp://127.0.0.1:") and int(a.rsplit(":", 1)[1]) in ports, a
        assert len(sockets) >= 3
        for pid, host, port in sockets:
            assert host == "127.0.0.1", (pid, host, port)
            socket.create_connection(("127.0.0.1", port), timeout=2).close()         # reachable here
            with pytest.raises(OSError):                                            # not from the network
                socket.create_connection((ip, port), timeout=2).close()


@pytest.mark.slow
def test_interrupted_sweep_keeps_finished_cases_and_a_rerun_finishes(tmp_path):
    """Each case runs 120 s of the uprighting (about 1 s of wall time on a quiet machine, 5 s on a loaded one):
    with 3 s cases a loaded machine, and with 12 s cases (0.15 s each) a quiet one, finished all 8 before the
    interrupt reached the sweep."""
    import signal
    import subprocess
    import sys
    import time

    f = tmp_path / "i.toml"
    f.write_text('[sweep]\nbase = "uprighting"\n[sweep.set]\n"simulation.t_end" = 120.0\n"simulation.dt" = 0.01\n'
                 '[[parameters]]\nkey = "tower.mass"\nvalues = [6.0, 6.5, 7.0, 7.5, 8.0, 8.5, 9.0, 9.5]\n')
    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "cranes", "sweep", str(f), "--out", str(out), "--workers", "1"]
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    log, deadline = out / "completed.log", time.time() + 120
    while time.time() < deadline and not (log.is_file() and log.read_text().strip()):
        time.sleep(0.05)
    p.send_signal(signal.SIGINT)
    _, err = p.communicate(timeout=120)
    assert p.returncode == 130, err
    first = log.read_text().split()[::2]
    assert 1 <= len(first) < 8 and "run the same command again to finish" in err
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=240)
    assert r.returncode == 0, r.stderr
    ids = log.read_text().split()[::2]
    assert len(ids) == 8 and len(set(ids)) == 8 and ids[:len(first)] == first     # nothing done twice
    assert (xr.open_dataset(out / "sweep.nc")["status"] == "ok").all()
