"""Timing shared by the benchmarks (``python bench/<name>.py`` puts this folder
on the import path)."""

from __future__ import annotations

import time


def best_of(fn, repeat: int = 3) -> tuple[float, float]:
    """Best (wall s, process CPU s) of ``repeat`` calls of ``fn()``."""
    wall, cpu = float("inf"), float("inf")
    for _ in range(repeat):
        w0, c0 = time.perf_counter(), time.process_time()
        fn()
        wall = min(wall, time.perf_counter() - w0)
        cpu = min(cpu, time.process_time() - c0)
    return wall, cpu
