"""Benchmarks: many missions on a process pool, the fault suite, and the skills', the
simulator's and the lab robot's figures."""
