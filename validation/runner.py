"""Run registered studies and collect what the index page needs (no printing here).

Every warning a study raises while it runs and reports is recorded (``warnings.catch_warnings``),
not printed: the index page lists them in the study's section and the runner adds them to the
study's JSON under ``"warnings"``. A study names the ones it expects, with the reason, in
``EXPECTED_WARNINGS`` (the static examples' deliberately soft lines); any other is marked
unexpected for the reader to judge.
"""
from __future__ import annotations

import json
import re
import time
import traceback
import warnings
from dataclasses import dataclass
from pathlib import Path

from .common import Status, Table, jsonable, prepare_out_dir
from .registry import Study


@dataclass(frozen=True)
class RecordedWarning:
    """A warning raised during a study: its class, text, where it was raised, how many times, and
    why it was expected (``""``: not expected, see the study's ``EXPECTED_WARNINGS``)."""

    category: str
    message: str
    source: str
    count: int
    expected: str = ""


_HIDDEN_BY_DEFAULT = (DeprecationWarning, PendingDeprecationWarning, ImportWarning, ResourceWarning)
"""Warning classes that Python's default filters hide outside __main__; the runner hides them too."""


COMMON_EXPECTED_WARNINGS = (
    ("CraneWarning", r"stated transverse GM .* differs by .* from the geometry's",
     "Table 2's printed GM contradicts its own hull geometry and KG; the model uses the geometry's "
     "(docs/hydrodynamics.md, the hydrodynamics and free_decay_bem studies)"),
)
"""Warnings that any study building the paper's cranes raises by design (added to each study's own)."""


def record(caught, expected=()) -> tuple[RecordedWarning, ...]:
    """Group ``warnings.WarningMessage`` objects by (category, text, source), in order of first appearance.

    ``expected``: (category name, regular expression searched in the message, reason) triples, a
    study's ``EXPECTED_WARNINGS``; a warning matching one carries its reason.
    """
    groups: dict[tuple, int] = {}
    for w in caught:
        key = (w.category.__name__, str(w.message), f"{Path(w.filename).name}:{w.lineno}")
        groups[key] = groups.get(key, 0) + 1
    out = []
    for (category, message, source), n in groups.items():
        why = next((reason for cat, pattern, reason in expected
                    if cat == category and re.search(pattern, message)), "")
        out.append(RecordedWarning(category, message, source, n, why))
    return tuple(out)


@dataclass(frozen=True)
class StudyRun:
    """Outcome of one study: its files, tables and run time, or the error that stopped it.

    Attributes
    ----------
    name, title : str
    config : object
        The configuration it ran with (a frozen dataclass), or None if it failed to load.
    files : tuple of Path
        What ``report`` wrote (figures and JSON).
    tables : tuple of Table
    run_seconds, report_seconds : float
        Wall time of ``run`` and of ``report``, s.
    error : str
        ``""`` on success, else a one-line ``Type: message``.
    detail : str
        The traceback on failure (for the index page).
    status : Status or None
        What the study's own checks found (None: it failed, or defines no ``status``).
    warnings : tuple of RecordedWarning
        Every warning raised while it ran and reported.
    """

    name: str
    title: str
    config: object
    files: tuple[Path, ...]
    tables: tuple[Table, ...]
    run_seconds: float
    report_seconds: float
    error: str = ""
    detail: str = ""
    status: Status | None = None
    warnings: tuple[RecordedWarning, ...] = ()

    @property
    def ok(self) -> bool:
        """The study ran and reported without an exception (its checks may still fail: see ``passed``)."""
        return not self.error

    @property
    def passed(self) -> bool:
        """It ran, and every one of its own checks passed."""
        return self.ok and self.status is not None and self.status.passed

    @property
    def label(self) -> str:
        """``ok`` only when its checks pass; else what went wrong, in a word or three."""
        if self.error:
            return "FAILED"
        return self.status.label if self.status is not None else "ran (no checks defined)"

    @property
    def summary(self) -> str:
        """The error, or the status's counts."""
        if self.error:
            return self.error
        return self.status.summary if self.status is not None else "the study defines no status(result)"

    @property
    def elapsed_seconds(self) -> float:
        return self.run_seconds + self.report_seconds


def one_line(exc: BaseException) -> str:
    """``Type: first line of the message``."""
    text = str(exc).strip().splitlines()
    return f"{type(exc).__name__}: {text[0] if text else ''}".rstrip(": ")


def run_study(study: Study, out_dir, *, quick: bool = False) -> StudyRun:
    """Run ``study`` (its quick form if ``quick``) and write its report into ``out_dir``.

    Exceptions from the study are caught and returned in ``StudyRun.error``.
    """
    out = prepare_out_dir(out_dir)
    title, config = study.name, None
    t0 = time.perf_counter()
    t_run = 0.0
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")               # every occurrence, counted by record()
        for quiet in _HIDDEN_BY_DEFAULT:              # as Python's default filters: for developers only
            warnings.simplefilter("ignore", quiet)
        try:
            mod = study.load()
            title = mod.TITLE
            config = mod.quick_config() if quick else mod.Config()
            result = mod.run(config)
            t_run = time.perf_counter() - t0
            t1 = time.perf_counter()
            files = tuple(Path(p) for p in mod.report(result, out))
            tables = tuple(mod.tables(result)) if hasattr(mod, "tables") else ()
            status = mod.status(result) if hasattr(mod, "status") else None
            t_report = time.perf_counter() - t1
        except Exception as exc:      # noqa: BLE001 - reported to the caller, who decides the exit status
            elapsed = time.perf_counter() - t0
            run_s = t_run if t_run else elapsed          # failed in run (or before): all of it was run time
            return StudyRun(study.name, title, config, (), (), run_s, elapsed - run_s,
                            error=one_line(exc), detail=traceback.format_exc(), warnings=record(caught))
    recorded = record(caught, tuple(getattr(mod, "EXPECTED_WARNINGS", ())) + COMMON_EXPECTED_WARNINGS)
    missing = [str(p) for p in files if not p.is_file()]
    expected = out / f"{study.name}.json"
    if expected.resolve() not in [p.resolve() for p in files]:
        missing.append(str(expected))
    if missing:
        return StudyRun(study.name, title, config, files, tables, t_run, t_report,
                        error=f"report did not write {', '.join(missing)}", warnings=recorded)
    _add_to_json(expected, status, recorded)
    return StudyRun(study.name, title, config, files, tables, t_run, t_report, status=status, warnings=recorded)


def _add_to_json(path: Path, status: Status | None, recorded) -> None:
    """Add the status and the recorded warnings to the study's JSON (an object)."""
    data = json.loads(path.read_text(encoding="utf-8"))
    if isinstance(data, dict):
        data["status"] = None if status is None else {"label": status.label, **jsonable(status)}
        data["warnings"] = jsonable(recorded)
        path.write_text(json.dumps(data, indent=1, allow_nan=False) + "\n", encoding="utf-8")
