"""The time loop's named pieces (issue 22, item 5), each on its own: when records fall due, when a kept
Jacobian is refreshed, which providers each per-step hook calls, and the checked run inputs. The run as a
whole is covered by the model tests (test_model_structure's spy load sees every hook at its moment)."""
import math

import pytest

import cranes
from cranes.engine.load import Load
from cranes.engine.records import RecordSchedule
from cranes.engine.run_settings import RunSettings
from cranes.engine.timeloop import JacobianRefresh, StepHooks


def _walk(schedule, dt, n, last_at=None):
    """The step times at which a record / a shape is due over n steps (noting each as the loop does)."""
    records, shapes = [], []
    last = None
    for k in range(1, n + 1):
        t = k * dt
        rec, shp = schedule.due(t, last=(k == last_at), last_record=last)
        if rec:
            records.append(round(t, 9))
            last = t
            schedule.recorded(t)
        if shp:
            shapes.append(round(t, 9))
            schedule.shaped(t)
    return records, shapes


def test_records_fall_on_the_interval_and_at_the_end():
    s = RecordSchedule(0.01, 1.0, 0.25, 0.5, 0.1)
    assert s.due(0.0) == (True, True)
    s.recorded(0.0)
    s.shaped(0.0)
    records, shapes = _walk(s, 0.01, 100)
    assert records == [0.25, 0.5, 0.75, 1.0]
    assert shapes == [0.5, 1.0]


def test_a_run_that_ends_off_the_interval_records_its_last_step():
    s = RecordSchedule(0.01, 0.37, 0.1, 10.0, 0.1)
    s.recorded(0.0)
    s.shaped(0.0)
    records, shapes = _walk(s, 0.01, 37)
    assert records == [0.1, 0.2, 0.3, 0.37] and shapes == [0.37]


def test_a_signal_records_the_step_it_stops_at_once():
    s = RecordSchedule(0.01, 10.0, 0.1, 10.0, 0.1)
    s.recorded(0.0)
    records, _ = _walk(s, 0.01, 23, last_at=23)
    assert records == [0.1, 0.2, 0.23]
    # a stop on a step that was just recorded is not recorded twice
    assert s.due(0.23, last=True, last_record=0.23) == (False, False)


def test_record_interval_zero_records_every_step():
    s = RecordSchedule(0.01, 0.05, 0.0, 1.0, 0.1)
    s.recorded(0.0)
    records, _ = _walk(s, 0.01, 5)
    assert records == [0.01, 0.02, 0.03, 0.04, 0.05]


def test_checks_come_with_records_at_most_once_per_check_interval():
    s = RecordSchedule(0.01, 1.0, 0.02, 1.0, 0.1)
    checks = [round(t, 9) for t in (k * 0.02 for k in range(0, 51)) if s.recorded(t)]
    assert checks == [0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0]


def test_jacobian_refresh_counts_the_iterations_beyond_the_first_step():
    j = JacobianRefresh(10)
    # the first step after a fresh Jacobian needs 2; then 3, 4, 5, 6: excess 1 + 2 + 3 + 4 = 10
    assert [j.after_step(n) for n in (2, 3, 4, 5)] == [False, False, False, False]
    assert j.after_step(6) is True
    # counting starts again from the next step
    assert (j.first, j.excess) == (None, 0)
    assert [j.after_step(n) for n in (1, 1, 1)] == [False, False, False]
    assert not any(JacobianRefresh(0).after_step(n) for n in (1, 50, 500))


def test_jacobian_refresh_counts_from_the_fewest_iterations_not_a_slow_first_step():
    """A first step that needed many iterations (a lift-off) does not switch the count off: the excess is counted from
    the fewest iterations seen since the fresh Jacobian (counted from the first step, 10, the excess of the steps
    below went negative and never reached the limit: issue 23's lift)."""
    j = JacobianRefresh(10)
    assert [j.after_step(n) for n in (10, 2, 3, 4, 5)] == [False] * 5      # excess 0, 0, 1, 3, 6 from 2
    assert j.after_step(6) is True                                          # 6 + 4 = 10
    assert (j.first, j.excess) == (None, 0)


class _Prep(Load):
    def prepare(self, asm, t):
        pass


class _After(_Prep):
    prepare_after_step = True


class _Update(Load):
    def update(self, asm, t):
        pass

    def refresh(self, asm):
        pass


class _Idle(_Update):
    def idle(self, asm):
        return True


def test_step_hooks_call_only_the_providers_that_override_them_and_are_not_idle():
    a, b, c, d, e = _Prep(), _After(), _Update(), _Idle(), Load()
    hooks = StepHooks.of(None, [a, b, c, d, e])
    assert hooks.preparers == (a,) and hooks.after_preparers == (b,)
    assert hooks.updaters == (c,) and hooks.refreshers == (c,)


def test_run_settings_check_their_inputs():
    model = cranes.build(cranes.load_scenario("moored_2000"))
    asm, loads = model._asm, model._loads
    s = RunSettings.of(asm, loads, 1.0, 0.01, record_interval=0.05)
    assert (s.n_steps, s.record_interval, s.end_time) == (100, 0.05, pytest.approx(1.0))
    with pytest.raises(cranes.CraneInputError, match="dt=2.0 exceeds t_end=1.0"):
        RunSettings.of(asm, loads, 1.0, 2.0)
    with pytest.raises(cranes.CraneInputError, match=r"spectral_radius must be in \[0, 1\], got 1.5"):
        RunSettings.of(asm, loads, 1.0, 0.01, spectral_radius=1.5)
    with pytest.raises(cranes.CraneInputError, match="folder does not exist"):
        RunSettings.of(asm, loads, 1.0, 0.01, checkpoint="/no/such/folder/run.npz")
    with pytest.warns(cranes.CraneWarning, match="the run ends at 0.99"):
        assert math.isclose(RunSettings.of(asm, loads, 0.994, 0.01).end_time, 0.99)
