"""Benchmark workers run a mission on one thread: OpenCV's and the BLAS's pools off."""

from __future__ import annotations

import cv2
import numpy as np
import threadpoolctl

from franklin_bt.bench.single_thread import single_threaded


def test_a_worker_keeps_opencv_and_the_blas_to_its_own_thread():
    np.ones((2, 2)) @ np.ones((2, 2))  # the BLAS loaded, as in any mission
    before_cv, before_blas = cv2.getNumThreads(), threadpoolctl.threadpool_info()
    try:
        single_threaded()
        assert cv2.getNumThreads() == 1
        pools = threadpoolctl.threadpool_info()
        assert pools and all(pool["num_threads"] == 1 for pool in pools)
    finally:
        cv2.setNumThreads(before_cv)
        threadpoolctl.threadpool_limits({p["prefix"]: p["num_threads"] for p in before_blas})
