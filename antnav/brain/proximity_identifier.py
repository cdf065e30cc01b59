"""The proximity identifier (PI) repertoire: reasoning with proud neurons and learning.

22 columns × l neurons; column k's input x^k is its four proximities (MODEL §3). The
functions work on arrays with any leading axes (batch, neuron, column); the axis of the
neurons is an argument where it matters.
"""

from __future__ import annotations

import functools

import numpy as np

from antnav.brain.config import BrainConfig

__all__ = [
    "first_argmin",
    "learn",
    "monotony_decay",
    "radius_map",
    "select_winner",
    "select_winner_ranked",
    "squared_distances",
    "squared_distances_by_component",
    "winner_output",
    "winner_ranks",
]


def squared_distances(x: np.ndarray, w: np.ndarray, scratch=None, out=None) -> np.ndarray:
    """‖x − w‖² over the last axis (the column's m inputs) (MODEL P eq. 2, 3).

    x, w: broadcastable arrays (..., m), e.g. x (B, q, m)[:, None] against the weights
    (B, l, q, m). Returns the broadcast shape without the last axis. The sum over the m
    inputs is spelt out in a fixed order, so a batch of B runs gives bit for bit what B
    single runs give, whatever the array's shape. scratch: an optional preallocated array
    of the broadcast shape for the differences; out: an optional array for the result.
    """
    diff = np.subtract(w, x, out=scratch)
    np.multiply(diff, diff, out=diff)
    d2 = np.add(diff[..., 0], diff[..., 1], out=out)
    for i in range(2, diff.shape[-1]):
        d2 += diff[..., i]
    return d2


# Up to this many values per component, one subtraction over all m components costs fewer
# numpy calls; above it, the differences of one component at a time stay in cache. Same
# arithmetic either way.
_ONE_PASS_MAX = 4096


def squared_distances_by_component(x: np.ndarray, w: np.ndarray, scratch=None, out=None):
    """‖x − w‖² over the first axis, the m inputs (MODEL P eq. 2, 3).

    The brain's layout: w (m, l, ...) against x (m, ...), broadcast over the l neurons, so
    every pass runs over long contiguous rows. The sum is spelt out in the order of
    :func:`squared_distances` (((d_0² + d_1²) + d_2²) + d_3²), so both give the same bits
    whatever the array's size. scratch: an optional array of w's shape for the
    differences; out: an optional array of shape w.shape[1:] for the result.
    """
    if w[0].size <= _ONE_PASS_MAX:
        diff = np.subtract(w, x[:, None], out=scratch)
        np.multiply(diff, diff, out=diff)
        d2 = np.add(diff[0], diff[1], out=out)
        for i in range(2, len(w)):
            d2 += diff[i]
        return d2
    d2 = np.subtract(w[0], x[0], out=out)
    np.multiply(d2, d2, out=d2)
    for i in range(1, len(w)):
        diff = np.subtract(w[i], x[i], out=None if scratch is None else scratch[0])
        np.multiply(diff, diff, out=diff)
        d2 += diff
    return d2


# Ranks for the winner search, added to the bit pattern of ‖x − w‖². For floats >= 0 the
# bit pattern (as uint64) orders like the value, and ‖x − w‖² <= m = 4 (inputs and weights
# in [0, 1]) has a pattern below _RANK, so rank + pattern sorts by rank first, then exactly
# by distance: one argmin does eq. (3) without rounding.
_RANK = np.uint64(0x4020000000000000)
assert np.array(4.0).view(np.uint64) < _RANK
_FRESH, _PROUD_OUTSIDE = _RANK, np.uint64(2) * _RANK


def winner_ranks(proud: np.ndarray) -> np.ndarray:
    """Rank offsets for :func:`select_winner_ranked`: fresh neurons before proud ones (eq. 3).

    proud: bool array, the set W^k. Returns uint64 of the same shape.
    """
    return np.where(proud, _PROUD_OUTSIDE, _FRESH)


def radius_map(proud: np.ndarray, radius2) -> np.ndarray:
    """radius² where the neuron is proud, −1 elsewhere: ‖x − w‖² < this means "in P" (eq. 3)."""
    return np.where(proud, radius2, -1.0)


# From this many values per neuron on, first_argmin's three contiguous passes beat numpy's
# argmin over a leading axis (which copies the array to put that axis last, then searches
# each short row); below it the single argmin call is cheaper. Both give the same index.
_MATCHED_SEARCH_MIN = 256


@functools.lru_cache(maxsize=16)
def _index_and_count_rows(n: int) -> np.ndarray:
    # float32: the products and sums are integers below 2**24 (n < 2**24), so exact.
    rows = np.stack([np.arange(n), np.ones(n)]).astype(np.float32)
    rows.setflags(write=False)
    return rows


def first_argmin(a: np.ndarray) -> np.ndarray:
    """``a.argmin(axis=0)``: the index of the first minimum over the first axis (MODEL P eq. 3).

    a: (l, ...) real or unsigned values, the neurons on the first axis. Returns int64 of
    shape a.shape[1:]. For large arrays the minimum is found with one elementwise pass, the
    positions holding it with a second, and their index with a small matrix product (index
    and count of the hits, exact small integers); where the minimum is held twice (a tie)
    or not at all (NaN), numpy's argmin decides.
    """
    if a[0].size < _MATCHED_SEARCH_MIN or len(a) >= 2**24:
        return a.argmin(axis=0)
    hits = np.equal(a, np.minimum.reduce(a, axis=0)).reshape(len(a), -1)
    index, count = _index_and_count_rows(len(a)) @ hits
    if np.maximum.reduce(count) != 1.0 or np.minimum.reduce(count) != 1.0:
        return a.argmin(axis=0)
    return index.astype(np.int64).reshape(a.shape[1:])


def select_winner_ranked(d2: np.ndarray, radii: np.ndarray, ranks: np.ndarray, axis=-1):
    """The winner of eq. (3) from precomputed :func:`radius_map` and :func:`winner_ranks`.

    Same result as :func:`select_winner`; the brain keeps ``radii`` and ``ranks`` between
    iterations because W^k and Θ change rarely (MODEL P eq. 3, R12).
    """
    bits = d2.view(np.uint64)
    keys = np.where(d2 < radii, bits, bits + ranks)
    return first_argmin(keys) if axis == 0 else keys.argmin(axis=axis)


def select_winner(d2: np.ndarray, proud: np.ndarray, radius2, axis=-1) -> np.ndarray:
    """The winner i^k of eq. (3) with acceptance radius² ``radius2`` (MODEL P eq. 3, R12).

    d2: squared distances ‖x − w_j‖² (>= 0), the neuron axis ``axis``; proud: bool, same
    shape, the set W^k; radius2: Θ² (reasoning) or O² (learning, eq. 4), broadcastable.
    P = the proud neurons with ‖x − w‖ < radius. The winner is the argmin over P if P is not
    empty, else over the neurons not in W^k, else (R12: every neuron proud, P empty) over
    all. With no proud neuron this is the plain argmin of System 0. Returns int, the shape
    of d2 without ``axis``.
    """
    return select_winner_ranked(d2, radius_map(proud, radius2), winner_ranks(proud), axis)


def winner_output(u: np.ndarray, d2: np.ndarray, phi) -> np.ndarray:
    """y_j^k = u_j^k · exp(−‖x^k − w_j^k‖² / φ) of the winner (MODEL P eq. 1, 2).

    u, d2: the winner's activation potential and squared distance; phi: φ (> 0).
    Every other neuron's output is 0.
    """
    return u * np.exp(-d2 / phi)


def learn(x: np.ndarray, w: np.ndarray, eta: np.ndarray, u: np.ndarray, config: BrainConfig):
    """PI learning of the learning winner on a repulsive contact (MODEL P eq. 4, 5).

    x: (n, m) inputs; w: (n, m) the winners' weights; eta: (n,) their rates η_j; u: (n,)
    their potentials. Returns the new (w, eta, u): w ← w + η_j (x − w), then η_j ← ε η_j,
    and u ← u + η̂ (γ − u). The winner j = j^k(n, O) is chosen by :func:`select_winner`
    with radius O (``config.acceptance``).
    """
    w_new = w + eta[:, None] * (x - w)
    eta_new = config.epsilon * eta
    u_new = u + config.eta_hat * (config.gamma - u)
    return w_new, eta_new, u_new


def monotony_decay(u: np.ndarray, e: np.ndarray, config: BrainConfig) -> np.ndarray:
    """u_j^k ← u_j^k − η_m e_k u_j^k for every j, in columns with e_k > τ (MODEL P eq. 6).

    u: (..., l, q) potentials; e: (..., q) degrees of activity. The factor 1 − η_m e_k is
    kept >= 0 so a potential never turns negative. Returns the new u.
    """
    factor = np.where(e > config.tau, np.maximum(0.0, 1.0 - config.eta_m * e), 1.0)
    return u * factor[..., None, :]
