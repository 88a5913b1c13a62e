"""Probability density functions on shared bins (Figs. 7(a, c), force histograms).

A density p_k = n_k / (N w_k) on bins of widths w_k, so that sum_k p_k w_k = 1 when every sample lies
inside the bins; the samples to be compared (jammed, unjammed, all) share one set of edges.
"""

from __future__ import annotations

import numpy as np


def common_edges(*samples, bins: int = 60) -> np.ndarray:
    """``bins`` + 1 evenly spaced edges spanning every sample given (empty samples ignored)."""
    data = [np.asarray(s, float).ravel() for s in samples]
    data = np.concatenate([s for s in data if s.size] or [np.zeros(1)])
    lo, hi = float(data.min()), float(data.max())
    if hi == lo:
        lo, hi = lo - 0.5, hi + 0.5
    return np.linspace(lo, hi, bins + 1)


def density(samples, edges) -> np.ndarray:
    """p_k = n_k / (N w_k) of a sample on ``edges`` [1 / sample unit]; N counts every sample, so
    samples outside the edges lower the integral below 1; all NaN for an empty sample."""
    samples = np.asarray(samples, float).ravel()
    edges = np.asarray(edges, float)
    if samples.size == 0:
        return np.full(edges.size - 1, np.nan)
    counts, _ = np.histogram(samples, edges)
    return counts / (samples.size * np.diff(edges))


def centres(edges) -> np.ndarray:
    """Bin centres of ``edges``."""
    edges = np.asarray(edges, float)
    return 0.5 * (edges[1:] + edges[:-1])
