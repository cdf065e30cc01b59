"""A reference brain: one run, unbatched, built only from the brain's module functions.

It reads as MODEL §2–9 does, one equation per line, in the contract's (q, l) layout (column k,
neuron j), and calls nothing of :mod:`antnav.brain.brain`: every value comes from the
modules named after the paper's concepts (proximity and colour identifiers, repulsion and
attraction repertoires, actuator, innate repertoires, monotony module, System 2's
adaptation). ``test_reference_brain.py`` proves it equal to the fused, batched
``Brain.step`` bit for bit, so those modules are the code that runs.

The monotony clock is written out here as a plain count of quiet iterations (MODEL P §6)
rather than reusing :class:`antnav.brain.monotony.MonotonyClock`, whose event-skipping
bookkeeping is part of what is checked.
"""

from __future__ import annotations

import numpy as np

from antnav.brain import adaptation, innate, monotony
from antnav.brain import attraction_repertoire as ar
from antnav.brain import colour_identifier as ci
from antnav.brain import proximity_identifier as pi
from antnav.brain import repulsion_repertoire as rr
from antnav.brain.actuator import Actuator
from antnav.brain.columns import COLUMN_POSITIONS, N_COLUMNS, columns_touched
from antnav.brain.config import BrainConfig


class ReferenceBrain:
    """One run of the navigation system (MODEL §2–9), state in the contract's (q, l) order."""

    def __init__(self, config: BrainConfig, seed: int):
        c = self.config = config
        q, ll, m = N_COLUMNS, c.n_neurons, COLUMN_POSITIONS.shape[1]
        # Initial weights from the run's seed, in this order (MODEL R10).
        rng = np.random.default_rng(seed)
        self.w_pi = rng.uniform(0.0, c.pi_weight_high, (q, ll, m))
        self.w_ci = rng.uniform(0.0, c.ci_weight_high, (q, ll, m))
        self.w_rr = rng.uniform(0.0, c.rr_weight_high, (q, ll))
        self.w_ar = rng.uniform(0.0, c.ar_weight_high, (q, ll))
        self.u = np.full((q, ll), c.u0)  # u_j^k (eq. 1)
        self.eta_pi = np.full((q, ll), c.pi_eta0)  # η_j (eq. 4)
        self.eta_ci = np.full((q, ll), c.ci_eta0)  # η_j of the CI (R14)
        self.m_ci = np.full((q, ll), c.ci_m0)  # m_j (R14)
        self.proud = np.zeros((q, ll), dtype=bool)  # W^k (eq. 3)
        self.e = np.full(q, c.e0)  # e_k (eq. 8)
        self.beta = c.beta_init  # β (eq. 7)
        self.phi = c.phi_hat if c.adaptive_phi_theta else c.phi  # φ (eq. 2, 11)
        self.theta = c.theta_hat if c.adaptive_phi_theta else c.theta  # Θ (eq. 3, 12)
        self.lam = c.lambda0  # λ (§6)
        self.quiet = 0  # iterations in a row with no contact onset (§6)
        self.present = np.zeros(2, dtype=bool)  # contacts (repulsive, attractive) at n − 1
        self.innate_delta = 0.0  # the current repulsive episode's innate δ (R19)
        self.actuator = Actuator(c)
        self.n = 0
        self.last: dict = {}

    def step(self, obs) -> float:
        """One iteration (MODEL §9 step 3): δ in degrees."""
        c = self.config
        cols = np.arange(N_COLUMNS)
        x_pi = obs["proximity"][COLUMN_POSITIONS]  # (q, m), R11
        x_ci = obs["colour"][COLUMN_POSITIONS]

        # PI reasoning: the winner of eq. (3), its output y = u · exp(−‖x − w‖² / φ) (eq. 1-2).
        d2_pi = pi.squared_distances(x_pi[:, None, :], self.w_pi)  # (q, l)
        if c.proud_neurons:
            win_pi = pi.select_winner(d2_pi, self.proud, self.theta * self.theta)
        else:
            win_pi = d2_pi.argmin(axis=1)
        y_pi = pi.winner_output(self.u[cols, win_pi], d2_pi[cols, win_pi], self.phi)
        match_pi = pi.winner_output(1.0, d2_pi[cols, win_pi], self.phi)

        # CI reasoning: no proud neuron, y = exp(−‖x − w‖² / φ_C) (R13).
        d2_ci = pi.squared_distances(x_ci[:, None, :], self.w_ci)
        win_ci = pi.select_winner(d2_ci, np.zeros_like(self.proud), 0.0)
        y_ci = ci.output(d2_ci[cols, win_ci], c)

        # Second layer: RR (eq. 7) and AR (R17), then the actuator (R18).
        y_rr = rr.output(y_pi * self.w_rr[cols, win_pi], self.beta, c.alpha)
        sees = ar.sees_colour(obs["colour"][None])[0]
        y_ar = ar.output(y_ci * self.w_ar[cols, win_ci], sees, c)
        votes = self.actuator.votes(np.stack([y_rr, y_ar])[None])
        delta = float(self.actuator.choose(votes)[0])

        # Contact onsets (R7, R19) and the learning they trigger (§3-4).
        contacts = np.stack([obs["contact_repulsive"], obs["contact_attractive"]])
        present = contacts.any(axis=1)
        onset = innate.contact_onsets(present, self.present)
        self.present = present
        touched = columns_touched(contacts) & onset[:, None]  # (2, q)
        for k in np.flatnonzero(touched[0]):  # repulsive: PI (eq. 4-5), RR Hebbian (R16)
            if c.proud_neurons:
                j = int(pi.select_winner(d2_pi[k], self.proud[k], c.acceptance**2))
            else:
                j = int(d2_pi[k].argmin())
            at = (k, [j])  # one learning winner: the module's (n, m) with n = 1
            w, eta, u = pi.learn(x_pi[k][None], self.w_pi[at], self.eta_pi[at], self.u[at], c)
            self.w_pi[at], self.eta_pi[at], self.u[at] = w, eta, u
            if c.proud_neurons and c.proud_from_learning_only:
                self.proud[k, j] = True
            y = pi.winner_output(u, pi.squared_distances(x_pi[k][None], w), self.phi)
            self.w_rr[at] = rr.hebbian(self.w_rr[at], y, c)
        for k in np.flatnonzero(touched[0] | touched[1]):  # any contact: CI (R14)
            at = (k, [win_ci[k]])  # the CI's reasoning winner learns
            w, eta, m = ci.learn(x_ci[k][None], self.w_ci[at], self.eta_ci[at], self.m_ci[at])
            self.w_ci[at], self.eta_ci[at], self.m_ci[at] = w, eta, m
            if touched[1, k]:  # attractive: AR Hebbian (R17)
                y = ci.output(pi.squared_distances(x_ci[k][None], w), c)
                self.w_ar[at] = ar.hebbian(self.w_ar[at], y, c)

        # Degree of activity (eq. 8), β relaxation (R15).
        if c.degree_of_activity:
            self.e = rr.activity_update(self.e, y_rr, c)
        if c.beta_dynamics:
            self.beta = rr.relax_beta(self.beta, c)

        # Monotony module (§6): λ quiet iterations make an event (eq. 6, 9, 10).
        event = False
        if c.monotony:
            self.quiet = 0 if onset.any() else self.quiet + 1
            if self.quiet >= self.lam:
                event = True
                self.quiet = 0
                self.lam = float(monotony.grow_lambda(np.array(self.lam), c))
                self.u = pi.monotony_decay(self.u.T, self.e, c).T
                self.w_rr = rr.monotony_decay(self.w_rr.T, self.e, c).T
                if c.beta_dynamics:
                    self.beta = c.beta1

        # System 2: φ and Θ every δ_T iterations (eq. 11-12, R20).
        if c.adaptive_phi_theta and self.n % c.delta_t == 0:
            values = match_pi if c.adaptation_compares_match else y_pi
            phi, theta, _ = adaptation.adapt(
                np.array([self.phi]), np.array([self.theta]), values[None], c
            )
            self.phi, self.theta = float(phi[0]), float(theta[0])

        # Literal eq. (3) (R12b off): every reasoning winner joins W^k.
        if c.proud_neurons and not c.proud_from_learning_only:
            self.proud[cols, win_pi] = True

        # The innate repertoire overrides while a repulsive contact lasts (R19).
        if onset[0]:
            turn = innate.innate_turn(contacts[0][None], obs["proximity"][None], c.innate_delta)
            self.innate_delta = float(turn[0])
        if present[0]:
            delta = self.innate_delta

        self.last = dict(
            pi_winner=win_pi,
            pi_output=y_pi,
            ci_winner=win_ci,
            ci_output=y_ci,
            rr_output=y_rr,
            ar_output=y_ar,
            activity=self.e.copy(),
            beta=self.beta,
            phi=self.phi,
            theta=self.theta,
            lam=self.lam,
            monotony_count=self.quiet if c.monotony else 0,
            monotony_event=event,
            repulsive_learning=bool(onset[0]),
            attractive_learning=bool(onset[1]),
        )
        self.n += 1
        return delta

    def state_arrays(self) -> dict[str, np.ndarray]:
        """The state under :meth:`antnav.brain.Brain.state_arrays`'s names, for one run."""
        return dict(
            pi_weights=self.w_pi,
            ci_weights=self.w_ci,
            rr_weights=self.w_rr,
            ar_weights=self.w_ar,
            pi_potential=self.u,
            pi_rate=self.eta_pi,
            ci_rate=self.eta_ci,
            ci_uses=self.m_ci,
            proud=self.proud,
            activity=self.e,
            beta=np.array(self.beta),
            phi=np.array(self.phi),
            theta=np.array(self.theta),
            lam=np.array(self.lam),
            monotony_count=np.array(self.quiet if self.config.monotony else 0),
            innate=np.array(self.innate_delta),
        )
