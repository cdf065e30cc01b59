"""The brain: B independent runs of the modular neural network, stepped in lockstep (MODEL §2–9).

To keep the number of numpy calls per iteration small, the two first-layer repertoires share
arrays along a pathway axis: index 0 (``_REPULSIVE_PATH``) is the PI and, in the second layer,
RR; index 1 (``_ATTRACTIVE_PATH``) the CI and AR. The CI is a PI with no proud neuron and
u ≡ 1 (MODEL R13), so one distance, winner and output computation serves both.
One iteration runs the paper's stages in order (:meth:`Brain.step`): the identifiers, the
repertoires, the actuator, learning, the monotony module, System 2's adaptation, the innate
override. Learning and the monotony module run only on the iterations where their events
happen. A batch's per-run configs and seeds are checked in :mod:`antnav.brain.config`, the
observation checks live in :mod:`antnav.brain.observation`, what a reader sees of the
state (views, snapshot, recorder rows) in :mod:`antnav.brain.readout`.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
from numpy.lib.stride_tricks import sliding_window_view

from antnav.brain import adaptation, innate, monotony
from antnav.brain import attraction_repertoire as ar
from antnav.brain import colour_identifier as ci
from antnav.brain import proximity_identifier as pi
from antnav.brain import repulsion_repertoire as rr
from antnav.brain.actuator import Actuator
from antnav.brain.columns import (
    COLUMN_POSITIONS,
    COLUMN_SIZE,
    COLUMN_STRIDE,
    N_COLUMNS,
    N_SENSORS,
    columns_touched,
)
from antnav.brain.config import BrainConfig, ConfigError, configs_per_run, preset, seed_list
from antnav.brain.constants import Constants
from antnav.brain.observation import OBSERVATION_KEYS, ObservationError
from antnav.brain.observation import load as load_observation
from antnav.brain.readout import _ATTRACTIVE_PATH, _REPULSIVE_PATH, BrainReadout
from antnav.brain.snapshot import BrainSnapshot, StepOutputs

__all__ = ["OBSERVATION_KEYS", "Brain", "BrainSnapshot", "ObservationError", "make_brain"]

_REP, _ATT = _REPULSIVE_PATH, _ATTRACTIVE_PATH  # contact classes, in the same order
# The strided column view of step() is R11's positions 3k + i.
assert np.array_equal(
    sliding_window_view(np.arange(N_SENSORS), COLUMN_SIZE)[::COLUMN_STRIDE], COLUMN_POSITIONS
)


class Brain(BrainReadout):
    """B runs of the neural navigation system in lockstep (MODEL §2–9).

    config: the :class:`BrainConfig`, or one per run (a sequence as long as ``seeds``): runs
    of one batch may differ in every numeric constant, and share the switches, the readings
    R21–R24, l and the actuator's grid (:mod:`antnav.brain.constants`); each run steps as it
    would alone. seeds: one int per run, drawing that run's initial weights (MODEL R10).
    ``step(observation)`` returns δ in degrees, shape (B,). The other
    readings of MODEL §11 (R21 wiring, R22 quiet, R23 proud, R24 cases) are config fields;
    their defaults take the same path as before they existed.

    Internally the per-neuron arrays are laid out (l, 2, B, q) and the first-layer weights
    (m, l, 2, B, q): the inputs broadcast over the outermost neuron axis and each of the m
    components is one contiguous block, so every pass of the distance computation and of the
    winner search runs over rows of 2·B·q values; one value per column is (2, B, q). Every
    operation is elementwise across runs (or sums in a fixed order), so the layout changes
    no result. The public views and the snapshot use (B, q, l) like the contract.
    """

    def __init__(self, config: BrainConfig, seeds: Sequence[int]):
        configs, seeds = configs_per_run(config, seeds)
        # Per-run constants: scalars when the runs share them, else (B,) arrays; k1 views
        # them as (B, 1) against (B, q) arrays, k0 as (B,).
        self._k = k = Constants(configs)
        self._k0, self._k1 = k.at(None, 0), k.at(None, 1)
        self.config = k.first  # the batch-wide fields; run b's own config is configs[b]
        self.configs = tuple(configs)
        self.seeds = tuple(int(s) for s in seeds)
        self.batch = b = len(seeds)
        self.iteration = 0
        q, ll, m = N_COLUMNS, self.config.n_neurons, COLUMN_SIZE
        c = self.config
        k0, k1 = self._k0, self._k1

        self._draw_weights(configs)
        self._u = np.ones((ll, 2, b, q))  # u_j (PI); the CI has no u (≡ 1)
        self._u[:, _REPULSIVE_PATH] = k1.u0
        self._eta = np.empty((ll, 2, b, q))
        self._eta[:, _REPULSIVE_PATH] = k1.pi_eta0
        self._eta[:, _ATTRACTIVE_PATH] = k1.ci_eta0
        self._ci_m = np.empty((ll, b, q))
        self._ci_m[...] = k1.ci_m0
        self._proud = np.zeros((ll, 2, b, q), dtype=bool)  # W^k; the CI's stays empty

        self._e = np.empty((b, q))
        self._e[...] = k1.e0
        self._beta = np.empty((2, b, 1))  # β (RR), β_A (AR)
        self._beta[_REPULSIVE_PATH] = k1.beta_init
        self._beta[_ATTRACTIVE_PATH] = k1.beta_a
        phi0 = k0.phi_hat if c.adaptive_phi_theta else k0.phi
        theta0 = k0.theta_hat if c.adaptive_phi_theta else k0.theta
        self._phi = np.empty(b)
        self._phi[...] = phi0
        self._theta = np.empty(b)
        self._theta[...] = theta0
        self._neg_phi = np.empty((2, b, 1))  # −φ, −φ_C: exp(d2 / −φ) == exp(−d2 / φ)
        self._neg_phi[_ATTRACTIVE_PATH] = -k1.phi_c
        self._radii = self._ranks = None
        self._phi_theta_changed()
        self._proud_changed()

        self._clock = monotony.MonotonyClock(b, k0)
        self._quiet_no_contact = c.monotony_quiet == "no_contact"  # R22
        self._seen = c.adaptation_columns == "seen"  # R30
        # W^k grows by PI learning winners: R12b's default, or R23 under the literal reading.
        self._learners_join = c.proud_neurons and (
            c.proud_from_learning_only or c.proud_literal_complete
        )
        self._present = np.zeros((b, 2), dtype=bool)  # contacts of each class at n − 1
        self._innate = np.zeros(b)  # the current repulsive episode's innate δ

        self._obs = np.zeros((4, b, N_SENSORS))  # one (B, 67) block per observation key
        # The column inputs (R11) as a strided view of the proximity and colour blocks:
        # component i of column k is position 3k + i. step() copies it into the contiguous
        # (m, 2, B, q) array x.
        windows = sliding_window_view(self._obs[:2], m, axis=2)  # (2, B, 64, m)
        self._x_view = windows[:, :, ::COLUMN_STRIDE].transpose(3, 0, 1, 2)
        self._x = np.empty((m, 2, b, q))
        self._diff = np.empty(self._w.shape)
        self._d2 = np.empty(self._w.shape[1:])
        self._keys = np.empty(self._d2.shape, dtype=np.uint64)  # eq. (3)'s ranked distances
        self._inside = np.empty(self._radii.shape, dtype=bool)
        self._base = np.arange(2 * b * q).reshape(2, b, q)
        self._actuator = Actuator(configs)
        # O² per run, squared as a Python float like a batch of equals does.
        if "acceptance" in k.varying:
            self._acceptance2 = np.array([[cfg.acceptance**2] for cfg in configs])  # (B, 1)
        else:
            self._acceptance2 = c.acceptance**2
        self._no_event = np.zeros(b, dtype=bool)
        self._no_event.setflags(write=False)
        self.monotony_event = self._no_event
        self._last = None
        # The last adaptation (eq. 11-12): its case (adaptation.CASE_*) and the PI winner
        # values it compared, (B,) and (B, q); None before the first one.
        self.adaptation_case = self.adaptation_values = None
        # Second-layer weights change only on learning and monotony events: snapshots
        # share one read-only copy until they do (every write to _w2 bumps the version).
        self._w2_version = 0
        self._w2_copies: tuple[int, np.ndarray, np.ndarray] | None = None

    def _draw_weights(self, configs) -> None:
        """The initial weights, per run from its own seed (MODEL R10)."""
        b, q, ll, m = self.batch, N_COLUMNS, self.config.n_neurons, COLUMN_SIZE
        c = self.config
        # Drawn in the contract's (q, l) order so a run's weights do not depend on the
        # internal layout.
        self._w = np.empty((m, ll, 2, b, q))  # first-layer weights: PI, CI
        self._w2 = np.empty((ll, 2, b, q))  # second-layer weights: RR, AR
        # R21 "both": the crossed weights, indexed by their first-layer source like _w, so
        # one gather at the winners serves both: [:, _REPULSIVE_PATH] AR's from the PI,
        # [:, _ATTRACTIVE_PATH] RR's from the CI.
        self._both = c.second_layer_wiring == "both"
        self._w2x = np.empty((ll, 2, b, q)) if self._both else None
        for i, seed in enumerate(self.seeds):
            c = configs[i]
            rng = np.random.default_rng(seed)
            self._w[:, :, _REPULSIVE_PATH, i] = rng.uniform(0.0, c.pi_weight_high, (q, ll, m)).T
            self._w[:, :, _ATTRACTIVE_PATH, i] = rng.uniform(0.0, c.ci_weight_high, (q, ll, m)).T
            self._w2[:, _REPULSIVE_PATH, i] = rng.uniform(0.0, c.rr_weight_high, (q, ll)).T
            self._w2[:, _ATTRACTIVE_PATH, i] = rng.uniform(0.0, c.ar_weight_high, (q, ll)).T
            if self._both:
                # Drawn after the default's draws: the other weights are the same either way.
                self._w2x[:, _ATTRACTIVE_PATH, i] = rng.uniform(0.0, c.rr_weight_high, (q, ll)).T
                self._w2x[:, _REPULSIVE_PATH, i] = rng.uniform(0.0, c.ar_weight_high, (q, ll)).T

    # --- one iteration ---------------------------------------------------------------------

    def step(self, observation: Mapping[str, np.ndarray]) -> np.ndarray:
        """One iteration of the brain for every run (MODEL §9 step 3). Returns δ (B,) degrees.

        observation: mapping with ``proximity``, ``colour``, ``contact_repulsive``,
        ``contact_attractive``, each (B, 67) (or (67,) when B = 1), values in [0, 1], the
        contact flags 0 or 1.
        """
        c = self.config
        obs = load_observation(observation, self._obs)
        # (m, 2, B, q): the column inputs of PI and CI (R11).
        x = self._x
        np.copyto(x, self._x_view)
        d2, win, flat, match, y1 = self._identifiers(x)
        y2 = self._repertoires(x, y1, flat)
        # Actuator (R18), voters in the contract's (B, 2, q) order.
        delta = self._actuator.adjust(y2.transpose(1, 0, 2))

        # Contact onsets (R7, R19) and learning (§3-4), only where they happen.
        present = np.logical_or.reduce(obs[2:], axis=-1).T  # (B, 2)
        onset = innate.contact_onsets(present, self._present)
        self._present = present
        learned = bool(np.logical_or.reduce(onset, axis=None))
        if learned:
            self._learn(obs, x, d2, win, y1, onset)

        # Degree of activity (eq. 8), β (R15), monotony (§6), System 2's φ, Θ (eq. 11-12).
        if c.degree_of_activity:
            self._e = rr.activity_update(self._e, y2[_REPULSIVE_PATH], self._k1)
        if c.beta_dynamics:
            self._beta[_REPULSIVE_PATH] = rr.relax_beta(self._beta[_REPULSIVE_PATH], self._k1)
        if c.monotony:
            self.monotony_event = self._monotony_tick(present, onset, learned)
        if c.adaptive_phi_theta:
            self._adapt(x, match, y1)
        # Literal eq. (3) (R12b off): every reasoning winner joins W^k (and, under R23,
        # the learning winners already joined in _learn).
        if c.proud_neurons and not c.proud_from_learning_only:
            self._proud.reshape(-1)[flat[_REPULSIVE_PATH]] = True
            self._proud_changed()

        # Innate override while a repulsive contact lasts (R19).
        if learned and onset[:, _REP].any():
            runs = onset[:, _REP]
            turn = self._k0.innate_delta
            if np.ndim(turn):
                turn = turn[runs]
            self._innate[runs] = innate.innate_turn(obs[2, runs], obs[0, runs], turn)
        delta = np.where(present[:, _REP], self._innate, delta)

        self._last = StepOutputs(win, y1, y2, onset, self.monotony_event)
        self.iteration += 1
        return delta

    def _identifiers(self, x: np.ndarray) -> tuple:
        """First layer: PI (eq. 1-3) and CI (R13) winners and outputs of the inputs x.

        Returns (d2, win, flat, match, y1): squared distances (l, 2, B, q), winners
        (2, B, q), their indices into the flat (l, 2, B, q) arrays, exp(−d2/φ) of the
        winners and their outputs y = u · match, each (2, B, q). With no proud neuron the
        ranks are all equal and eq. (3) is the plain argmin; the CI is always so.
        """
        d2 = pi.squared_distances_by_component(x, self._w, self._diff, self._d2)  # (l, 2, B, q)
        if self.config.proud_neurons:
            # pi.select_winner_ranked with out= buffers; the CI has no proud neuron, so its
            # keys are its distances plus one constant rank and skip the radius test.
            bits = d2.view(np.uint64)
            keys = np.add(bits, self._ranks, out=self._keys)
            inside = np.less(d2[:, _REPULSIVE_PATH], self._radii, out=self._inside)
            np.copyto(keys[:, _REPULSIVE_PATH], bits[:, _REPULSIVE_PATH], where=inside)
            win = pi.first_argmin(keys)
        else:
            win = pi.first_argmin(d2)
        flat = win * win.size  # (2, B, q) indices into the flat (l, 2, B, q) arrays
        flat += self._base
        match = np.exp(d2.reshape(-1)[flat] / self._neg_phi)
        y1 = self._u.reshape(-1)[flat] * match
        return d2, win, flat, match, y1

    def _repertoires(self, x: np.ndarray, y1: np.ndarray, flat: np.ndarray) -> np.ndarray:
        """Second layer: RR (eq. 7) and AR (R17) outputs (2, B, q) of the first layer's y1.

        Under R21 "both" each also reads the other repertoire's winner
        (second_layer.inner_product, fused).
        """
        s = y1 * self._w2.reshape(-1)[flat]
        if self._both:
            s += (y1 * self._w2x.reshape(-1)[flat])[::-1]
        y2 = rr.output(s, self._beta, self._k1.alpha)
        # AR: clip(α (s − β_A), 0, 1), eq. 7's form with β_A, and 0 for a column that sees
        # no colour (R17; attraction_repertoire.output and sees_colour compute the same
        # unfused: colour codes are >= 0, so "some code non-zero" is their logical or).
        y2[_ATTRACTIVE_PATH] *= np.logical_or.reduce(x[:, _ATTRACTIVE_PATH], axis=0)
        return y2

    def _monotony_tick(self, present: np.ndarray, onset: np.ndarray, learned: bool) -> np.ndarray:
        """Monotony module (§6, eq. 6, 9, 10): count this iteration, act on its events.

        present, onset: (B, 2) contacts and contact onsets; learned: whether any onset.
        Returns the (B,) bool monotony events of this iteration.
        """
        if self._quiet_no_contact:  # R22: every iteration in contact restarts the count
            restart = present.any(axis=1) if present.any() else None
        else:
            restart = onset.any(axis=1) if learned else None
        event = self._clock.tick(self.iteration, restart)
        if event is None or not event.any():
            return self._no_event
        self._monotony(event)
        return event

    def _adapt(self, x: np.ndarray, match: np.ndarray, y1: np.ndarray) -> None:
        """System 2: adaptive φ and Θ (eq. 11-12, R20) in the runs due this iteration.

        δ_T per run: the runs due adapt from their PI winners' outputs y1 (or matches,
        R20), the others keep φ, Θ.
        """
        due = self.iteration % self._k0.delta_t == 0  # a bool, or (B,) bool per run
        if not np.any(due):
            return
        c = self.config
        values = match[_REPULSIVE_PATH] if c.adaptation_compares_match else y1[_REPULSIVE_PATH]
        # R30 "seen": a column sees something when one of its distance inputs is > 0
        seen = np.logical_or.reduce(x[:, _REPULSIVE_PATH], axis=0) if self._seen else None
        phi, theta, case = adaptation.adapt(self._phi, self._theta, values, self._k0, seen)
        if np.ndim(due) and not due.all():
            phi = np.where(due, phi, self._phi)
            theta = np.where(due, theta, self._theta)
        self._phi, self._theta, self.adaptation_case = phi, theta, case
        self.adaptation_values = values  # read by antnav.brain.state_summary
        self._phi_theta_changed()

    # --- events ----------------------------------------------------------------------------

    def _learn(self, obs, x, d2, win, y1, onset) -> None:
        """The learning of §3–4 for every contact onset, in the columns holding the contacts.

        Repulsive onset: PI learning (eq. 4-5) and RR Hebbian learning (R16); any onset: CI
        learning (R14); attractive onset: AR Hebbian learning (R17). Under R21 "both" the
        crossed weights learn too (:meth:`_learn_crossed`). A PI learning winner joins W^k
        under R12b's default and, under the literal reading, with ``proud_literal_complete``
        (MODEL R23).
        """
        c = self.config
        k = self._k
        touched = columns_touched(obs[2:]) & onset.T[:, :, None]  # (2, B, q), R11
        rep_cols = touched[_REP]
        # Weights are gathered as (m, n) and handed to the repertoires as (n, m).
        if rep_cols.any():
            bi, ki = np.nonzero(rep_cols)
            d2_k = d2[:, _REPULSIVE_PATH, bi, ki].T  # (n, l): the touched columns only
            if c.proud_neurons:
                radius2 = self._acceptance2
                if np.ndim(radius2):
                    radius2 = radius2[bi]
                j = pi.select_winner(d2_k, self._proud[:, _REPULSIVE_PATH, bi, ki].T, radius2)
            else:
                j = d2_k.argmin(axis=1)
            xs = x[:, _REPULSIVE_PATH, bi, ki].T
            at = (j, _REPULSIVE_PATH, bi, ki)
            w_at = (slice(None), *at)
            kb = k.at(bi)
            w_new, eta_new, u_new = pi.learn(xs, self._w[w_at].T, self._eta[at], self._u[at], kb)
            self._w[w_at] = w_new.T
            self._eta[at] = eta_new
            self._u[at] = u_new
            if self._learners_join:
                self._proud[at] = True
                now_proud = np.ones(len(bi), dtype=bool)
                self._radii[j, bi, ki] = pi.radius_map(now_proud, self._theta2[bi, 0])
                self._ranks[at] = pi.winner_ranks(now_proud)
            y_new = pi.winner_output(u_new, pi.squared_distances(xs, w_new), self._phi[bi])
            self._w2[at] = rr.hebbian(self._w2[at], y_new, kb)
            self._w2_version += 1

        ci_cols = rep_cols | touched[_ATT]
        if ci_cols.any():
            bi, ki = np.nonzero(ci_cols)
            j = win[_ATTRACTIVE_PATH, bi, ki]
            xs = x[:, _ATTRACTIVE_PATH, bi, ki].T
            at = (j, _ATTRACTIVE_PATH, bi, ki)
            w_at = (slice(None), *at)
            w_new, eta_new, m_new = ci.learn(
                xs, self._w[w_at].T, self._eta[at], self._ci_m[j, bi, ki]
            )
            self._w[w_at] = w_new.T
            self._eta[at] = eta_new
            self._ci_m[j, bi, ki] = m_new
            att = touched[_ATT, bi, ki]
            if att.any():
                self._hebbian_from_ci(self._w2, ar.hebbian, att, xs, w_new, j, bi, ki)
                self._w2_version += 1
            if self._both:
                self._learn_crossed(xs, w_new, j, bi, ki, touched, win, y1)

    def _learn_crossed(self, xs, w_ci, j_ci, bi, ki, touched, win, y1) -> None:
        """R21 "both": each second-layer neuron's weights from the other repertoire learn.

        xs, w_ci, j_ci: the CI inputs, updated weights and learning winners of the columns
        (bi, ki) the CI learned in (R14). Repulsive onset: RR's CI weight of the CI learning
        winner grows by η_R · y^CI (its output after the CI update; R16's rate and cap).
        Attractive onset: AR's PI weight grows by η' · y^PI (R17's rate and cap) for the PI
        reasoning winner with this iteration's output, since the PI does not learn on an
        attractive contact.
        """
        rep = touched[_REP, bi, ki]
        if rep.any():
            self._hebbian_from_ci(self._w2x, rr.hebbian, rep, xs, w_ci, j_ci, bi, ki)
        att = touched[_ATT, bi, ki]
        if att.any():
            ba, ka = bi[att], ki[att]
            at = (win[_REPULSIVE_PATH, ba, ka], _REPULSIVE_PATH, ba, ka)
            self._w2x[at] = ar.hebbian(self._w2x[at], y1[_REPULSIVE_PATH, ba, ka], self._k.at(ba))

    def _hebbian_from_ci(self, weights, rule, rows, xs, w_ci, j_ci, bi, ki) -> None:
        """Hebbian learning (``rule``: R16's rr.hebbian or R17's ar.hebbian) of the
        second-layer ``weights`` from the CI learning winners j_ci, at the columns
        (bi, ki)[rows], driven by their CI output after the CI update (R14)."""
        at = (j_ci[rows], _ATTRACTIVE_PATH, bi[rows], ki[rows])
        k = self._k.at(bi[rows])
        y_new = ci.output(pi.squared_distances(xs[rows], w_ci[rows]), k)
        weights[at] = rule(weights[at], y_new, k)

    def _monotony(self, event: np.ndarray) -> None:
        """A monotony event in the runs ``event`` (MODEL §6, P eq. 6, 9, 10)."""
        c = self.config
        kc = self._k.at(event, 1)  # (runs, 1) against the (runs, q) degrees of activity
        e = self._e[event]
        # The repertoires take (n, l, q); the state is (l, n, q) for these runs.
        u = self._u[:, _REPULSIVE_PATH, event].swapaxes(0, 1)
        self._u[:, _REPULSIVE_PATH, event] = pi.monotony_decay(u, e, kc).swapaxes(0, 1)
        w2 = self._w2[:, _REPULSIVE_PATH, event].swapaxes(0, 1)
        self._w2[:, _REPULSIVE_PATH, event] = rr.monotony_decay(w2, e, kc).swapaxes(0, 1)
        self._w2_version += 1
        if self._both:  # eq. (9) decays all of RR neuron k's weights, its CI ones too (R21)
            w2 = self._w2x[:, _ATTRACTIVE_PATH, event].swapaxes(0, 1)
            self._w2x[:, _ATTRACTIVE_PATH, event] = rr.monotony_decay(w2, e, kc).swapaxes(0, 1)
        if c.beta_dynamics:
            self._beta[_REPULSIVE_PATH, event] = kc.beta1

    def _monotony_count(self) -> np.ndarray:
        """(B,) quiet iterations counted by the monotony module (0 when it is switched off)."""
        if not self.config.monotony:
            return np.zeros(self.batch, dtype=np.int64)
        return self._clock.count(self.iteration - 1)

    def _phi_theta_changed(self) -> None:
        self._neg_phi[_REPULSIVE_PATH, :, 0] = -self._phi
        self._theta2 = (self._theta * self._theta)[:, None]  # (B, 1)
        if self._radii is not None:
            self._radii = pi.radius_map(self._proud[:, _REPULSIVE_PATH], self._theta2)

    def _proud_changed(self) -> None:
        # Ranks over both repertoires: the CI's empty proud set gives equal ranks, so the one
        # ranked search is the CI's plain argmin too. Radii (l, B, q) for the PI only.
        self._radii = pi.radius_map(self._proud[:, _REPULSIVE_PATH], self._theta2)
        self._ranks = pi.winner_ranks(self._proud)


def make_brain(
    system: str = "system2",
    batch: int | None = None,
    seeds: Sequence[int] | None = None,
    **overrides,
) -> Brain:
    """Build B runs of the paper's neural navigation system, stepped in lockstep (MODEL §8).

    numpy only: the brain sees sensor arrays, never MuJoCo (MODEL §2–8).

    Arguments:
        system: ``"system0"`` (the earlier baseline: plain winner-take-all, fixed β, no
            monotony), ``"system1"`` (proud neurons, degree of activity, β dynamics, the
            monotony module) or ``"system2"`` (System 1 plus adaptive φ and Θ).
        batch: B, the number of runs (default: ``len(seeds)``, or 1).
        seeds: one non-negative int per run; seed s draws that run's initial weights
            (MODEL R10), so a run's result does not depend on B or on its place in the
            batch. Default 0 … B−1.
        **overrides: :class:`~antnav.brain.config.BrainConfig` fields (e.g. ``phi_hat=0.3``,
            ``lambda0=40``); an unknown name or a value out of bounds raises ``ConfigError``
            naming the field.

    Returns:
        A :class:`Brain`. ``brain.step(observation)`` runs one iteration (MODEL §9 step 3)
        and returns δ, shape (B,) float64, in degrees (positive turns left), within
        [−15, 15] with the default ``innate_delta`` (the world clips to it anyway). The
        observation is a mapping with the keys ``proximity``, ``colour``,
        ``contact_repulsive`` and ``contact_attractive`` (:data:`OBSERVATION_KEYS`), each
        (B, 67) (or (67,) when B = 1) with values in [0, 1], the contacts 0 or 1: exactly
        what :func:`antnav.make_env`'s observations hold (other keys are ignored). Bad
        shapes or values raise ``ObservationError``. ``brain.monotony_event`` (B,) bool
        tells which runs had a monotony event this step; ``brain.snapshot()`` copies the
        whole state (weights, β, φ, Θ, ...).

    Example:
        >>> import numpy as np
        >>> import antnav
        >>> brain = antnav.make_brain("system2", seeds=[1, 2])
        >>> nothing = np.zeros((2, 67))
        >>> observation = dict.fromkeys(antnav.brain.OBSERVATION_KEYS, nothing)
        >>> brain.step(observation).shape
        (2,)

        With the world (one run):

        >>> env = antnav.make_env("empty", iterations=20)
        >>> brain = antnav.make_brain("system2", seeds=[1])
        >>> timestep = env.reset()
        >>> while not timestep.last():
        ...     timestep = env.step(brain.step(timestep.observation))
    """
    if batch is not None and (isinstance(batch, bool) or not isinstance(batch, int) or batch < 1):
        raise ConfigError(f"batch = {batch!r}: must be a positive integer", key="batch")
    if seeds is None:
        seeds = list(range(1 if batch is None else batch))
    else:
        seeds = seed_list(seeds)
        if batch is not None and batch != len(seeds):
            raise ConfigError(
                f"batch = {batch!r} but {len(seeds)} seeds given; need one per run", key="batch"
            )
    return Brain(preset(system, **overrides), seeds)
