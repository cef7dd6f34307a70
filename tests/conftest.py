import os

# MoorPy 1.3.0 has bare breakpoint() calls on some error paths (DESIGN.md section 5).
os.environ.setdefault("PYTHONBREAKPOINT", "0")
os.environ.setdefault("MPLBACKEND", "Agg")
