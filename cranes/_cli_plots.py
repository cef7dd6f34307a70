"""Standard plots of a run for the command line (matplotlib, imported only here).

The model packages never plot (DESIGN.md section 1); this module serves :mod:`cranes.cli` only.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from .scenario import DOF_NAMES

__all__ = ["standard_plots"]


def _figure(rows, cols=1, height=2.2):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(rows, cols, figsize=(8, max(2.5, height * rows)), sharex=True, squeeze=False)
    return plt, fig, axes


def _save(plt, fig, path: Path) -> Path:
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def standard_plots(results, directory) -> list:
    """Write ``motions.png``, ``line_tensions.png`` and (with wires) ``wire_tensions.png``; their paths.

    The motion plot shows the barges and the tower; the crane members (``barge.member``, which
    move with their barge plus the prescribed luffing) are in the CSV and NPZ files only.
    """
    d = Path(directory)
    t = results.time
    files = []
    plt, fig, axes = _figure(6)
    for j, dof in enumerate(DOF_NAMES):
        ax = axes[j, 0]
        for i, name in enumerate(results.body_names):
            if "." in name:
                continue
            y = results.motion[i, :, j]
            ax.plot(t, y if j < 3 else np.degrees(y), label=name)
        ax.set_ylabel(f"{dof} ({'m' if j < 3 else 'deg'})")
        ax.grid(True, alpha=0.3)
    axes[0, 0].legend(fontsize="small", ncol=3)
    axes[-1, 0].set_xlabel("time (s)")
    fig.suptitle("body motions from the nominal pose")
    files.append(_save(plt, fig, d / "motions.png"))
    for names, series, what, title, name in (
            (results.line_names, results.fairlead_tension, "fairlead tension", "mooring line tensions",
             "line_tensions.png"),
            (results.wire_names, results.wire_tension, "wire tension", "hoisting wire tensions",
             "wire_tensions.png")):
        if names:
            files.append(_save(*_tension_figure(t, names, series, what, title), d / name))
    return files


def _tension_figure(t, names, series, what, title):
    """(pyplot, figure) with one panel of tension histories, one curve per line or wire."""
    plt, fig, axes = _figure(1, height=4.0)
    ax = axes[0, 0]
    for i, name in enumerate(names):
        ax.plot(t, series[i], label=name)
    ax.set_xlabel("time (s)")
    ax.set_ylabel(f"{what} (N)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize="small", ncol=max(1, math.ceil(len(names) / 8)))
    ax.set_title(title)
    return plt, fig
