"""Exact likelihood of observed 0/1 pulse sequences under the two-state model, and its maximization.

The model (:mod:`grains.model.two_state`) is a Markov chain on (Sigma_{i-1}, m_{i-1}) with Sigma hidden.
Sigma is discretized on a grid of n_bins bins spanning P(Sigma) (+-6.5 sd for the Gaussian), whose
edges include every pulse stress sigma_p so that no bin straddles the fluidization threshold; bin k
holds the probability w_k = CDF(edge_{k+1}) - CDF(edge_k) (renormalized) at its midpoint Sigma_k. On this
grid the likelihood is exact (forward algorithm). Since m_{i-1} is observed, the forward variable is
alpha_i(k) = Pr(Sigma_i = Sigma_k | m_1..m_i), and

* m_i = 1: Pr(m_i | past) = sum_k alpha_{i-1}(k) f_k, f_k = 1 if Sigma_k < sigma_p,i else
  exp(-beta(m_{i-1}) (Sigma_k - sigma_p,i)); Sigma is redrawn, alpha_i = w;
* m_i = 0: Pr(m_i | past) = sum_k alpha_{i-1}(k) (1 - f_k); Sigma is kept, alpha_i prop. to alpha_{i-1} (1 - f).

log L = sum_i log Pr(m_i | past). Every sequence starts from Sigma_0 drawn from P(Sigma) and a given m_0.

DEM amplitudes. The DEM force is F = P_DEM^2 m g, so sigma_p = a P_DEM^2. The scale a is fixed (a = 1 by
default: sigma_p is the peak force in grain weights), and Sigma0, omega are fitted in units of a P_DEM^2,
beta_f, beta_j in their inverse. a cannot be fitted with them: (a, Sigma0, omega, beta) and
(c a, c Sigma0, c omega, beta / c) give the same likelihood for every c > 0.

Uncertainties are profile-likelihood intervals (:func:`profile_intervals`): for each parameter, the
values where 2 (log L_max - max over the other three of log L) equals the chi2_1 quantile of the level.
The fit itself also returns Wald standard errors from the observed information (quick, approximate).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
import xarray as xr
from numba import njit
from scipy import optimize, stats

from grains.errors import ConfigError
from grains.io import plain
from grains.model.two_state import TwoStateParams, internal_stress_cdf

NAMES = ("Sigma0", "omega", "beta_f", "beta_j")
TAIL_SD = 6.5  # half-width of the Gaussian grid in standard deviations (tail mass 8e-11 each side)


def sigma_p_from_dem(P_DEM, scale: float = 1.0):
    """Pulse stress of a DEM amplitude, sigma_p = a P_DEM^2 = a F / (m g)  [a m g]."""
    if not scale > 0.0:
        raise ConfigError(f"scale = {scale!r}: must be > 0")
    return scale * np.asarray(P_DEM, dtype=float) ** 2


def _support(params: TwoStateParams) -> tuple[float, float]:
    if params.distribution == "uniform":
        half = np.sqrt(3.0) * params.sd
        return params.Sigma0 - half, params.Sigma0 + half
    if params.distribution == "lognormal":
        s = np.sqrt(np.log1p((params.sd / params.Sigma0) ** 2))
        mu = np.log(params.Sigma0) - s**2 / 2.0
        return np.exp(mu - TAIL_SD * s), np.exp(mu + TAIL_SD * s)
    return params.Sigma0 - TAIL_SD * params.sd, params.Sigma0 + TAIL_SD * params.sd


def stress_grid(params: TwoStateParams, sigma_p_levels, n_bins: int = 800) -> tuple[np.ndarray, np.ndarray]:
    """Midpoints Sigma_k [stress] and probabilities w_k (sum 1) of the discretized P(Sigma).

    n_bins equal bins over the support, further split at every sigma_p level inside it.
    """
    if int(n_bins) != n_bins or n_bins < 2:
        raise ConfigError(f"n_bins = {n_bins!r}: must be an integer >= 2")
    lo, hi = _support(params)
    levels = np.asarray(sigma_p_levels, dtype=float)
    edges = np.union1d(np.linspace(lo, hi, int(n_bins) + 1), levels[(levels > lo) & (levels < hi)])
    w = np.diff(internal_stress_cdf(edges, params))
    return 0.5 * (edges[1:] + edges[:-1]), w / w.sum()


def _fluidization_tables(Sigma, levels, beta_f, beta_j):
    """F[l, m_prev, k] = Pr(m_i = 1 | Sigma_k, m_prev, sigma_p = levels[l]) and Q = 1 - F (via expm1)."""
    barrier = Sigma[None, :] - levels[:, None]
    below = barrier < 0.0
    F = np.empty((levels.size, 2, Sigma.size))
    Q = np.empty_like(F)
    for m_prev, beta in ((0, beta_j), (1, beta_f)):
        x = -beta * np.maximum(barrier, 0.0)
        F[:, m_prev] = np.where(below, 1.0, np.exp(x))
        Q[:, m_prev] = np.where(below, 0.0, -np.expm1(x))
    return F, Q


@njit(cache=True)
def _forward(m, level, starts, m0, w, F, Q, c):
    """Sum over sequences of log L; forward recursion of the module docstring, alpha renormalized each step.

    m (n,) int8 observations; level (n,) index of sigma_p,i in the tables; starts (n_seq + 1,) offsets;
    m0 (n_seq,) state before each sequence; w (G,) grid probabilities; F, Q (n_level, 2, G) tables;
    c (n_level, 2) = sum_k w_k F[l, m_prev, k], the answer while alpha is still w (after a 1).
    """
    G = w.size
    alpha = np.empty(G)
    total = 0.0
    for s in range(starts.size - 1):
        fresh = True  # alpha == w: at the start, and after every fluidization
        m_prev = m0[s]
        for i in range(starts[s], starts[s + 1]):
            lv = level[i]
            p = 0.0
            if m[i] == 1:
                if fresh:
                    p = c[lv, m_prev]
                else:
                    for k in range(G):
                        p += alpha[k] * F[lv, m_prev, k]
                fresh = True
            else:
                for k in range(G):
                    alpha[k] = (w[k] if fresh else alpha[k]) * Q[lv, m_prev, k]
                    p += alpha[k]
                if p > 0.0:
                    for k in range(G):
                        alpha[k] /= p
                fresh = False
            if not p > 0.0:
                return -np.inf
            total += np.log(p)
            m_prev = m[i]
    return total


@dataclass(frozen=True)
class Sequences:
    """Observed sequences packed for the kernel; build with :func:`pack`."""

    m: np.ndarray  # (n,) int8, all sequences end to end
    level: np.ndarray  # (n,) index into levels
    starts: np.ndarray  # (n_seq + 1,) offsets
    m0: np.ndarray  # (n_seq,) int8
    levels: np.ndarray  # distinct sigma_p values [stress]


def pack(m_list, sigma_p_list, m0=0) -> Sequences:
    """Pack observed sequences m (0/1 arrays) and their sigma_p (scalar or per-pulse array) [stress].

    m0 is the state before each sequence (one value for all, or one per sequence).
    """
    m_list = [np.asarray(m) for m in m_list]
    if len(m_list) != len(sigma_p_list) or not m_list:
        raise ConfigError(f"{len(m_list)} sequences and {len(sigma_p_list)} sigma_p: need as many, >= 1")
    for j, m in enumerate(m_list):
        if m.ndim != 1 or m.size == 0 or not np.isin(m, (0, 1)).all():
            raise ConfigError(f"sequence {j}: must be a non-empty 1-D array of 0 and 1, got shape {m.shape}")
    sig = [np.broadcast_to(np.asarray(s, float), m.shape) for m, s in zip(m_list, sigma_p_list)]
    flat = np.concatenate(sig)
    levels, level = np.unique(flat, return_inverse=True)
    m0 = np.broadcast_to(np.asarray(m0, np.int8), (len(m_list),)).copy()
    if not np.isin(m0, (0, 1)).all():
        raise ConfigError(f"m0 = {m0.tolist()}: must be 0 or 1")
    starts = np.concatenate([[0], np.cumsum([m.size for m in m_list])]).astype(np.int64)
    return Sequences(np.concatenate(m_list).astype(np.int8), level.astype(np.int64), starts, m0, levels)


def log_likelihood(data: Sequences, params: TwoStateParams, n_bins: int = 800) -> float:
    """log L of all packed sequences given the model parameters (units of the sigma_p in ``data``)."""
    Sigma, w = stress_grid(params, data.levels, n_bins)
    F, Q = _fluidization_tables(Sigma, data.levels, params.beta_f, params.beta_j)
    c = np.einsum("lmk,k->lm", F, w)
    return float(_forward(data.m, data.level, data.starts, data.m0, w, F, Q, c))


def _to_params(x, template: TwoStateParams) -> TwoStateParams:
    """Optimizer coordinates (Sigma0, ln omega, ln beta_f, ln beta_j) -> parameters."""
    return replace(template, Sigma0=float(x[0]), omega=float(np.exp(x[1])),
                   beta_f=float(np.exp(x[2])), beta_j=float(np.exp(x[3])))


def _nll(data: Sequences, x, template: TwoStateParams, n_bins: int) -> float:
    """-log L at optimizer coordinates x; +inf outside the parameters' domain (exp(ln omega) or
    exp(ln beta) underflowing to 0, a lognormal Sigma0 <= 0), 1e300 where log L is -inf."""
    try:
        value = -log_likelihood(data, _to_params(x, template), n_bins)
    except ConfigError:
        return np.inf
    return value if np.isfinite(value) else 1e300


def _to_x(params: TwoStateParams) -> np.ndarray:
    return np.array([params.Sigma0, np.log(params.omega), np.log(params.beta_f), np.log(params.beta_j)])


@dataclass(frozen=True)
class Fit:
    """Maximum-likelihood estimate; ``se`` are Wald standard errors from the observed information."""

    params: TwoStateParams
    log_likelihood: float
    se: dict
    n_bins: int


def _maximize(nll, x0, fixed: dict[int, float] | None = None):
    """Minimize nll by Nelder-Mead over the free coordinates of x; fixed maps coordinate index -> value."""
    fixed = fixed or {}
    free = [j for j in range(x0.size) if j not in fixed]

    def full(y):
        x = np.array(x0, float)
        x[free] = y
        for j, v in fixed.items():
            x[j] = v
        return x

    y, value = x0[free], np.inf
    for _ in range(4):  # restart from the last simplex's best point until it stops improving
        res = optimize.minimize(lambda y: nll(full(y)), y, method="Nelder-Mead",
                                options={"xatol": 1e-4, "fatol": 1e-4, "maxiter": 4000})
        if res.fun > value - 1e-4:
            break
        y, value = res.x, res.fun
    return full(y), value


def _hessian(f, x, h):
    """Central-difference Hessian of f at x with steps h (per coordinate)."""
    n = x.size
    H = np.empty((n, n))
    E = np.diag(h)
    for a in range(n):
        for b in range(a, n):
            H[a, b] = H[b, a] = (f(x + E[a] + E[b]) - f(x + E[a] - E[b]) - f(x - E[a] + E[b])
                                 + f(x - E[a] - E[b])) / (4.0 * h[a] * h[b])
    return H


def fit(data: Sequences, start: TwoStateParams, n_bins: int = 800) -> Fit:
    """Maximize log L jointly over (Sigma0, omega, beta_f, beta_j), from ``start``.

    Coordinates (Sigma0, ln omega, ln beta_f, ln beta_j) keep omega and beta positive; the distribution
    family is that of ``start``.
    """

    def nll(x):
        return _nll(data, x, start, n_bins)

    x, value = _maximize(nll, _to_x(start))
    h = np.array([1e-2 * np.exp(x[1]), 1e-2, 1e-2, 1e-2])
    var = np.diag(np.linalg.pinv(_hessian(nll, x, h)))  # a flat direction gives a NaN se, not an error
    best = _to_params(x, start)
    # back to natural units: d theta = theta d ln theta for the three log coordinates
    scale = np.array([1.0, best.omega, best.beta_f, best.beta_j])
    se = {name: float(np.sqrt(v) * s) if v > 0 else float("nan") for name, v, s in zip(NAMES, var, scale)}
    return Fit(best, -value, se, n_bins)


def profile_intervals(data: Sequences, result: Fit, level: float = 0.95) -> xr.Dataset:
    """Profile-likelihood intervals of the four parameters at confidence ``level``.

    For each parameter, the two roots of 2 (log L_max - log L_profile) = chi2_1(level), each profile
    point re-maximized over the other three. Roots are bracketed by stepping out from the estimate in
    units of the Wald standard error; a side where the profile does not rise within 30 steps, or
    where the steps leave the parameters' domain first (omega or a beta underflowing to 0), is open
    (NaN).
    """
    if not 0.0 < level < 1.0:
        raise ConfigError(f"level = {level!r}: must be in (0, 1)")
    target = stats.chi2.ppf(level, df=1) / 2.0
    x_hat = _to_x(result.params)
    start = result.params

    def nll(x):
        return _nll(data, x, start, result.n_bins)

    def excess(j, v):
        _, value = _maximize(nll, x_hat, {j: v})
        return value + result.log_likelihood - target

    bounds = np.empty((len(NAMES), 2))
    for j, name in enumerate(NAMES):
        natural = (result.se[name] / (1.0 if j == 0 else getattr(start, name)))
        step = natural if np.isfinite(natural) and natural > 0 else 0.1
        for side, sign in enumerate((-1.0, 1.0)):
            inner, outer = x_hat[j], x_hat[j] + sign * step
            for _ in range(30):
                rise = excess(j, outer)
                if rise > 0.0:
                    break
                inner, outer = outer, outer + sign * step
            if not (rise > 0.0 and np.isfinite(rise)):  # never rose, or left the domain first: open
                bounds[j, side] = np.nan
                continue
            bounds[j, side] = optimize.brentq(lambda v: excess(j, v), min(inner, outer), max(inner, outer),
                                              xtol=1e-3 * step)
    values = np.array([getattr(start, n) for n in NAMES])
    natural_bounds = np.where(np.arange(len(NAMES))[:, None] == 0, bounds, np.exp(bounds))
    return xr.Dataset(
        {
            "estimate": ("parameter", values, plain("maximum-likelihood estimate")),
            "lower": ("parameter", natural_bounds[:, 0], plain(f"lower end of the {level:g} profile interval")),
            "upper": ("parameter", natural_bounds[:, 1], plain(f"upper end of the {level:g} profile interval")),
            "se_wald": ("parameter", [result.se[n] for n in NAMES], plain("Wald standard error")),
        },
        coords={
            "parameter": ("parameter", list(NAMES), plain("model parameter")),
            "parameter_units": ("parameter", ["stress", "stress", "stress-1", "stress-1"],
                                plain("unit of each parameter, stress being the unit of sigma_p")),
        },
        attrs={"log_likelihood": result.log_likelihood, "level": level, "method": "profile likelihood",
               "n_bins": result.n_bins, "distribution": start.distribution},
    )
