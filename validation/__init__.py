"""Validation studies: each module is ``run(config) -> result`` (numbers) + ``report(result, out_dir)`` (figures).

Run them with ``python -m validation <study> --out DIR [--quick]`` or all of them, with an index
page, with ``python -m validation report --out DIR``. The studies are listed in
:mod:`validation.registry` (one line each).
"""
