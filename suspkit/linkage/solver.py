"""Closed-loop position solver on Pinocchio: Newton on the loop-closure
residual with Pinocchio's constraint Jacobian, driven by wheel travel and rack
displacement, continued (predictor-corrector) along a path.

Inputs: ``travel_mm`` = wheel-center z relative to its design value, along body
z (+ = bump); ``rack_mm`` = rack displacement along +y (steered corners).

The square system solved at each state stacks the 3-D loop residuals, the
travel driver row and (steered) the rack driver row. At convergence its
Jacobian gives the exact tangent dq/d(travel) and dq/d(rack), from which every
first-order quantity (instant centers, motion ratios) follows without finite
differences. A state that does not converge, or whose Jacobian becomes singular
or changes sign (a link fully stretched, a rocker past center), raises
:class:`~suspkit.errors.LinkageLockupError` naming where.
"""

from __future__ import annotations

import functools
import math

import numpy as np
import pinocchio as pin
from scipy.linalg.lapack import dgecon, dgesv

from suspkit.errors import LinkageLockupError, SuspkitInputError
from suspkit.hardpoints import Corner
from suspkit.linkage import kernel
from suspkit.linkage.model import PinocchioLinkage, assemble, same_structure, update_geometry
from suspkit.linkage.motion import (
    Continuation,
    Motion,
    PointLayout,
    State,
    evaluate_motion,
    point_layout,
)
from suspkit.linkage.topology import CHASSIS, Topology, build_topology

TOLERANCE_MM = 1e-10          # max |residual| of a converged state (spec: < 1e-9 mm)
_TOLERANCE2 = TOLERANCE_MM ** 2
MAX_ITERATIONS = 12
MAX_STEP_MM = 5.0             # continuation step (travel or rack)
MIN_STEP_MM = 1e-3            # below this a failing step is a lock-up
HISTORY = 3                   # previous states the predictor may fit
SINGULAR_RATIO = 1e-7         # det J / det J_design below this: singular (or sign flipped)


def _collinear(a: tuple[float, float], b: tuple[float, float]) -> bool:
    """Two input steps point the same way (within about 2.5 deg)."""
    return a[0] * b[0] + a[1] * b[1] > 0.999 * math.hypot(a[0], a[1]) * math.hypot(b[0], b[1])


@functools.lru_cache(maxsize=1024)
def _predictor_weights(step: tuple[float, float], reaches: tuple[tuple[float, float], ...]
                       ) -> tuple[float, ...] | None:
    """Weights of the predictor q(h) = w_0 q + sum_i w_i q_i + w_last h dq/dsigma
    for an input step of length h from the held state q, the previous states
    q_i (newest first) reached by the input steps ``reaches`` (the held
    state's first). Along a straight path through two or three previous states
    at comparable spacings this is the polynomial in configuration coordinates
    through them with the held state's exact tangent (cubic or quartic: error
    O(h^4) or O(h^5)); None when fewer than two previous states qualify (the
    caller takes the tangent step alone).

    With sigma_i < 0 the previous states' positions along the step,
    q(sigma) = q + sigma dq/dsigma + sigma^2 r(sigma), r interpolating
    (q_i - q - sigma_i dq/dsigma) / sigma_i^2 at them, so q(h) = q (1 - sum c_i)
    + sum c_i q_i + (1 - sum c_i sigma_i / h) h dq/dsigma with
    c_i = h^2 L_i(h) / sigma_i^2 (L_i: the Lagrange basis on the sigma_i)."""
    h = math.hypot(*step)
    if h == 0.0:
        return None
    sigmas = []
    sigma, later, previous = 0.0, step, None
    for reach in reaches:
        n = math.hypot(*reach)
        # only trusted across comparable spacings on one straight line
        comparable = h < 4.0 * n if previous is None else 0.25 * n < previous < 4.0 * n
        if not (n > MIN_STEP_MM and comparable and _collinear(later, reach)):
            break
        sigma -= n
        sigmas.append(sigma)
        later, previous = reach, n
    if len(sigmas) < 2:
        return None
    weights = [1.0]
    along = 1.0
    for i, s_i in enumerate(sigmas):
        c = h * h / (s_i * s_i)
        for j, s_j in enumerate(sigmas):
            if j != i:
                c *= (h - s_j) / (s_i - s_j)
        weights[0] -= c
        weights.append(c)
        along -= c * s_i / h
    weights.append(along)
    return tuple(weights)


class Linkage:
    """One corner solved as a closed loop: the Pinocchio model of its
    topology, solved by Newton on the loop-closure system with the compiled
    kinematics of that model (:mod:`suspkit.linkage.kernel`, checked against
    Pinocchio's own in tests/test_kernel.py).

    :meth:`solve_path` is the one solve: a function of its inputs and of the
    explicit warm start ``start`` (a previous :class:`Motion` or :class:`State`
    of this linkage; None = the design pose). It walks from the start in steps
    of at most ``MAX_STEP_MM``. The buffers held here are scratch, overwritten
    by every solve.
    """

    def __init__(self, corner: Corner):
        self.corner = corner
        self.topology: Topology = build_topology(corner)
        self.pin: PinocchioLinkage = assemble(self.topology)
        model = self.pin.model
        self._model = model
        self.nv = model.nv
        carriers = set(self.topology.point_body.values()) | {"upright"}
        # moving bodies that carry a hardpoint (two-force links carry none of their own)
        self.bodies = [spec.body for spec in self.topology.joints if spec.body in carriers]
        self._n_loop_rows = 3 * len(self.topology.loops)
        self._rack_v = self._rack_q = None
        n_rows = self._n_loop_rows + 1
        if self.topology.rack_body is not None:
            jid = self.pin.joint_id[self.topology.rack_body]
            self._rack_v = model.idx_vs[jid]
            self._rack_q = model.idx_qs[jid]
            n_rows += 1
        if n_rows != self.nv:
            raise SuspkitInputError(
                f"linkage has {self.nv} joint freedoms but {n_rows} equations "
                f"(internal topology error for type {corner.type})", source=corner.source)
        # the kernel's view of the model: joints in model order (ids 1..J), index -1
        # for the chassis; the geometry arrays follow in _set_design
        joints, loops = self.topology.joints, self.topology.loops
        index = {spec.body: k for k, spec in enumerate(joints)} | {CHASSIS: -1}
        ids = [self.pin.joint_id[spec.body] for spec in joints]
        if ids != list(range(1, len(joints) + 1)):
            raise RuntimeError("joint ids out of topology order")
        as_int = lambda values: np.array(values, dtype=np.int64)  # noqa: E731
        self._structure = (
            as_int([kernel.KINDS[spec.kind] for spec in joints]),
            as_int([index[spec.parent] for spec in joints]),
            as_int([model.idx_qs[j] for j in ids]), as_int([model.idx_vs[j] for j in ids]),
            as_int([model.nvs[j] for j in ids]))
        self._loop_bodies = (as_int([index[lp.body_a] for lp in loops]),
                             as_int([index[lp.body_b] for lp in loops]))
        self._upright = index["upright"]
        self._racks = (-1 if self._rack_q is None else self._rack_q,
                       -1 if self._rack_v is None else self._rack_v)
        self._body_rows = as_int([index[body] for body in self.bodies])
        n_joints = len(joints)
        self._rotation = np.zeros((n_joints, 3, 3))
        self._translation = np.zeros((n_joints, 3))
        self._jac = np.zeros((6, self.nv))
        self._A = np.zeros((self.nv, self.nv))
        self._minus_r = np.zeros(self.nv)
        self._work = np.zeros((self.nv, self.nv + 2))
        self._identity_piv = np.arange(self.nv, dtype=np.int32)  # scipy: 0-based
        self._step_buf = np.zeros(2)
        self._rhs = np.zeros((self.nv, 2))
        self._rhs[self._n_loop_rows, 0] = 1.0
        if self._rack_v is not None:
            self._rhs[self.nv - 1, 1] = 1.0
        self._set_design()

    def _set_design(self) -> None:
        """The geometry-dependent state of ``self.corner``: the kernel's
        geometry arrays, det J_design (checked) and the design continuation."""
        corner, origin = self.corner, self.pin.origin_mm
        joints, loops = self.topology.joints, self.topology.loops
        axes = np.zeros((len(joints), 2, 3))
        for k, spec in enumerate(joints):
            if spec.axes:
                axes[k, :len(spec.axes)] = spec.axes
        geometry = (
            np.array([spec.origin_mm - origin[spec.parent] for spec in joints]), axes,
            *self._loop_bodies,
            np.array([lp.position_mm - origin[lp.body_a] for lp in loops]),
            np.array([lp.position_mm - origin[lp.body_b] for lp in loops]),
            self._upright, corner.wheel_center_mm - origin["upright"],
            float(corner.wheel_center_mm[2]), *self._racks)
        self._kernel = (*self._structure, *geometry)
        self.layout: PointLayout = point_layout(self)
        tangent = self._check_design_assembles()
        self._design = Continuation(self.pin.q_design.copy(), 0.0, 0.0, tangent)

    def update_geometry(self, corner: Corner) -> None:
        """Take ``corner``'s geometry in place: a corner of this linkage's type,
        side, steering, rocker and bar attachments with moved hardpoints (a
        study's candidate). Rewrites the Pinocchio model's joint placements,
        joint axes and loop placements instead of rebuilding it; every later
        solve equals that of ``Linkage(corner)`` bit for bit. Raises
        :class:`ValueError` for a corner of another structure and, like the
        constructor, :class:`SuspkitInputError` when it cannot assemble at
        design (the linkage then holds that corner until the next update)."""
        topology = build_topology(corner)
        if corner.side != self.corner.side or not same_structure(self.topology, topology):
            raise ValueError(f"{corner.source}: not the same linkage structure as "
                             f"{self.corner.source}; build a new Linkage")
        update_geometry(self.pin, topology)
        self.corner, self.topology = corner, topology
        self._set_design()

    def _check_design_assembles(self) -> np.ndarray:
        """The design pose closes and its Jacobian is regular; keeps det J_design
        and returns the design tangent."""
        corner = self.corner
        res = self._evaluate(self.pin.q_design, 0.0, 0.0)
        lu, piv, tangent, _ = dgesv(self._A, self._rhs)
        self._det0 = self._det(lu, piv)
        if self._det0 == 0.0 or not math.isfinite(self._det0) or res > 1e-6:
            raise SuspkitInputError(
                "geometry cannot assemble at design: the linkage is singular there "
                "(parallel or collinear links, a ball joint on a pivot axis?)",
                source=corner.source, key="points")
        # LAPACK's 1-norm estimate from the factors at hand (an SVD costs more than a solve)
        rcond, _ = dgecon(lu, float(np.abs(self._A).sum(axis=0).max()), norm="1")
        cond = 1.0 / rcond if rcond > 0.0 else math.inf
        if not math.isfinite(cond) or cond > 1e12:
            raise SuspkitInputError(
                f"geometry cannot assemble at design: the linkage is singular there "
                f"(condition number {cond:.2e})", source=corner.source, key="points")
        return tangent

    def _evaluate(self, q: np.ndarray, travel_mm: float, rack_mm: float) -> float:
        """Fill ``self._A`` and ``self._minus_r`` (minus the residual) at q; return
        the squared residual norm (mm^2)."""
        return kernel.evaluate(*self._kernel, q, travel_mm, rack_mm, self._rotation,
                               self._translation, self._jac, self._A, self._minus_r)

    def _det(self, lu: np.ndarray, piv: np.ndarray) -> float:
        """Determinant of a matrix from its LAPACK LU factors."""
        det = math.prod(lu.diagonal().tolist())
        return -det if np.count_nonzero(piv != self._identity_piv) % 2 else det

    def _step(self, travel_mm: float, rack_mm: float) -> int:
        """Advance the held state to (travel, rack) by predictor-corrector with
        step halving; returns the Newton iterations of the last step. The
        buffers then hold the converged state's placements and Jacobian."""
        start_travel, start_rack = self._travel, self._rack
        total = max(abs(travel_mm - start_travel), abs(rack_mm - start_rack))
        n_steps = max(1, math.ceil(total / MAX_STEP_MM))
        fractions = [(i + 1) / n_steps for i in range(n_steps)]
        buffers = (self._rotation, self._translation, self._jac, self._A, self._minus_r)
        done = 0.0
        iterations = 0
        while fractions:
            f = fractions[0]
            target_travel = start_travel + f * (travel_mm - start_travel)
            target_rack = start_rack + f * (rack_mm - start_rack)
            step = (target_travel - self._travel, target_rack - self._rack)
            q = self._predict(step)         # a new array: converged in place
            tangent = np.empty((self.nv, 2))
            status, its, res2, det = kernel.converge(
                *self._kernel, q, target_travel, target_rack, MAX_ITERATIONS, _TOLERANCE2,
                *buffers, tangent, self._work)
            if status != kernel.OK or not det / self._det0 > SINGULAR_RATIO:
                if max(abs(step[0]), abs(step[1])) < MIN_STEP_MM:
                    self._raise_lockup((travel_mm, rack_mm), status == kernel.DIVERGED)
                fractions.insert(0, 0.5 * (done + f))
                continue
            self._history = [(self._q, self._step_taken), *self._history[:HISTORY - 1]]
            self._q, iterations, self._res2 = q, its, res2
            self._step_taken = step
            self._tangent = tangent
            self._travel, self._rack = target_travel, target_rack
            done = fractions.pop(0)
        return iterations

    def _predict(self, step: tuple[float, float]) -> np.ndarray:
        """Predicted configuration for an input step (travel, rack) from the held
        state: :func:`_predictor_weights` of the step and the held history, the
        tangent step alone where those do not apply."""
        buf = self._step_buf
        buf[0], buf[1] = step
        delta = self._tangent.dot(buf)
        history = self._history
        weights = None
        if len(history) >= 2:
            reaches = (self._step_taken, *(reach for _q, reach in history[:-1]))
            weights = _predictor_weights(step, reaches)
        if weights is None:
            return pin.integrate(self._model, self._q, delta)
        rows = [self._q, *(q for q, _reach in history[:len(weights) - 2])]
        rows.append(pin.tangentMapProduct(self._model, self._q, delta))  # h dq/dsigma
        return pin.normalize(self._model, np.dot(weights, rows))

    def _raise_lockup(self, requested: tuple[float, float], diverged: bool) -> None:
        def where(travel_mm: float, rack_mm: float) -> str:
            text = f"travel {travel_mm:+.2f} mm"
            return text + (f", rack {rack_mm:+.2f} mm" if self._rack_v is not None else "")

        why = ("no assembly beyond it: a link fully stretched or an arm out of reach"
               if diverged else
               "the linkage becomes singular there: a link fully stretched or a rocker "
               "past center")
        raise LinkageLockupError(
            f"linkage locks up at {where(self._travel, self._rack)} (requested "
            f"{where(*requested)}): {why}",
            source=self.corner.source, travel_mm=self._travel, rack_mm=self._rack)

    def _begin(self, start: Motion | State | None) -> None:
        """Hold the state a solve starts from (the design pose when None)."""
        if start is None:
            self._hold(self._design)
            return
        cont = start.continuation
        if cont is None:
            raise ValueError("a mirrored motion carries no configuration to start from")
        if cont.q.shape != self._design.q.shape:
            raise ValueError("start is a motion of another linkage")
        self._hold(cont)

    def _hold(self, cont: Continuation) -> None:
        self._q, self._tangent = cont.q, cont.tangent
        self._travel, self._rack = cont.travel_mm, cont.rack_mm
        self._history = list(cont.history)  # (q, step that reached it), newest first
        self._step_taken = cont.step_taken  # the step that reached the held state

    def _held(self) -> Continuation:
        return Continuation(self._q, self._travel, self._rack, self._tangent,
                            tuple(self._history), self._step_taken)

    @staticmethod
    def _reached_forward(q: np.ndarray, tangent: np.ndarray, inputs: list, k: int
                         ) -> Continuation:
        """Solved state k of a path (rows of q, tangent; inputs (travel, rack)) as
        if reached walking the path forward: the states before it its history."""
        def reach(j: int) -> tuple[float, float]:
            if j == 0:
                return 0.0, 0.0     # unknown: no predictor trusts it
            return inputs[j][0] - inputs[j - 1][0], inputs[j][1] - inputs[j - 1][1]

        history = tuple((q[j], reach(j)) for j in range(k - 1, max(k - 1 - HISTORY, -1), -1))
        return Continuation(q[k], *inputs[k], tangent[k], history, reach(k))

    # -- public solve ---------------------------------------------------------
    def solve_path(self, travel_mm, rack_mm=0.0, *, start: Motion | State | None = None,
                   outward: bool = False) -> Motion:
        """Solve the states (travel_mm[i], rack_mm[i]) in order, walking from
        ``start`` (a :class:`Motion` of this linkage continues from its last
        state and predictor history, a :class:`State` from that state alone;
        None from the design pose). Scalars broadcast. Returns the
        :class:`Motion` of the N states.

        ``outward`` (without ``start``): walk outward from the design pose
        instead, from the state nearest design back to the first and then from
        that state on to the last: the same states to the solver's tolerance,
        with fewer steps when the path begins far from design (a bump sweep
        -50..50 mm from design). The motion still continues from its last state."""
        travel, rack = np.broadcast_arrays(np.atleast_1d(np.asarray(travel_mm, float)),
                                           np.atleast_1d(np.asarray(rack_mm, float)))
        if not (np.all(np.isfinite(travel)) and np.all(np.isfinite(rack))):
            raise SuspkitInputError("travel and rack must be finite numbers",
                                    source=self.corner.source)
        if self._rack_v is None and np.any(rack != 0.0):
            raise SuspkitInputError("corner is not steered (steered = false): no rack travel",
                                    source=self.corner.source, key="steered")
        self._begin(start)
        n = len(travel)
        inputs = list(zip(travel.tolist(), rack.tolist(), strict=True))
        turn = 0      # the state nearest design, by the step measure max(|travel|, |rack|)
        if outward and start is None:
            turn = int(np.argmin(np.maximum(np.abs(travel), np.abs(rack))))
        q_out = np.empty((n, self._model.nq))
        rotations = np.empty((n, len(self.bodies) + 1, 3, 3))   # the chassis last
        translations = np.empty((n, len(self.bodies) + 1, 3))
        rotations[:, -1] = np.eye(3)
        translations[:, -1] = 0.0
        jac = np.empty((n, 6, self.nv))
        tangents = np.empty((n, self.nv, 2))
        residual = np.empty(n)
        iterations = np.empty(n, dtype=int)
        step, rows = self._step, self._body_rows
        for i in [*range(turn, -1, -1), *range(turn + 1, n)]:
            if i == turn + 1 and turn > 0:     # back at the turn, walking forward
                self._hold(self._reached_forward(q_out, tangents, inputs, turn))
            iterations[i] = step(*inputs[i])
            # the data holds the converged state: a step ends on its last evaluation
            residual[i] = self._res2
            q_out[i] = self._q
            tangents[i] = self._tangent
            jac[i] = self._jac   # world joint Jacobian
            rotations[i, :-1] = self._rotation[rows]
            translations[i, :-1] = self._translation[rows]
        np.sqrt(residual, out=residual)
        end = (self._held() if turn < n - 1 or n == 1
               else self._reached_forward(q_out, tangents, inputs, n - 1))
        return evaluate_motion(self, travel.copy(), rack.copy(), q_out, rotations,
                               translations, jac, tangents, residual, iterations, end)

    def point_body(self, name: str) -> str:
        return self.topology.point_body[name]
