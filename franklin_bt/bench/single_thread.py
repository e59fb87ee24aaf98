"""One thread per mission where missions run side by side."""

from __future__ import annotations


def single_threaded() -> None:
    """OpenCV's and the BLAS's thread pools down to this thread for the rest of the
    process. A benchmark runs one mission per core; their worker threads would take the
    other missions' cores (OpenBLAS's spin a while after each call: a mission burned up
    to a third more CPU than it ran), and on one core they only add switching."""
    import cv2
    from threadpoolctl import threadpool_limits

    cv2.setNumThreads(1)
    threadpool_limits(1)
