"""The sea's per-step work: the wave excitation load's compiled step (phasor recurrence, excitation and
Newman drift in one call) against the same forces from exact exponentials; the time loop's idle providers
(cranes.loads.Load.idle): a provider with nothing to do in a model gets no per-step calls; the Newman
drift merged into the wave excitation load adds no loads of its own (every Exudyn load is evaluated in
every Newton iteration).
"""
from __future__ import annotations

import warnings
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

import cranes
from cranes.loads import Load

SCEN = Path(__file__).resolve().parents[1] / "validation" / "data" / "scenarios"
DT = 0.01


class _Idle(Load):
    """A provider with nothing to do: its per-step hooks must not be called (the run's start, t = 0, calls
    every provider's prepare and update once)."""

    def idle(self, asm):
        return True

    def prepare(self, asm, t):
        if not asm.static and t > 0.0:
            raise AssertionError("prepare of an idle provider was called in a run")

    def update(self, asm, t=0.0):
        if not asm.static and t > 0.0:
            raise AssertionError("update of an idle provider was called in a run")


def test_idle_providers_get_no_per_step_calls_and_merged_drift_adds_no_items():
    sc = cranes.load_scenario_file(SCEN / "uprighting_waves.toml")
    calm = cranes.load_scenario_file(SCEN / "uprighting.toml")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        m = cranes.Model(cranes.advance_schedules(sc, 175.0), extra_loads=[_Idle()])
        m.equilibrium()
        m.simulate(0.05, DT)
        mc = cranes.build(calm)
    # the Newman drift goes through the wave excitation load's force and torque on each barge: the sea adds
    # those four loads and no more
    n_sea, n_calm = m._asm.mbs.systemData.NumberOfLoads(), mc._asm.mbs.systemData.NumberOfLoads()
    drift = next(p for p in m._loads if type(p).__name__ == "DriftLoad")
    assert drift.merged and drift.idle(m._asm)
    assert n_sea - n_calm == 2 * len(sc.barges)


def test_drift_given_an_excitation_that_is_not_in_the_model_is_refused():
    from cranes.drift_load import DriftLoad
    from cranes.wave_load import WaveExcitationLoad

    sc = cranes.load_scenario_file(SCEN / "uprighting_waves.toml")
    stray = WaveExcitationLoad.for_scenario(sc)
    with pytest.raises(cranes.CraneInputError, match="not among the model's loads"):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            cranes.Model(replace_drift_none(sc), extra_loads=[DriftLoad("newman", excitation=stray)])


def replace_drift_none(sc):
    """``sc`` with its own drift off (the test adds its drift load by hand)."""
    return replace(sc, waves=replace(sc.waves, drift="none"))


def test_compiled_sea_step_equals_the_exact_forces():
    """1200 steps of 0.01 s (past the phasor's resync at 1000 and through the 5 s ramp): the force and torque
    that WaveExcitationLoad.prepare hands Exudyn against r Re(C e^{-i w t}) with numpy's exponential plus
    cranes.drift_load.newman_force, per barge (global axes, about O)."""
    from cranes.drift_load import newman_force
    from cranes.waves import ramp

    sc = cranes.load_scenario_file(SCEN / "uprighting_waves.toml")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        m = cranes.build(sc)
    asm = m._asm
    wave = next(p for p in m._loads if type(p).__name__ == "WaveExcitationLoad")
    drift = next(p for p in m._loads if type(p).__name__ == "DriftLoad")
    c = wave.comp
    asm.static = False
    try:
        worst = 0.0
        for k in range(1, 1201):
            t = 0.01 * k
            wave.prepare(asm, t)
            r = ramp(t, c.ramp)
            e = np.exp(-1j * c.omega * t)
            for bi, item in enumerate(wave.items):
                want = r * (item["C"] @ e).real
                for it in drift.items:
                    if it["barge"] == item["barge"]:
                        want[[0, 1, 5]] += r * r * newman_force(c.amplitude, it["p"], c.omega, it["T"], t)
                got = np.concatenate([asm.mbs.GetLoadParameter(item["force"], "loadVector"),
                                      asm.mbs.GetLoadParameter(item["torque"], "loadVector")])
                scale = np.abs(want).max()
                if t > 1.0:
                    worst = max(worst, float(np.abs(got - want).max() / scale))
        assert worst < 1e-10, worst
    finally:
        asm.static = True
