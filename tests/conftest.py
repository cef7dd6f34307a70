import os

# MoorPy 1.3.0 has bare breakpoint() calls on some error paths (docs/architecture.md, section 4, "Traps met on the way").
os.environ.setdefault("PYTHONBREAKPOINT", "0")
os.environ.setdefault("MPLBACKEND", "Agg")


import pytest  # noqa: E402


@pytest.fixture(scope="session")
def hoisting_run():
    """(scenario, results): 20 s of the uprighting while the 2000-ton crane hoists fastest (schedules
    advanced 175 s), records every 0.1 s, shapes every 1 s; shared by the replay and envelope tests."""
    import warnings
    from dataclasses import replace

    import cranes

    sc = cranes.advance_schedules(cranes.load_scenario_file(cranes.example_path("uprighting")), 175.0)
    sc = replace(sc, solver=replace(sc.solver, shape_interval=1.0))
    m = cranes.build(sc)
    m.equilibrium()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", cranes.CraneWarning)
        res = m.simulate(20.0, 0.02, record_interval=0.1)
    return sc, res


@pytest.fixture(scope="session")
def quick_report(tmp_path_factory):
    """(out folder, completed process) of ``python -m validation report --quick`` run once (about a minute),
    shared by the report's tests in test_validation_cranes.py and test_validation_mooring.py."""
    import subprocess
    import sys

    pytest.importorskip("moorpy")
    cwd = tmp_path_factory.mktemp("quick_report")
    out = cwd / "rep"
    proc = subprocess.run([sys.executable, "-m", "validation", "report", "--quick", "--out", str(out)],
                          capture_output=True, text=True, cwd=cwd, timeout=600)
    return out, proc
