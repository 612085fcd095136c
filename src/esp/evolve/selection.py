"""Parent selection (paper section 2.1): fitness-proportionate and rank selection.

Both take the fitness list of the previous generation and an explicit Generator, and
return population indices, so a given rng always picks the same parents.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np


def selection_probabilities(fitness: Sequence[float], method: str,
                            survivors: float = 1.0) -> np.ndarray:
    """Probability of each individual being picked as a parent.

    survivors: the fraction of the population (best first, at least one) that may be
      picked at all, as Sims' survival ratio; the rest get probability 0.

    proportional: p_i = f_i / sum(f); failed, negative or non-finite fitness counts as 0;
      when every fitness is 0 the choice is uniform (nothing to prefer).
    rank: individuals sorted by fitness (ties broken by index, the earlier ranking
      higher); the best of n gets weight n, the worst weight 1 (linear ranking).
    """
    f = np.asarray(fitness, dtype=np.float64)
    n = f.size
    if n == 0:
        raise ValueError("cannot select from an empty population")
    f = np.where(np.isfinite(f) & (f > 0.0), f, 0.0)
    p = _probabilities(f, method)
    keep = max(1, int(np.ceil(survivors * n)))
    if keep < n:
        order = np.argsort(-f, kind="stable")
        p[order[keep:]] = 0.0
        if p.sum() <= 0.0:
            p[order[:keep]] = 1.0
        p = p / p.sum()
    return p


def _probabilities(f: np.ndarray, method: str) -> np.ndarray:
    n = f.size
    if method == "proportional":
        total = f.sum()
        if total <= 0.0:
            return np.full(n, 1.0 / n)
        return f / total
    if method == "rank":
        # A stable sort on -f: equal fitness keeps index order, so the result is defined.
        order = np.argsort(-f, kind="stable")
        weights = np.empty(n)
        weights[order] = np.arange(n, 0, -1, dtype=np.float64)
        return weights / weights.sum()
    raise ValueError(f"unknown selection method {method!r}")


def select(fitness: Sequence[float], method: str, rng: np.random.Generator,
           count: int = 1, survivors: float = 1.0) -> list[int]:
    """Pick `count` parent indices (with replacement) among the best `survivors`."""
    p = selection_probabilities(fitness, method, survivors)
    # Inverse-CDF on uniform draws: stable across numpy versions for a given rng state.
    cdf = np.cumsum(p)
    cdf[-1] = 1.0
    u = rng.random(count)
    return [int(i) for i in np.searchsorted(cdf, u, side="right")]


def elite_indices(fitness: Sequence[float], count: int) -> list[int]:
    """The `count` best individuals, best first; ties go to the lower index."""
    f = np.asarray(fitness, dtype=np.float64)
    f = np.where(np.isfinite(f), f, -np.inf)
    order = np.argsort(-f, kind="stable")
    return [int(i) for i in order[:count]]
