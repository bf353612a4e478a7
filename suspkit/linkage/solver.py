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

import math

import numpy as np
import pinocchio as pin
from scipy.linalg.lapack import dgesv

from suspkit.errors import LinkageLockupError, SuspkitInputError
from suspkit.hardpoints import Corner
from suspkit.linkage.model import PinocchioLinkage, assemble, same_structure, update_geometry
from suspkit.linkage.motion import Continuation, Motion, State, evaluate_motion
from suspkit.linkage.topology import Topology, build_topology

TOLERANCE_MM = 1e-10          # max |residual| of a converged state (spec: < 1e-9 mm)
_TOLERANCE2 = TOLERANCE_MM ** 2
MAX_ITERATIONS = 12
MAX_STEP_MM = 5.0             # continuation step (travel or rack)
MIN_STEP_MM = 1e-3            # below this a failing step is a lock-up
SINGULAR_RATIO = 1e-7         # det J / det J_design below this: singular (or sign flipped)


def _collinear(a: tuple[float, float], b: tuple[float, float]) -> bool:
    """Two input steps point the same way (within about 2.5 deg)."""
    return a[0] * b[0] + a[1] * b[1] > 0.999 * math.hypot(a[0], a[1]) * math.hypot(b[0], b[1])


class Linkage:
    """One corner solved as a closed loop on Pinocchio.

    :meth:`solve_path` is the one solve: a function of its inputs and of the
    explicit warm start ``start`` (a previous :class:`Motion` or :class:`State`
    of this linkage; None = the design pose). It walks from the start in steps
    of at most ``MAX_STEP_MM``. The Pinocchio data and the Newton buffers held
    here are scratch, overwritten by every solve.
    """

    def __init__(self, corner: Corner):
        self.corner = corner
        self.topology: Topology = build_topology(corner)
        self.pin: PinocchioLinkage = assemble(self.topology)
        model = self.pin.model
        self._model, self._data = model, self.pin.data
        self._constraint_pairs = [
            (self.pin.constraint_models[i], self.pin.constraint_datas[i])
            for i in range(len(self.pin.constraint_models))]
        self.nv = model.nv
        carriers = set(self.topology.point_body.values()) | {"upright"}
        # moving bodies that carry a hardpoint (two-force links carry none of their own)
        self.bodies = [spec.body for spec in self.topology.joints if spec.body in carriers]
        self._joint_ids = [self.pin.joint_id[b] for b in self.bodies]
        self._upright_jid = self.pin.joint_id["upright"]
        self._upright_cols = self.pin.support_mask["upright"].astype(float)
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
        self._identity_piv = np.arange(self.nv, dtype=np.int32)  # scipy: 0-based
        self._z_coef = np.array([0.0, 0.0, 1.0, 0.0, 0.0, 0.0])
        self._A = np.zeros((self.nv, self.nv))
        self._r = np.zeros(self.nv)
        self._A_loops = self._A[:self._n_loop_rows]      # views the Newton loop fills
        self._A_travel = self._A[self._n_loop_rows]
        self._cms, self._cds = self.pin.constraint_models, self.pin.constraint_datas
        # Pinocchio hands out its placements by reference and their translation and
        # rotation as live numpy views: read once here, they follow every evaluation
        # (checked below, _check_live_views)
        self._held_refs = []
        self._loop_rows = []
        for k, (cm, cd) in enumerate(self._constraint_pairs):
            o1, o2 = cd.oMc1, cd.oMc2
            self._held_refs += [o1, o2]
            self._loop_rows.append((cm, cd, o1.translation, o2.translation,
                                    self._r[3 * k:3 * k + 3]))
        self._upright_placement = self._data.oMi[self._upright_jid]
        self._pose_views = []
        self._body_placements = [self._data.oMi[jid] for jid in self._joint_ids]
        for placement in self._body_placements:
            self._held_refs.append(placement)
            self._pose_views.append((placement.rotation, placement.translation))
        self._step_buf = np.zeros(2)
        self._rhs = np.zeros((self.nv, 2))
        self._rhs[self._n_loop_rows, 0] = 1.0
        if self._rack_v is not None:
            self._A[self.nv - 1, self._rack_v] = 1.0
            self._rhs[self.nv - 1, 1] = 1.0
        self._set_design()
        self._check_live_views()

    def _set_design(self) -> None:
        """The geometry-dependent state of ``self.corner``: the wheel center on the
        upright, det J_design (checked) and the design continuation."""
        corner = self.corner
        self._wc_local = corner.wheel_center_mm - self.pin.origin_mm["upright"]
        self._wc_z0 = float(corner.wheel_center_mm[2])
        self._check_design_assembles()
        self._evaluate(self.pin.q_design, 0.0, 0.0)
        self._design = Continuation(self.pin.q_design.copy(), 0.0, 0.0,
                                    np.linalg.solve(self._A, self._rhs))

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

    def _check_design_assembles(self) -> None:
        """The design pose closes and its Jacobian is regular; keeps det J_design."""
        corner = self.corner
        res = self._evaluate(self.pin.q_design, 0.0, 0.0)
        lu, piv, _, _ = dgesv(self._A, self._rhs)
        self._det0 = self._det(lu, piv)
        if self._det0 == 0.0 or not math.isfinite(self._det0) or res > 1e-6:
            raise SuspkitInputError(
                "geometry cannot assemble at design: the linkage is singular there "
                "(parallel or collinear links, a ball joint on a pivot axis?)",
                source=corner.source, key="points")
        cond = np.linalg.cond(self._A)
        if not math.isfinite(cond) or cond > 1e12:
            raise SuspkitInputError(
                f"geometry cannot assemble at design: the linkage is singular there "
                f"(condition number {cond:.2e})", source=corner.source, key="points")

    def _check_live_views(self) -> None:
        """The placement views read in __init__ follow an evaluation at another q."""
        q = pin.integrate(self._model, self.pin.q_design, np.full(self.nv, 1e-3))
        self._evaluate(q, 0.0, 0.0)
        live = all(np.array_equal(t1, cd.oMc1.translation)
                   and np.array_equal(t2, cd.oMc2.translation)
                   for _cm, cd, t1, t2, _out in self._loop_rows)
        live = live and all(np.array_equal(rotation, self._data.oMi[jid].rotation)
                            and np.array_equal(translation, self._data.oMi[jid].translation)
                            for jid, (rotation, translation)
                            in zip(self._joint_ids, self._pose_views, strict=True))
        if not live:
            raise RuntimeError(f"Pinocchio {pin.__version__} returns placement copies, "
                               "not views: suspkit's solver needs pin >= 3 with views")

    # -- residual and Jacobian -------------------------------------------------
    # The Newton loop below is the hot path (about two evaluations per solved
    # state): it writes into buffers made once in __init__ (residual slices,
    # Jacobian rows, the input-step vector) and keeps scalars as Python floats.
    def _evaluate(self, q: np.ndarray, travel_mm: float, rack_mm: float) -> float:
        """Fill ``self._r`` and ``self._A`` at q; return the squared residual norm (mm^2)."""
        model, data = self._model, self._data
        pin.computeJointJacobians(model, data, q)
        for cm, cd, translation1, translation2, out in self._loop_rows:
            cm.calc(model, data, cd)
            np.subtract(translation1, translation2, out=out)
        r = self._r
        x, y, z = self._upright_placement.act(self._wc_local).tolist()
        r[self._n_loop_rows] = z - self._wc_z0 - travel_mm
        self._A_loops[...] = pin.getConstraintsJacobian(model, data, self._cms, self._cds)
        # wheel-center z velocity: row z of (v + w x p) over the upright's supporting joints
        coef = self._z_coef
        coef[3], coef[4] = y, -x
        # (ndarray.dot: the same BLAS call as @, with less dispatch overhead)
        np.multiply(coef.dot(data.J), self._upright_cols, out=self._A_travel)
        if self._rack_q is not None:
            r[self._n_loop_rows + 1] = q[self._rack_q] - rack_mm
        self._res2 = res2 = float(r.dot(r))
        return res2

    def _newton(self, q: np.ndarray, travel_mm: float, rack_mm: float):
        """Newton iterations from q; returns (q, iterations) or None when they
        fail. On success ``_A`` and ``_r`` hold the converged state's values."""
        res = self._evaluate(q, travel_mm, rack_mm)
        for iteration in range(MAX_ITERATIONS):
            if res < _TOLERANCE2:
                return q, iteration
            _lu, _piv, dq, info = dgesv(self._A, self._r)
            if info != 0:
                return None
            q = pin.integrate(self._model, q, np.negative(dq, out=dq))
            new_res = self._evaluate(q, travel_mm, rack_mm)
            if not math.isfinite(new_res) or (iteration > 2 and new_res > 0.25 * res):
                return None
            res = new_res
        return None

    def _tangent_if_regular(self) -> np.ndarray | None:
        """Exact tangents [dq/dtravel, dq/drack] at the converged state, or None
        when its Jacobian is singular or has changed sign since design."""
        lu, piv, tangent, info = dgesv(self._A, self._rhs)
        if info != 0:
            return None
        if not self._det(lu, piv) / self._det0 > SINGULAR_RATIO:
            return None
        return tangent

    def _det(self, lu: np.ndarray, piv: np.ndarray) -> float:
        """Determinant of a matrix from its LAPACK LU factors."""
        det = math.prod(lu.diagonal().tolist())
        return -det if np.count_nonzero(piv != self._identity_piv) % 2 else det

    def _step(self, travel_mm: float, rack_mm: float) -> int:
        """Advance the held state to (travel, rack) by predictor-corrector with
        step halving; returns the Newton iterations of the last step."""
        start_travel, start_rack = self._travel, self._rack
        total = max(abs(travel_mm - start_travel), abs(rack_mm - start_rack))
        n_steps = max(1, math.ceil(total / MAX_STEP_MM))
        fractions = [(i + 1) / n_steps for i in range(n_steps)]
        done = 0.0
        iterations = 0
        while fractions:
            f = fractions[0]
            target_travel = start_travel + f * (travel_mm - start_travel)
            target_rack = start_rack + f * (rack_mm - start_rack)
            step = (target_travel - self._travel, target_rack - self._rack)
            q_pred = pin.integrate(self._model, self._q, self._predict(step))
            result = self._newton(q_pred, target_travel, target_rack)
            new_tangent = None if result is None else self._tangent_if_regular()
            if new_tangent is None:
                if max(abs(step[0]), abs(step[1])) < MIN_STEP_MM:
                    self._raise_lockup((travel_mm, rack_mm), result is None)
                fractions.insert(0, 0.5 * (done + f))
                continue
            self._history = [(self._q, self._step_taken), *self._history[:1]]
            self._q, iterations = result
            self._step_taken = step
            self._tangent = new_tangent
            self._travel, self._rack = target_travel, target_rack
            done = fractions.pop(0)
        return iterations

    def _predict(self, step: tuple[float, float]) -> np.ndarray:
        """Predicted configuration change (tangent space at the held q) for an
        input step (travel, rack). Along a straight path through the last two
        solved states this is the cubic through them with the held state's
        exact tangent (error O(h^4)); otherwise the tangent alone."""
        buf = self._step_buf
        buf[0], buf[1] = step
        delta = self._tangent.dot(buf)
        h = math.hypot(*step)
        if len(self._history) < 2 or h == 0.0:
            return delta
        (q1, step1), (q2, _) = self._history
        last = self._step_taken
        n1 = math.hypot(*last)
        n2 = math.hypot(*step1) or math.inf
        # the cubic is only trusted across comparable spacings on one straight line
        comparable = n1 > MIN_STEP_MM and 0.25 < n1 / n2 < 4.0 and h < 4.0 * n1
        if not (comparable and _collinear(step, last) and _collinear(last, step1)):
            return delta
        d1 = pin.difference(self._model, self._q, q1)   # previous state, at sigma = -n1
        d2 = pin.difference(self._model, self._q, q2)   # the one before, at -(n1 + n2)
        # x(sigma) = g sigma + a sigma^2 + b sigma^3 through both previous states, with
        # g = delta / h the exact tangent; x(h) = delta + w1 (d1 + g n1) + w2 (d2 + g m)
        m = n1 + n2
        det = n1 ** 3 * m * m - n1 * n1 * m ** 3
        w1 = -(h * h * m ** 3 + h ** 3 * m * m) / det
        w2 = (h * h * n1 ** 3 + h ** 3 * n1 * n1) / det
        return delta * (1.0 + (w1 * n1 + w2 * m) / h) + w1 * d1 + w2 * d2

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
            cont = self._design
        else:
            cont = start.continuation
            if cont is None:
                raise ValueError("a mirrored motion carries no configuration to start from")
            if cont.q.shape != self._design.q.shape:
                raise ValueError("start is a motion of another linkage")
        self._q, self._tangent = cont.q, cont.tangent
        self._travel, self._rack = cont.travel_mm, cont.rack_mm
        self._history = list(cont.history)  # (q, step that reached it), newest first
        self._step_taken = cont.step_taken  # the step that reached the held state

    def _held(self) -> Continuation:
        return Continuation(self._q, self._travel, self._rack, self._tangent,
                            tuple(self._history), self._step_taken)

    # -- public solve ---------------------------------------------------------
    def solve_path(self, travel_mm, rack_mm=0.0, *,
                   start: Motion | State | None = None) -> Motion:
        """Solve the states (travel_mm[i], rack_mm[i]) in order, walking from
        ``start`` (a :class:`Motion` of this linkage continues from its last
        state and predictor history, a :class:`State` from that state alone;
        None from the design pose). Scalars broadcast. Returns the
        :class:`Motion` of the N states."""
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
        model = self.pin.model
        q_out = np.empty((n, model.nq))
        placements = np.empty((n, len(self.bodies), 4, 4))
        jac = np.empty((n, 6, self.nv))
        tangents = np.empty((n, self.nv, 2))
        residual = np.empty(n)
        iterations = np.empty(n, dtype=int)
        step, data = self._step, self._data
        bodies = list(enumerate(self._body_placements))
        for i, (travel_i, rack_i) in enumerate(zip(travel.tolist(), rack.tolist(), strict=True)):
            iterations[i] = step(travel_i, rack_i)
            # the data holds the converged state: a step ends on its last evaluation
            residual[i] = self._res2
            q_out[i] = self._q
            tangents[i] = self._tangent
            jac[i] = data.J   # world joint Jacobian
            placement = placements[i]
            for k, body in bodies:
                placement[k] = body.homogeneous
        np.sqrt(residual, out=residual)
        return evaluate_motion(self, travel.copy(), rack.copy(), q_out, placements, jac,
                               tangents, residual, iterations, self._held())

    def point_body(self, name: str) -> str:
        return self.topology.point_body[name]
