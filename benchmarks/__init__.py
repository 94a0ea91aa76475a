"""Benchmark scripts (run from the repo root: ``python -m benchmarks.<name>``); not part of the tests."""
