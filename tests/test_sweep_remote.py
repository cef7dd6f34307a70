"""cranesim sweep --scheduler on a cluster started by hand: a real ``dask scheduler`` and two
``dask worker`` processes on localhost (subprocesses, no mocks). One worker is killed (SIGKILL)
while it runs a case; every case must still complete exactly once and the dataset be complete.
With openssl on the machine, the same through mutual TLS (a scheduler that refuses plain TCP).

About 12 s (the processes' start-up: each imports dask, then cranes and Exudyn).
"""
import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

pytest.importorskip("distributed")
xr = pytest.importorskip("xarray")

import numpy as np                                      # noqa: E402

DASK = Path(sys.executable).with_name("dask")
SWEEP = """
[sweep]
name = "remote"
base = "uprighting"
[sweep.set]
"simulation.t_end" = 2.0
"simulation.dt" = 0.01
[[parameters]]
key = "tower.mass"
values = [6.0, 8.0, 10.0]
[[parameters]]
key = "seabed.friction"
values = [0.0, 0.3]
[outputs]
lines = ["max", "mean"]
wires = ["max", "min"]
[[limits]]
name = "wire"
kind = "wire_slack"
wires = "wire_2000"
"""


def _spawn(args, log: Path, env=None):
    return subprocess.Popen([str(a) for a in args], stdout=open(log, "wb"), stderr=subprocess.STDOUT,
                            env=env, start_new_session=True)


def _stop(procs):
    for p in procs:
        if p.poll() is None:
            p.send_signal(signal.SIGTERM)
    for p in procs:
        try:
            p.wait(timeout=10)
        except subprocess.TimeoutExpired:
            p.kill()
            p.wait()


def _cluster(tmp_path, tls_args=()):
    sched_file = tmp_path / "scheduler.json"
    protocol = "tls" if tls_args else "tcp"
    sched = _spawn([DASK, "scheduler", "--host", "127.0.0.1", "--port", "0", "--protocol", protocol,
                    "--no-dashboard", "--scheduler-file", sched_file, *tls_args], tmp_path / "scheduler.log")
    procs = [sched]
    deadline = time.time() + 60
    while not sched_file.is_file() and time.time() < deadline:
        time.sleep(0.1)
    assert sched_file.is_file(), (tmp_path / "scheduler.log").read_text()
    for name in ("wA", "wB"):
        procs.append(_spawn([DASK, "worker", "--scheduler-file", sched_file, "--nthreads", "1", "--no-nanny",
                             "--no-dashboard", "--host", "127.0.0.1", "--name", name, "--protocol", protocol,
                             *tls_args], tmp_path / f"{name}.log"))
    return json.loads(sched_file.read_text())["address"], procs


def _wait_workers(client, n, timeout=90):
    client.wait_for_workers(n, timeout=timeout)


@pytest.mark.skipif(not DASK.is_file(), reason="no dask command next to this Python")
def test_remote_cluster_survives_a_killed_worker(tmp_path):
    from distributed import Client

    address, procs = _cluster(tmp_path)
    try:
        f = tmp_path / "remote.toml"
        f.write_text(SWEEP)
        out = tmp_path / "out"
        sweep = _spawn([sys.executable, "-m", "cranes", "sweep", f, "--out", out, "--scheduler", address],
                       tmp_path / "sweep.log")             # starts while the workers start
        procs.append(sweep)
        with Client(address, timeout="30s") as client:
            _wait_workers(client, 2)
            pid_of = client.run(os.getpid)                 # {worker address: its process id}
            assert len(pid_of) == 2 and set(pid_of.values()) == {p.pid for p in procs[1:3]}
            log = out / "completed.log"
            killed, deadline = None, time.time() + 120
            while killed is None and time.time() < deadline and sweep.poll() is None:
                done = log.read_text().splitlines() if log.is_file() else []
                busy = {a: ks for a, ks in client.processing().items() if ks}
                if len(done) >= 1 and busy:              # a case finished, and one is in flight on some worker
                    victim = sorted(busy)[0]
                    os.kill(pid_of[victim], signal.SIGKILL)
                    killed = (victim, pid_of[victim], len(done))
                time.sleep(0.05)
            assert killed is not None, (tmp_path / "sweep.log").read_text()
            assert killed[2] < 6                           # mid-sweep
            assert sweep.wait(timeout=180) == 0, (tmp_path / "sweep.log").read_text()
        lines = log.read_text().splitlines()
        ids = [ln.split()[0] for ln in lines]
        assert len(ids) == 6 and len(set(ids)) == 6        # every case exactly once
        recs = [json.loads((out / "cases" / f"{i}.json").read_text()) for i in ids]
        assert all(r["status"] == "ok" for r in recs), [r.get("error") for r in recs]
        pids = {r["pid"] for r in recs}
        survivor = next(p for a, p in pid_of.items() if a != killed[0])
        assert pids <= set(pid_of.values()) and survivor in pids
        # what was left when the victim died ran on the survivor (give or take a record in transit)
        assert recs[-1]["pid"] == survivor and sum(r["pid"] == killed[1] for r in recs) <= killed[2] + 1
        ds = xr.open_dataset(out / "sweep.nc").load()
        assert ds["status"].shape == (3, 2) and (ds["status"] == "ok").all()
        assert np.isfinite(ds["line_tension_max"].values).all() and np.isfinite(ds["wire_tension_min"].values).all()
        np.testing.assert_array_equal(ds["tower_mass"].values, [6.0, 8.0, 10.0])
        # a heavier tower loads the tower wire more: a physical check that cases were not mixed up
        assert (np.diff(ds["wire_tension_max"].sel(wire="wire_2000").values, axis=0) > 0).all()
    finally:
        _stop(procs)


def _certificates(d: Path):
    """A CA and one certificate (for 127.0.0.1) signed by it, made with openssl."""
    def run(*args):
        subprocess.run(["openssl", *args], check=True, capture_output=True, cwd=d)

    run("req", "-x509", "-newkey", "rsa:2048", "-nodes", "-keyout", "ca.key", "-out", "ca.pem", "-days", "2",
        "-subj", "/CN=sweep-test-ca")
    (d / "ext.cnf").write_text("subjectAltName=IP:127.0.0.1,DNS:localhost\n")
    run("req", "-newkey", "rsa:2048", "-nodes", "-keyout", "node.key", "-out", "node.csr", "-subj", "/CN=localhost")
    run("x509", "-req", "-in", "node.csr", "-CA", "ca.pem", "-CAkey", "ca.key", "-CAcreateserial", "-out",
        "node.pem", "-days", "2", "-extfile", "ext.cnf")
    return d / "ca.pem", d / "node.pem", d / "node.key"


@pytest.mark.slow
@pytest.mark.skipif(shutil.which("openssl") is None or not DASK.is_file(), reason="needs openssl and dask")
def test_remote_cluster_over_tls(tmp_path):
    """Mutual TLS: the sweep runs with the certificates named in the sweep file's [security]; the
    same scheduler refuses a client without them."""
    from distributed import Client

    ca, cert, key = _certificates(tmp_path)
    tls = ["--tls-ca-file", ca, "--tls-cert", cert, "--tls-key", key]
    address, procs = _cluster(tmp_path, tls)
    try:
        assert address.startswith("tls://127.0.0.1:")
        f = tmp_path / "tls.toml"
        f.write_text(SWEEP.replace("values = [6.0, 8.0, 10.0]", "values = [8.0]")
                     + f'\n[security]\ntls_ca_file = "{ca.name}"\ntls_cert = "{cert.name}"\ntls_key = "{key.name}"\n')
        out = tmp_path / "out"
        r = subprocess.run([sys.executable, "-m", "cranes", "sweep", str(f), "--out", str(out), "--scheduler",
                            address], capture_output=True, text=True, timeout=240)
        assert r.returncode == 0, r.stderr
        ds = xr.open_dataset(out / "sweep.nc").load()
        assert (ds["status"] == "ok").all() and ds["status"].size == 2
        with pytest.raises(Exception):                  # no certificate: no connection
            Client(address.replace("tls://", "tcp://"), timeout="3s")
    finally:
        _stop(procs)
