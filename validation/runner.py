"""Run registered studies and collect what the index page needs (no printing here)."""
from __future__ import annotations

import time
import traceback
from dataclasses import dataclass
from pathlib import Path

from .common import Table, prepare_out_dir
from .registry import Study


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

    @property
    def ok(self) -> bool:
        return not self.error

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
    try:
        mod = study.load()
        title = mod.TITLE
        config = mod.quick_config() if quick else mod.Config()
        result = mod.run(config)
        t_run = time.perf_counter() - t0
        t1 = time.perf_counter()
        files = tuple(Path(p) for p in mod.report(result, out))
        tables = tuple(mod.tables(result)) if hasattr(mod, "tables") else ()
        t_report = time.perf_counter() - t1
    except Exception as exc:      # noqa: BLE001 - reported to the caller, who decides the exit status
        elapsed = time.perf_counter() - t0
        run_s = t_run if t_run else elapsed          # failed in run (or before): all of it was run time
        return StudyRun(study.name, title, config, (), (), run_s, elapsed - run_s,
                        error=one_line(exc), detail=traceback.format_exc())
    missing = [str(p) for p in files if not p.is_file()]
    expected = out / f"{study.name}.json"
    if expected.resolve() not in [p.resolve() for p in files]:
        missing.append(str(expected))
    if missing:
        return StudyRun(study.name, title, config, files, tables, t_run, t_report,
                        error=f"report did not write {', '.join(missing)}")
    return StudyRun(study.name, title, config, files, tables, t_run, t_report)
