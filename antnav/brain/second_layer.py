"""The second layer's wiring: which first-layer columns RR and AR neuron k read (MODEL R21).

``own`` (default, MODEL §4): RR neuron k reads PI column k and AR neuron k reads CI column k,
12 weights each. ``both`` (the paper's §IV.B, "each establish connections with both networks
in the first layer"): each reads PI column k *and* CI column k through 12 + 12 weights, and,
since only a column's winner fires,

    s_k = y^{PI,k} · w^{PI}_k[i^{PI,k}] + y^{CI,k} · w^{CI}_k[i^{CI,k}].

On a contact onset of the repertoire's class both weight sets learn, each with its own
first-layer winner's output (R16's η_R and cap for RR, R17's η' and cap for AR).
"""

from __future__ import annotations

import numpy as np

__all__ = ["WIRINGS", "inner_product"]

WIRINGS = ("own", "both")
"""The values of ``BrainConfig.second_layer_wiring`` (MODEL R21)."""


def inner_product(y, w, y_other=None, w_other=None) -> np.ndarray:
    """s_k of a second-layer neuron from its column's first-layer winners (MODEL P eq. 7, R21).

    y, w: (..., q) the winner's output of the neuron's own repertoire (PI for RR, CI for AR)
    and the neuron's weight from that winner; y_other, w_other: the same for the other
    repertoire (wiring ``both``). Without them (``own``) s_k = y · w. A sum of two terms
    is the same in either order, so this is R21's PI term + CI term for AR too. The
    brain computes the same products fused over both repertoires.
    """
    s = np.multiply(y, w)
    if y_other is not None:
        s = s + np.multiply(y_other, w_other)
    return s
