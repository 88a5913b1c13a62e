"""Pressure increments between successive rest states and their split by pulse outcome (Sec. IV.A, Fig. 7(c)).

    dPi(r, n_p) = Pi(r, n_p + 1) - Pi(r, n_p)        [m g / d^2]

Labelling. Rest state n_p is the packing at rest after n_p pulses (n_p = 0: the packing before the
first pulse), and ``unjammed[n_p]`` is the outcome of pulse number n_p, the pulse that led to rest
state n_p (-1 for n_p = 0, which no pulse led to). A pair (n_p, n_p + 1), as in dPi(r, n_p) and
C(n_p), spans pulse n_p + 1: its outcome is ``unjammed[n_p + 1]`` (:func:`outcome_between`). A rest
state n_p taken "after a fluidization event" (Fig. 7(a)) has the outcome ``unjammed[n_p]``; the
same state is the one "before" pulse n_p + 1 when its structure is used to predict that pulse.
The split functions take the outcome array explicitly, so each caller says which one it means.
"""

from __future__ import annotations

import numpy as np

JAMMED, UNJAMMED, NO_PULSE = 0, 1, -1


def increments(Pi) -> np.ndarray:
    """dPi(n_p) = Pi(n_p + 1) - Pi(n_p) for a stack of maps Pi (pulse, ...), (pulse - 1, ...)  [m g / d^2]."""
    Pi = np.asarray(Pi, float)
    return Pi[1:] - Pi[:-1]


def outcome_between(unjammed) -> np.ndarray:
    """Outcome of the pulse between rest states n_p and n_p + 1 for every pair: unjammed[1:]."""
    return np.asarray(unjammed)[1:]


def split_by_outcome(values, outcome) -> tuple[np.ndarray, np.ndarray]:
    """Flattened values (item, ...) of the items whose outcome is jammed (0) and unjammed (1).

    ``outcome`` (item,) holds 0, 1 or -1 (no pulse: the item is left out of both groups).
    """
    values, outcome = np.asarray(values), np.asarray(outcome)
    if outcome.shape != values.shape[:1]:
        raise ValueError(f"outcome of shape {outcome.shape}: must be ({values.shape[0]},), one per item")
    if not np.isin(outcome, (JAMMED, UNJAMMED, NO_PULSE)).all():
        raise ValueError(f"outcome values {np.unique(outcome).tolist()}: must be 0, 1 or -1")
    return values[outcome == JAMMED].ravel(), values[outcome == UNJAMMED].ravel()


def moments(samples) -> tuple[float, float]:
    """Mean and standard deviation (ddof = 1) of a sample; NaN for fewer than 2 values."""
    samples = np.asarray(samples, float).ravel()
    if samples.size < 2:
        return np.nan, np.nan
    return float(samples.mean()), float(samples.std(ddof=1))
