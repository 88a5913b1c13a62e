"""Compile options of the engine's kernels, in one place.

fastmath flags: fused multiply-add, reciprocal division, no signed zeros. Never nnan/ninf: the
NaN and escape guards read these results, and under nnan numba may fold a NaN check away.
Measured +23 % grain-steps/s on the 7,500-grain packing at rest (A/B, same session).
"""

FASTMATH = {"contract", "arcp", "nsz"}
KERNEL = dict(cache=True, error_model="numpy", fastmath=FASTMATH)
INLINE = dict(KERNEL, inline="always")
EXACT = dict(cache=True, error_model="numpy")   # neighbour search: comparisons only
