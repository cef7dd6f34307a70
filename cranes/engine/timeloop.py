"""The time loop: one run of the Exudyn system, as a :class:`Run` of small named pieces.

It never learns the physics of a load: before each step it calls every provider's ``prepare`` with the
step's end time, after each accepted step its ``update``, and when a record is due its ``refresh`` and
``record`` (see :mod:`cranes.engine.load`). The pieces of a run:

- :class:`~cranes.engine.run_settings.RunSettings`: the checked inputs (step count, record interval, spectral radius, checkpoint);
- :class:`StepHooks`: which providers each per-step hook calls (only those that override it);
- :class:`~cranes.engine.records.RecordSchedule` and :class:`~cranes.engine.records.Recorder`: when the
  state is recorded, and the records (they become the ``make_results`` class the model hands in);
- :class:`JacobianRefresh`: when a kept Jacobian has cost enough to ask Exudyn for a fresh one;
- :class:`~cranes.engine.checkpoint.CheckpointWriter` and :class:`~cranes.engine.checkpoint.StopSignals`:
  the checkpoint file on a wall-clock schedule, and SIGINT / SIGTERM turned into a clean stop;
- :class:`Run`: Exudyn's pre- and post-step functions over these, the errors of a failed or interrupted
  run, and :meth:`Run.execute`.
"""
from __future__ import annotations

import sys
import time as _time
from dataclasses import dataclass

import exudyn as exu

from . import _symbolic
from . import sanity
from .assembly import CURRENT, simulation_settings
from .checkpoint import CheckpointWriter, StopSignals, signal_name
from .load import Load
from .records import Recorder, RecordSchedule
from . import resume as _resume
from .run_settings import RECORD_INTERVAL, RunSettings, record_interval_for
from ..errors import CraneInputError, SimulationError, SimulationInterrupted, check_number

__all__ = ["simulate", "resume", "Run", "RunSettings", "StepHooks", "JacobianRefresh", "CHECK_INTERVAL", "JACOBIAN_REFRESH",
           "RECORD_INTERVAL", "record_interval_for"]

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


def _overriding(loads, hook):
    """The providers whose ``hook`` is not the base class's no-op, in order."""
    return tuple(p for p in loads if getattr(type(p), hook) is not getattr(Load, hook))


@dataclass(frozen=True)
class StepHooks:
    """The providers each per-step hook calls, in order: only those that override the hook (a no-op call
    per step and provider adds up), none of the idle ones (:meth:`Load.idle`). A provider with
    ``prepare_after_step`` is prepared for the next step at the end of the accepted one (one Python callback
    per step instead of two; see :mod:`cranes.engine.load`)."""

    preparers: tuple           # prepare(t) in Exudyn's pre-step, with the step's end time
    after_preparers: tuple     # prepare(t + dt) at the end of the accepted step
    updaters: tuple            # update(t) after each accepted step
    refreshers: tuple          # refresh() before a record

    @classmethod
    def of(cls, asm, loads) -> "StepHooks":
        busy = [p for p in loads if not p.idle(asm)]
        prep = _overriding(busy, "prepare")
        return cls(preparers=tuple(p for p in prep if not getattr(p, "prepare_after_step", False)),
                   after_preparers=tuple(p for p in prep if getattr(p, "prepare_after_step", False)),
                   updaters=_overriding(busy, "update"), refreshers=_overriding(busy, "refresh"))


class JacobianRefresh:
    """Counts the Newton iterations a kept Jacobian costs and says when to ask for a fresh one
    (:data:`JACOBIAN_REFRESH`): after each accepted step, the step's iterations beyond the fewest any step has
    needed since the last fresh Jacobian are added up (from the first step alone, a slow first step left every
    later excess negative: issue 23's lift ran 7 iterations per step on a 90-step-old Jacobian); once the sum
    reaches ``limit`` the next step starts with a fresh Jacobian. ``limit`` 0: never."""

    def __init__(self, limit: int):
        self.limit = int(limit)
        self.first = None
        self.excess = 0

    def after_step(self, newton_steps: int) -> bool:
        """Note an accepted step's Newton iterations; True: ask for a fresh Jacobian now."""
        if self.limit <= 0:
            return False
        # the fewest since the fresh Jacobian: a slow first one made the excess negative for good (issue 23)
        self.first = newton_steps if self.first is None else min(self.first, newton_steps)
        self.excess += newton_steps - self.first
        if self.excess >= self.limit:
            self.first, self.excess = None, 0
            return True
        return False


class Run:
    """One run of the assembled system from its initial state (:meth:`execute`).

    Exudyn's generalized-alpha solver steps; this object's :meth:`prestep` and :meth:`poststep` are its
    user functions. ``make_results``: the class the records become (the model hands in
    :class:`cranes.output.Results`; called with the record arrays as keywords).
    """

    def __init__(self, asm, loads, settings: RunSettings, make_results, *, resume=None, previous=None):
        self.asm, self.loads, self.settings = asm, loads, settings
        self.resume, self.previous, self.make_results = resume, previous, make_results
        self.first_step = resume.step if resume is not None else 0
        self.recorder = Recorder(asm, loads, make_results)
        self.schedule = RecordSchedule(settings.dt, settings.end_time, settings.record_interval,
                                       settings.shape_interval, CHECK_INTERVAL)
        self.jacobian = JacobianRefresh(JACOBIAN_REFRESH)
        self.writer = CheckpointWriter(settings.checkpoint, first=min(2.0, settings.checkpoint_interval),
                                       interval=settings.checkpoint_interval)
        self.stop = StopSignals()
        self.hooks = None                       # StepHooks, made at the start (after each provider's start)
        self.last_post = self.first_step * settings.dt      # the last accepted step's time
        self.failure = None                     # (time, exception) of a hook that failed inside a step
        self.interrupted_at = None              # model time of a KeyboardInterrupt inside a step
        self.warned = set()                     # barges whose waterline was reported
        self.wall0 = _time.perf_counter()
        self.next_progress = 0.0
        self.tty = settings.progress and bool(getattr(sys.stderr, "isatty", lambda: False)())
        self._solver = None                     # Exudyn's running solver (its Newton counts)

    # ------------------------------------------------------------------ records, checks, progress

    def collect(self):
        """Results from everything recorded so far (after a resumed run's first part)."""
        now = self.recorder.results(_time.perf_counter() - self.wall0, self.writer.seconds)
        return now if self.previous is None else self.make_results.concatenated(self.previous, now)

    def _checkpoint(self, results=None):
        """Write the checkpoint: the results so far and the state to resume from."""
        self.writer.write(self.collect if results is None else results,
                          extra=lambda: _resume.state_arrays(_resume.capture(
                              self.asm, self.loads, self.settings.dt, self.settings, self.schedule, self.last_post,
                              self.warned)))

    def check(self, t):
        """Warn once per barge whose waterline leaves the hull's side, and the loads' new problems."""
        asm = self.asm
        for barge in asm.scenario.barges:
            if barge.name not in self.warned:
                msgs = asm.waterline_problems(f"at t={t:.4g} s", (barge,))
                if msgs:
                    self.warned.add(barge.name)
                    sanity.warn(msgs)
        for p in self.loads:
            sanity.warn(p.problems(asm, t))

    def record(self, t, last=False):
        """Record (and store shapes) where due; ``last``: the run stops after this step (a signal), so its
        state is recorded whatever the record interval (the results end where the run did)."""
        rec = self.recorder
        due_record, due_shape = self.schedule.due(t, last=last, last_record=rec.t[-1] if rec.t else None)
        if due_record or due_shape:
            for p in self.hooks.refreshers:
                p.refresh(self.asm)
        if due_record:
            rec.record(t)
            if self.schedule.recorded(t):
                self.check(t)
        if due_shape:
            rec.record_shapes(t)
            self.schedule.shaped(t)
        if self.writer.due():
            self._checkpoint()

    def show_progress(self, t):
        s = self.settings
        if s.progress and t >= self.next_progress:
            wall = _time.perf_counter() - self.wall0
            line = f"{self.asm.scenario.name}: t = {t:8.2f} / {s.t_end:.2f} s, wall {wall:7.1f} s"
            sys.stderr.write(f"\r{line}" if self.tty else f"{line}\n")
            sys.stderr.flush()
            self.next_progress = t + max(s.t_end / (100.0 if self.tty else 10.0), s.dt)

    # ------------------------------------------------------------------ Exudyn's user functions

    def prestep(self, mbs_, t):
        # t is the time at the END of the step being solved; time-dependent inputs follow it
        for p in self.hooks.preparers:
            p.prepare(self.asm, t)
        return True

    def _refresh_jacobian(self):
        if self._solver is None:            # exudyn.SolveDynamic stores the running solver before it starts
            self._solver = self.asm.mbs.sys.get("dynamicSolver")
            if self._solver is None:
                return
        if self.jacobian.after_step(self._solver.it.newtonSteps):
            self.asm.mbs.solverSignalJacobianUpdate = True

    def poststep(self, mbs_, t):
        # an accepted step: update every load at the new state (for the next step) and record.
        # Exudyn also calls this for the initial state, and ends with one extra step of the round-off size (t
        # accumulates: 1e-10 s after 38948 steps) whose velocities are garbage and whose Newton iteration (inertia
        # / h^2) can fail a run at its end: skip steps much shorter than dt; end the solve after the last full one.
        asm, dt = self.asm, self.settings.dt
        if t <= self.last_post + 1e-6 * dt:
            return True
        self._refresh_jacobian()
        asm.hold_coordinates()                  # one read of the accepted state for all the hooks below
        try:
            for p in self.hooks.updaters:
                p.update(asm, t)
            self.last_post = t
            self.record(t)                      # a record may solve lines too (MooringCoupling.refresh)
        except KeyboardInterrupt:
            self.interrupted_at = t
            raise
        except Exception as exc:
            self.failure = (t, exc)
            raise
        try:
            for p in self.hooks.after_preparers:    # the next step's inputs, at its end time
                p.prepare(asm, t + dt)
        except Exception as exc:
            self.failure = (t + dt, exc)
            raise
        finally:
            asm.hold_coordinates(False)
        self.show_progress(t + dt)
        if self.stop.received is not None:      # the solver stops after this step (Ctrl-C, SIGTERM): record it
            try:
                self.record(t, last=True)
            except Exception as exc:
                self.failure = (t, exc)
                raise
            return False
        return t < self.settings.end_time - 1e-6 * dt     # False: a success, before the round-off step (above)

    # ------------------------------------------------------------------ the errors of a run

    def failed(self, cause) -> SimulationError:
        """SimulationError naming the failed step's time and cause, with the results so far."""
        t_fail = self.failure[0] if self.failure else self.last_post + self.settings.dt
        partial = self.collect()
        self.writer.write(partial)
        cp = self.settings.checkpoint
        where = f"; results up to t={self.last_post:.6g} s are in {str(cp)!r}" if cp else ""
        return SimulationError(f"time step at t={t_fail:.6g} s failed: {cause}{where}", time=t_fail, results=partial)

    def interrupted(self) -> SimulationInterrupted:
        """SimulationInterrupted naming the time and the checkpoint, after writing it."""
        partial = self.collect()
        if self.stop.received is not None:      # stopped after an accepted step: resumable from here
            self._checkpoint(partial)
        else:
            self.writer.write(partial)
        cp, received = self.settings.checkpoint, self.stop.received
        how = f" by {signal_name(received)}" if received is not None else ""
        where = f"; the results so far are in {str(cp)!r}" if cp else ""
        return SimulationInterrupted(f"interrupted{how} at t={self.last_post:.6g} s{where}", time=self.last_post,
                                     signal=received, checkpoint=cp, results=partial)

    # ------------------------------------------------------------------ the run

    def _solver_settings(self):
        s = self.settings
        ss = simulation_settings()
        ti = ss.timeIntegration
        ti.startTime = self.first_step * s.dt
        ti.numberOfSteps = s.n_steps - self.first_step
        ti.endTime = s.end_time
        ti.generalizedAlpha.spectralRadius = s.spectral_radius
        ti.newton.relativeTolerance = s.newton_tolerance
        ti.newton.useModifiedNewton = True
        # Eigen's sparse LU: the same Newton iterations, ~10-15 % less CPU per step than the dense default on
        # the two-crane system (bench/results_cranes.md, issue 13); round-off-level differences only
        ss.linearSolver.solverType = exu.LinearSolverType.EigenSparse
        # a refreshed Jacobian (JACOBIAN_REFRESH) has the same sparsity: Eigen's analysed pattern is kept
        # (Exudyn analyses it again when the number of nonzeros changes); 86 -> 58 us per factorisation
        ss.linearSolver.reuseAnalyzedPattern = True
        return ss

    def _start(self):
        """Every run starts from the same state: positions, velocities, multipliers and the loads' settings
        at t = 0 (a previous run leaves them at its end time; Exudyn computes the initial accelerations
        before the first pre-step and the t = 0 record reads the current velocities)."""
        asm, dt, r = self.asm, self.settings.dt, self.resume
        sd = asm.mbs.systemData
        t0 = self.first_step * dt
        if r is None:
            sd.SetSystemState(sd.GetSystemState(exu.ConfigurationType.Initial), CURRENT)
        else:                                   # a resumed run: the checkpoint's state (module cranes.engine.resume)
            sd.SetSystemState(list(r.system), CURRENT)
            sd.SetSystemState(list(r.system), exu.ConfigurationType.Initial)
        for p in self.loads:
            p.start(asm)
        if r is not None:
            for p, saved in zip(self.loads, r.loads):
                p.restore_state(asm, saved)
            self.schedule.next_record, self.schedule.next_shape, self.schedule.next_check = r.schedule
            self.warned = set(r.warned)
        asm.static = False
        _symbolic.set_dynamic(asm, True)
        for p in self.loads:
            p.prepare(asm, t0)
        self.hooks = StepHooks.of(asm, self.loads)
        if r is not None:       # Exudyn computes the resumed state's accelerations with the loads as set before
            # the first step: the inputs at t0 (a provider prepared after a step would already be at t0 + dt)
            self.hooks = StepHooks(self.hooks.preparers + self.hooks.after_preparers, (), self.hooks.updaters,
                                   self.hooks.refreshers)
        for p in self.loads:
            p.update(asm, t0)
            p.refresh(asm)
        self.record(t0)
        for p in self.hooks.after_preparers:
            p.prepare(asm, t0 + dt)
        self.show_progress(t0 + dt)

    def execute(self):
        """Integrate to the end time; returns the results (``make_results``). Raises SimulationError or
        SimulationInterrupted (see :meth:`cranes.Model.simulate`)."""
        asm, mbs = self.asm, self.asm.mbs
        ss = self._solver_settings()
        self._start()
        if self.hooks.preparers:
            mbs.SetPreStepUserFunction(self.prestep)
        mbs.SetPostStepUserFunction(self.poststep)
        stop = self.stop
        with stop:     # Ctrl-C / SIGTERM set a flag: the post-step stops the run, the writes complete
            try:
                ok = exu.SolveDynamic(mbs, ss, solverType=exu.DynamicSolverType.GeneralizedAlpha)
            except KeyboardInterrupt:  # not the main thread (no handler), or raised by other code
                self.interrupted_at = self.last_post
            except Exception as exc:   # Exudyn wraps errors raised in user functions in its own
                if self.interrupted_at is None and stop.received is None:
                    cause = self.failure[1] if self.failure else exc
                    raise self.failed(f"{type(cause).__name__}: {cause}") from exc
            finally:
                if self.hooks.preparers:
                    mbs.SetPreStepUserFunction(0)
                mbs.SetPostStepUserFunction(0)
                asm.hold_coordinates(False)         # also where a hook's error ended the run inside a post-step
                asm.static = True
                _symbolic.set_dynamic(asm, False)
            if self.tty:
                sys.stderr.write("\n")
            if self.interrupted_at is not None or stop.received is not None:
                raise self.interrupted() from None
            if not ok:
                raise self.failed("Newton iteration did not converge")
            results = self.collect()
            self._checkpoint(results)
            if stop.received is not None:      # a signal during the last write
                raise self.interrupted() from None
        return results


def simulate(asm, loads, t_end: float, dt: float, *, progress: bool = False, record_interval: float | None = None,
             spectral_radius: float | None = None, checkpoint=None, checkpoint_interval: float = 10.0, make_results):
    """Integrate from the initial state to ``t_end`` with step ``dt`` (see :meth:`cranes.Model.simulate`).

    ``make_results``: the class the records become (:class:`cranes.output.Results`, handed in by the model: the
    engine does not import the output wing above it)."""
    settings = RunSettings.of(asm, loads, t_end, dt, progress=progress, record_interval=record_interval,
                              spectral_radius=spectral_radius, checkpoint=checkpoint,
                              checkpoint_interval=checkpoint_interval)
    return Run(asm, loads, settings, make_results).execute()


def resume(asm, loads, source, *, t_end: float | None = None, progress: bool = False, checkpoint=None,
           checkpoint_interval: float = 10.0, make_results):
    """Go on with the run whose checkpoint file is ``source`` (see :meth:`cranes.Model.resume`); returns the
    whole run's results (the checkpoint's records, then the new ones)."""
    state = _resume.read_state(source)
    _resume.check_state(state, asm.scenario, loads, asm)
    previous = make_results.from_npz(source)
    end = state.t_end if t_end is None else check_number("t_end", t_end, positive=True)
    if not end > state.time + 0.5 * state.dt:
        raise CraneInputError(f"t_end={end!r} s: the checkpointed run is already at t={state.time:.6g} s")
    settings = RunSettings.of(asm, loads, end, state.dt, progress=progress, record_interval=state.record_interval,
                              spectral_radius=state.spectral_radius, checkpoint=checkpoint,
                              checkpoint_interval=checkpoint_interval)
    return Run(asm, loads, settings, make_results, resume=state, previous=previous).execute()
