"""Reproducible performance measurements: ``python -m benchmarks`` (or ``make bench``)."""
