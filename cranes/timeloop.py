"""The time loop: generalized-alpha stepping, recording, checkpoints, progress and stop signals.

It never learns the physics of a load: before each step it calls every provider's ``prepare`` with
the step's end time, after each accepted step its ``update``, and when a record is due its
``refresh`` and ``record`` (see :mod:`cranes.loads`); the records become a :class:`cranes.Results`.
"""
from __future__ import annotations

import math
import sys
import time as _time
import warnings
from collections import defaultdict
from pathlib import Path

import numpy as np
import exudyn as exu

from . import _symbolic, sanity
from .assembly import CURRENT, simulation_settings
from .checkpoint import CheckpointWriter, StopSignals, signal_name
from .kinematics import euler_parameter_rotation
from .errors import (CraneInputError, CraneWarning, SimulationError, SimulationInterrupted, check_number, step_count,
                     step_mismatch)
from .loads import Load
from .results import Results

__all__ = ["simulate", "CHECK_INTERVAL"]

CHECK_INTERVAL = 0.1
"""Model seconds between the sanity checks of a run (waterline, the loads' ``problems``), made at the
records: at every record when records are this far apart or more (the default), else at the first
record after each interval (a record every step would otherwise pay ~50 us per step for them)."""


JACOBIAN_REFRESH = 10
"""Newton iterations a stale Jacobian may cost before the time loop asks Exudyn for a fresh one.

Exudyn's modified Newton keeps the Jacobian (and its factorisation) of the run's first step until a
step fails to contract. Its Euler-parameter bodies make that Jacobian depend on their orientation
(the rotational mass matrix 4 G^T J G and the joints' constraint Jacobians turn with the bodies), so
as the barges roll and pitch each Newton iteration contracts the residual less: the spectral radius of
J^-1 (J' - J) measured on the uprighting in the example sea is 1.2e-3 one step after a Jacobian,
1.1e-2 after ten and 3.3e-2 after fifty (calm water: 1.1e-5, 1.1e-4, 5.7e-4; of the 1.1e-2 the joints'
blocks alone give 6.9e-3, the barges' Euler-parameter blocks 4.1e-3 and 2.0e-3, the mooring lines'
tangents in the translations 8e-9: refreshing where the coupling relinearises a line does no better
than as often at a fixed interval), and a step then needs
5.6 iterations instead of 2.4 (calm: 3.0 instead of 1.0). After each accepted step the loop adds
the step's iterations beyond those of the first step after the last update; when the sum reaches
this number the next step starts with a fresh Jacobian (``mbs.solverSignalJacobianUpdate``). A
Jacobian with its sparse factorisation (the analysed pattern reused) costs about 140 us, seven or eight
residual evaluations of about 18 us (Exudyn's timers, the uprighting); the cost of a refresh every R
iterations is least near R = 140 / 18. Measured on the uprighting, 30 s: iterations per step calm
2.96 -> 1.91, sea 5.60 -> 3.81 with 0.09 and 0.11 Jacobians per step; CPU time a few per cent less
(paired medians 0.96-0.99, within the noise of a shared machine; bench/bench_waves.py). The converged
steps meet the same Newton tolerance either way. 0: never (Exudyn's own rule alone)."""


class _Recorder:
    """The records of a run: body poses and the providers' channels, turned into Results."""

    def __init__(self, asm, loads):
        self.asm, self.loads = asm, loads
        self.t, self.q = [], []
        self.values = defaultdict(list)
        self.shape_t, self.shapes = [], defaultdict(list)
        self.names, self.tails = {}, {}
        for prov in loads:
            self.names.update(prov.names())
            self.tails.update(prov.channel_shapes())

    def record(self, t):
        self.t.append(t)
        # the raw coordinates (GetODE2Coordinates returns a new array); poses are made in bulk at the end
        self.q.append(self.asm.coordinates())
        for prov in self.loads:
            for key, value in prov.record(self.asm).items():
                self.values[key].append(value)

    def record_shapes(self, t):
        self.shape_t.append(t)
        for prov in self.loads:
            for key, value in prov.shapes(self.asm).items():
                self.shapes[key].append(value)

    def results(self, wall_seconds, checkpoint_seconds):
        asm, n = self.asm, len(self.t)
        if n:
            q = asm.q_ref + np.array(self.q)[:, asm.q_index]        # as Assembly.raw_poses, all records at once
            motion = np.transpose(asm.motions_from(q[..., :3], euler_parameter_rotation(q[..., 3:])), (1, 0, 2))
        else:
            motion = np.zeros((len(asm.bodies), 0, 6))
        channels = {key: np.moveaxis(np.array(self.values[key]).reshape(n, *tail), 0, 1)
                    for key, tail in self.tails.items()}
        shapes = {}
        for key, hist in self.shapes.items():
            last = hist[-1]
            shapes[key] = tuple(np.array([entry[i] for entry in hist]).reshape(-1, *last[i].shape)
                                for i in range(len(last)))
        totals = {}
        for prov in self.loads:
            totals.update(prov.summary())
        return Results(time=np.array(self.t), body_names=asm.body_names, motion=motion, **self.names, **channels,
                       shape_time=np.array(self.shape_t), **shapes, wall_seconds=wall_seconds,
                       checkpoint_seconds=checkpoint_seconds, **totals)


def _overriding(loads, hook):
    """The providers whose ``hook`` is not the base class's no-op, in order."""
    return [p for p in loads if getattr(type(p), hook) is not getattr(Load, hook)]


RECORD_INTERVAL = 0.1
"""s: the automatic record interval's upper bound (:func:`record_interval_for`)."""


def record_interval_for(dt: float, periods: dict) -> float:
    """The automatic record interval (a scenario's ``record_interval`` left at None / "auto"):
    :data:`RECORD_INTERVAL` or a tenth of the shortest natural period in ``periods`` (label -> s) if
    that is shorter, rounded down to a whole number of steps ``dt`` (at least one step)."""
    finite = [v for v in periods.values() if math.isfinite(v) and v > 0]
    target = min([RECORD_INTERVAL] + [0.1 * v for v in finite])
    return max(1, math.floor(target / dt + 1e-9)) * dt


def simulate(asm, loads, t_end: float, dt: float, *, progress: bool = False, record_interval: float | None = None,
             spectral_radius: float | None = None, checkpoint=None, checkpoint_interval: float = 10.0) -> Results:
    """Integrate from the initial state to ``t_end`` with step ``dt`` (see :meth:`cranes.Model.simulate`)."""
    t_end = check_number("t_end", t_end, positive=True)
    dt = check_number("dt", dt, positive=True)
    if dt > t_end:
        raise CraneInputError(f"dt={dt!r} exceeds t_end={t_end!r}")
    n_steps, exact = step_count(t_end, dt)
    periods = {}
    for p in loads:
        periods.update(p.periods(asm))
    sanity.warn(sanity.time_step_problems(dt, periods), stacklevel=4)
    if not exact:
        warnings.warn(f"{step_mismatch(t_end, dt)}; the run ends at {n_steps * dt:.10g} s", CraneWarning,
                      stacklevel=3)
    scenario = asm.scenario
    cfg = scenario.solver
    rec = cfg.record_interval if record_interval is None else check_number("record_interval", record_interval,
                                                                           nonnegative=True)
    if rec is None:
        rec = record_interval_for(dt, periods)
    rho = cfg.spectral_radius if spectral_radius is None else check_number("spectral_radius", spectral_radius)
    if not 0.0 <= rho <= 1.0:
        raise CraneInputError(f"spectral_radius must be in [0, 1], got {spectral_radius!r}")
    checkpoint_interval = check_number("checkpoint_interval", checkpoint_interval, positive=True)
    if checkpoint is not None:
        checkpoint = Path(checkpoint)
        if not checkpoint.parent.is_dir():
            raise CraneInputError(f"checkpoint={str(checkpoint)!r}: folder does not exist")
    mbs = asm.mbs
    # every run starts from the same state: positions, velocities, multipliers and the loads' settings
    # at t = 0 (a previous run leaves them at its end time; Exudyn computes the initial accelerations
    # before the first pre-step and the t = 0 record reads the current velocities)
    sd = mbs.systemData
    sd.SetSystemState(sd.GetSystemState(exu.ConfigurationType.Initial), CURRENT)
    for p in loads:
        p.start(asm)
    asm.static = False
    _symbolic.set_dynamic(asm, True)
    for p in loads:
        p.prepare(asm, 0.0)
    recorder = _Recorder(asm, loads)
    # the hot path calls only the hooks a provider overrides (a no-op call per step and provider adds up);
    # a provider with ``prepare_after_step`` is prepared for the next step at the end of the accepted one
    # (one Python callback per step instead of two; see cranes.loads)
    busy = [p for p in loads if not p.idle(asm)]            # idle providers: no per-step calls (Load.idle)
    preparers = [p for p in _overriding(busy, "prepare") if not getattr(p, "prepare_after_step", False)]
    after_preparers = [p for p in _overriding(busy, "prepare") if getattr(p, "prepare_after_step", False)]
    updaters = _overriding(busy, "update")
    refreshers = _overriding(busy, "refresh")
    state = dict(next_record=0.0, next_shape=0.0, next_check=0.0, next_progress=0.0, last_post=0.0, wall0=_time.perf_counter(),
                 failure=None, interrupted=None, warned=set())
    jacobian = dict(solver=None, first=None, excess=0)      # the stale Jacobian's cost so far (JACOBIAN_REFRESH)
    writer = CheckpointWriter(checkpoint, first=min(2.0, checkpoint_interval), interval=checkpoint_interval)
    stop = StopSignals()
    tty = progress and bool(getattr(sys.stderr, "isatty", lambda: False)())

    def collect():
        """Results from everything recorded so far."""
        return recorder.results(_time.perf_counter() - state["wall0"], writer.seconds)

    def check(t):
        """Warn once per barge whose waterline leaves the hull's side, and the loads' new problems."""
        for barge in scenario.barges:
            if barge.name not in state["warned"]:
                msgs = asm.waterline_problems(f"at t={t:.4g} s", (barge,))
                if msgs:
                    state["warned"].add(barge.name)
                    sanity.warn(msgs)
        for p in loads:
            sanity.warn(p.problems(asm, t))

    def record(t, last=False):
        """Record (and store shapes) where due; ``last``: the run stops after this step (a signal), so its
        state is recorded whatever the record interval (the results end where the run did)."""
        due_record = (t + 0.5 * dt >= state["next_record"] or t >= ti.endTime - 0.5 * dt
                      or (last and not (recorder.t and recorder.t[-1] >= t - 0.5 * dt)))
        due_shape = t + 0.5 * dt >= state["next_shape"] or t >= ti.endTime - 0.5 * dt
        if due_record or due_shape:
            for p in refreshers:
                p.refresh(asm)
        if due_record:
            recorder.record(t)
            if t + 0.5 * dt >= state["next_check"]:
                check(t)
                state["next_check"] = t + CHECK_INTERVAL
            state["next_record"] = (math.floor((t + 0.5 * dt) / rec) + 1) * rec if rec > 0 else t
        if due_shape:
            recorder.record_shapes(t)
            state["next_shape"] = (math.floor((t + 0.5 * dt) / cfg.shape_interval) + 1) * cfg.shape_interval
        if writer.due():
            writer.write(collect)

    def show_progress(t):
        if progress and t >= state["next_progress"]:
            wall = _time.perf_counter() - state["wall0"]
            line = f"{scenario.name}: t = {t:8.2f} / {t_end:.2f} s, wall {wall:7.1f} s"
            sys.stderr.write(f"\r{line}" if tty else f"{line}\n")
            sys.stderr.flush()
            state["next_progress"] = t + max(t_end / (100.0 if tty else 10.0), dt)

    def prestep(mbs_, t):
        # t is the time at the END of the step being solved; time-dependent inputs follow it
        for p in preparers:
            p.prepare(asm, t)
        return True

    def refresh_jacobian():
        """Count the iterations the kept Jacobian cost this step; ask for a fresh one once they add up to
        JACOBIAN_REFRESH beyond those of the first step after the last update."""
        solver = jacobian["solver"]
        if solver is None:                  # exudyn.SolveDynamic stores the running solver before it starts
            solver = jacobian["solver"] = mbs.sys.get("dynamicSolver")
            if solver is None:
                return
        n = solver.it.newtonSteps
        if jacobian["first"] is None:
            jacobian["first"] = n
        jacobian["excess"] += n - jacobian["first"]
        if jacobian["excess"] >= JACOBIAN_REFRESH:
            mbs.solverSignalJacobianUpdate = True
            jacobian["first"], jacobian["excess"] = None, 0

    def poststep(mbs_, t):
        # an accepted step: update every load at the new state (for the next step) and record.
        # Exudyn also calls this for the initial state, and it ends with one extra step of the
        # round-off size (t accumulates: 4e-13 s after 60000 steps) whose velocities are garbage
        # (a wire damper force of +40 N was seen): skip steps much shorter than dt.
        if t <= state["last_post"] + 1e-6 * dt:
            return True
        if JACOBIAN_REFRESH > 0:
            refresh_jacobian()
        asm.hold_coordinates()                  # one read of the accepted state for all the hooks below
        try:
            for p in updaters:
                p.update(asm, t)
            state["last_post"] = t
            record(t)                           # a record may solve lines too (MooringCoupling.refresh)
        except KeyboardInterrupt:
            state["interrupted"] = t
            raise
        except Exception as exc:
            state["failure"] = (t, exc)
            raise
        try:
            for p in after_preparers:           # the next step's inputs, at its end time
                p.prepare(asm, t + dt)
        except Exception as exc:
            state["failure"] = (t + dt, exc)
            raise
        finally:
            asm.hold_coordinates(False)
        show_progress(t + dt)
        if stop.received is not None:           # the solver stops after this step (Ctrl-C, SIGTERM): record it
            try:
                record(t, last=True)
            except Exception as exc:
                state["failure"] = (t, exc)
                raise
            return False
        return True

    ss = simulation_settings()
    ti = ss.timeIntegration
    ti.numberOfSteps = n_steps
    ti.endTime = n_steps * dt
    ti.generalizedAlpha.spectralRadius = rho
    ti.newton.relativeTolerance = cfg.newton_tolerance
    ti.newton.useModifiedNewton = True
    # Eigen's sparse LU: the same Newton iterations, ~10-15 % less CPU per step than the dense default on
    # the two-crane system (bench/results_cranes.md, issue 13); round-off-level differences only
    ss.linearSolver.solverType = exu.LinearSolverType.EigenSparse
    # a refreshed Jacobian (JACOBIAN_REFRESH) has the same sparsity: Eigen's analysed pattern is kept
    # (Exudyn analyses it again when the number of nonzeros changes); 86 -> 58 us per factorisation
    ss.linearSolver.reuseAnalyzedPattern = True
    for p in loads:
        p.update(asm, 0.0)
        p.refresh(asm)
    record(0.0)
    for p in after_preparers:
        p.prepare(asm, dt)
    show_progress(dt)
    if preparers:
        mbs.SetPreStepUserFunction(prestep)
    mbs.SetPostStepUserFunction(poststep)

    def failed(cause):
        """SimulationError naming the failed step's time and cause, with the results so far."""
        t_fail = state["failure"][0] if state["failure"] else state["last_post"] + dt
        partial = collect()
        writer.write(partial)
        where = f"; results up to t={state['last_post']:.6g} s are in {str(checkpoint)!r}" if checkpoint else ""
        return SimulationError(f"time step at t={t_fail:.6g} s failed: {cause}{where}", time=t_fail, results=partial)

    def interrupted():
        """SimulationInterrupted naming the time and the checkpoint, after writing it."""
        partial = collect()
        writer.write(partial)
        how = f" by {signal_name(stop.received)}" if stop.received is not None else ""
        where = f"; the results so far are in {str(checkpoint)!r}" if checkpoint else ""
        return SimulationInterrupted(f"interrupted{how} at t={state['last_post']:.6g} s{where}",
                                     time=state["last_post"], signal=stop.received, checkpoint=checkpoint,
                                     results=partial)

    with stop:     # Ctrl-C / SIGTERM set a flag: the post-step stops the run, the writes complete
        try:
            ok = exu.SolveDynamic(mbs, ss, solverType=exu.DynamicSolverType.GeneralizedAlpha)
        except KeyboardInterrupt:  # not the main thread (no handler), or raised by other code
            state["interrupted"] = state["last_post"]
        except Exception as exc:   # Exudyn wraps errors raised in user functions in its own
            if state["interrupted"] is None and stop.received is None:
                cause = state["failure"][1] if state["failure"] else exc
                raise failed(f"{type(cause).__name__}: {cause}") from exc
        finally:
            if preparers:
                mbs.SetPreStepUserFunction(0)
            mbs.SetPostStepUserFunction(0)
            asm.hold_coordinates(False)         # also where a hook's error ended the run inside a post-step
            asm.static = True
            _symbolic.set_dynamic(asm, False)
        if tty:
            sys.stderr.write("\n")
        if state["interrupted"] is not None or stop.received is not None:
            raise interrupted() from None
        if not ok:
            raise failed("Newton iteration did not converge")
        results = collect()
        writer.write(results)
        if stop.received is not None:      # a signal during the last write
            raise interrupted() from None
    return results
