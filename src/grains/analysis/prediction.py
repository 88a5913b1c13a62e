"""Does the rest state before a pulse announce its outcome? ROC AUC of a static observable (Sec. IV.A).

The paper finds "no structural signature": no static observable of the packing at rest tells a
pulse that will unjam it from one that will not. The measure here is the area under the ROC curve
of an observable s used to tell unjamming pulses (outcome 1) from jammed ones (outcome 0):

    AUC = P(s_1 > s_0) + P(s_1 = s_0) / 2 = U / (n_1 n_0)        [1]

with U the Mann-Whitney statistic of the n_1 scores of unjamming pulses (midranks for ties).
AUC = 0.5: no signature; 1 (or 0): the observable separates the outcomes perfectly. Its standard
error is Hanley and McNeil's (Radiology 143, 29 (1982)), which assumes independent pulses; the
pulses of one series are correlated through the packing's memory, so read it as a lower bound.
"""

from __future__ import annotations

import numpy as np
from scipy.stats import rankdata


def roc_auc(score, outcome) -> tuple[float, float]:
    """AUC of ``score`` for the ``outcome`` (0/1, other values left out) and its Hanley-McNeil
    standard error; NaN for both when either outcome is missing or a score is not finite."""
    score, outcome = np.asarray(score, float).ravel(), np.asarray(outcome).ravel()
    if score.shape != outcome.shape:
        raise ValueError(f"score of shape {score.shape} and outcome of shape {outcome.shape}: must be equal")
    keep = np.isin(outcome, (0, 1))
    score, positive = score[keep], outcome[keep] == 1
    n1, n0 = int(positive.sum()), int((~positive).sum())
    if n1 == 0 or n0 == 0 or not np.all(np.isfinite(score)):
        return np.nan, np.nan
    ranks = rankdata(score)
    auc = (ranks[positive].sum() - n1 * (n1 + 1) / 2.0) / (n1 * n0)
    q1, q2 = auc / (2.0 - auc), 2.0 * auc**2 / (1.0 + auc)
    var = (auc * (1 - auc) + (n1 - 1) * (q1 - auc**2) + (n0 - 1) * (q2 - auc**2)) / (n1 * n0)
    return float(auc), float(np.sqrt(max(var, 0.0)))
