"""Closed-loop position solver on a Pinocchio model: Newton on the
loop-closure residual with its exact Jacobian (the model's compiled
kinematics, :mod:`suspkit.linkage.kernel`, equal to Pinocchio's), driven by
wheel travel and rack displacement, continued (predictor-corrector) along a
path; a whole path is one compiled walk (:func:`kernel.walk`).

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

from suspkit.errors import LinkageLockupError, SuspkitInputError
from suspkit.hardpoints import Corner
from suspkit.linkage import backend, kernel
from suspkit.linkage.model import (
    Numbering,
    PinocchioLinkage,
    assemble,
    numbering,
    same_structure,
    update_geometry,
)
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
_DEPENDENT = 1e-10            # singular values below this fraction of the largest: rank lost
_NULL_SHARE = 1e-6            # a null vector's entries below this share of its largest: zero


def kernel_structure(topology: Topology, numbers: Numbering
                     ) -> tuple[tuple, tuple, dict[str, int]]:
    """The kernel's view of a topology's Pinocchio numbering (:mod:`suspkit.linkage.kernel`,
    :func:`~suspkit.linkage.model.numbering`): the joint arrays (kind, parent, q index,
    v index, freedoms; joints in model order, ids 1..J), the loop closures' two
    bodies, and body name -> kernel index (-1 the chassis)."""
    joints, loops = topology.joints, topology.loops
    index = {spec.body: k for k, spec in enumerate(joints)} | {CHASSIS: -1}
    as_int = lambda values: np.array(values, dtype=np.int64)  # noqa: E731
    structure = (
        as_int([kernel.KINDS[spec.kind] for spec in joints]),
        as_int([index[spec.parent] for spec in joints]),
        as_int(numbers.idx_q), as_int(numbers.idx_v), as_int(numbers.nv_joint))
    loop_bodies = (as_int([index[lp.body_a] for lp in loops]),
                   as_int([index[lp.body_b] for lp in loops]))
    return structure, loop_bodies, index


def kernel_geometry(topology: Topology, numbers: Numbering, loop_bodies: tuple
                    ) -> tuple:
    """The kernel's geometry arrays of a topology at its design (mm): each joint's
    offset from its parent's frame, its axes (J, 2, 3), the loop bodies and the
    loop points in each body's joint frame."""
    origin, joints, loops = numbers.origin_mm, topology.joints, topology.loops
    axes = np.zeros((len(joints), 2, 3))
    for k, spec in enumerate(joints):
        if spec.axes:
            axes[k, :len(spec.axes)] = spec.axes
    return (np.array([spec.origin_mm - origin[spec.parent] for spec in joints]), axes,
            *loop_bodies,
            np.array([lp.position_mm - origin[lp.body_a] for lp in loops]).reshape(-1, 3),
            np.array([lp.position_mm - origin[lp.body_b] for lp in loops]).reshape(-1, 3))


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
        self._pin: PinocchioLinkage | None = None     # built on first use (.pin)
        self.numbers: Numbering = numbering(self.topology)
        numbers = self.numbers
        self.nv = numbers.nv
        carriers = set(self.topology.point_body.values()) | {self.topology.wheel_body}
        # moving bodies that carry a hardpoint (two-force links carry none of their own)
        self.bodies = [spec.body for spec in self.topology.joints if spec.body in carriers]
        self._n_loop_rows = 3 * len(self.topology.loops)
        self._rack_v = self._rack_q = None
        n_rows = self._n_loop_rows + 1
        if self.topology.rack_body is not None:
            k = numbers.joint_id[self.topology.rack_body] - 1
            self._rack_v = numbers.idx_v[k]
            self._rack_q = numbers.idx_q[k]
            n_rows += 1
        if n_rows != self.nv:
            raise SuspkitInputError(
                f"linkage has {self.nv} joint freedoms but {n_rows} equations "
                f"(internal topology error for type {corner.type})", source=corner.source)
        self._structure, self._loop_bodies, index = kernel_structure(self.topology, self.numbers)
        as_int = lambda values: np.array(values, dtype=np.int64)  # noqa: E731
        self._drivers = as_int([index[self.topology.wheel_body]])   # one travel driver
        self._racks = (-1 if self._rack_q is None else self._rack_q,
                       -1 if self._rack_v is None else self._rack_v)
        self._body_rows = as_int([index[body] for body in self.bodies])
        n_joints = len(self.topology.joints)
        self._rotation = np.zeros((n_joints, 3, 3))
        self._translation = np.zeros((n_joints, 3))
        self._jac = np.zeros((6, self.nv))
        self._A = np.zeros((self.nv, self.nv))
        self._minus_r = np.zeros(self.nv)
        self._work = np.zeros((self.nv, self.nv))
        self._scratch = np.zeros(kernel.SCRATCH)
        self._settings = np.array([MAX_STEP_MM, MIN_STEP_MM, np.nan, SINGULAR_RATIO,
                                   MAX_ITERATIONS, _TOLERANCE2])  # det J_design: _set_design
        self._rhs = np.zeros((self.nv, 2))
        self._rhs[self._n_loop_rows, 0] = 1.0
        if self._rack_v is not None:
            self._rhs[self.nv - 1, 1] = 1.0
        self._set_design()

    def _set_design(self) -> None:
        """The geometry-dependent state of ``self.corner``: the kernel's
        geometry arrays, det J_design (checked) and the design continuation."""
        corner, origin = self.corner, self.numbers.origin_mm
        geometry = (
            *kernel_geometry(self.topology, self.numbers, self._loop_bodies),
            self._drivers,    # the wheel center in its body's frame, and its design z
            np.array([[*(corner.wheel_center_mm - origin[self.topology.wheel_body]),
                       corner.wheel_center_mm[2]]]), *self._racks)
        self._kernel = (*self._structure, *geometry)
        self.layout: PointLayout = point_layout(self, getattr(self, "layout", None))
        tangent = self._check_design_assembles()
        self._settings[2] = self._det0
        self._design = Continuation(self.numbers.q_design.copy(), 0.0, 0.0, tangent)

    @property
    def pin(self) -> PinocchioLinkage:
        """The Pinocchio model of the current geometry, built on first use (the
        solve runs the kernel on :attr:`numbers` alone; the statics, the studies'
        Jets and the kernel's tests use the model)."""
        if self._pin is None:
            self._pin = assemble(self.topology)
        return self._pin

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
        if self._pin is not None:
            update_geometry(self._pin, topology)
        self.corner, self.topology = corner, topology
        self.numbers = numbering(topology)
        self._set_design()

    def _check_design_assembles(self) -> np.ndarray:
        """The design pose closes and its Jacobian is regular; keeps det J_design
        and returns the design tangent."""
        code = backend.kernel()
        with code.first_use:                 # the compile note, where one is due
            res = self._evaluate(self.numbers.q_design, 0.0, 0.0, code)
            lu, piv = self._A.copy(), np.zeros(self.nv, dtype=np.int64)
            tangent = self._rhs.copy()
            self._det0 = code.lu_in_place(lu, piv)    # the walk's own LU and det
            if self._det0 != 0.0:
                code.lu_solve_in_place(lu, piv, tangent)
        if self._det0 == 0.0 or not math.isfinite(self._det0) or res > 1e-6:
            raise self._singular_error(
                "(parallel or collinear links, a ball joint on a pivot axis?)")
        cond = float(np.linalg.cond(self._A, 1))      # 1-norm, as LAPACK's estimate was
        if not math.isfinite(cond) or cond > 1e12:
            raise self._singular_error(f"(condition number {cond:.2e})")
        return tangent

    def _singular_error(self, why: str) -> SuspkitInputError:
        """The error of a design Jacobian without full rank, naming what is
        dependent: the loop closures (links) whose equations a left null vector
        of the Jacobian combines (they hold one motion twice, so another is not
        held)."""
        corner, topology = self.corner, self.topology
        message = "geometry cannot assemble at design: the linkage is singular there"
        a = self._A
        if not np.all(np.isfinite(a)):
            return SuspkitInputError(f"{message} {why}", source=corner.source, key="points")
        u, sv, _ = np.linalg.svd(a)
        tol = _DEPENDENT * sv[0]
        left = u[:, -1]
        by_loop = [max(abs(left[3 * k:3 * k + 3])) for k in range(len(topology.loops))]
        link_of = {link.outer: link.body for link in topology.links}
        twice = [link_of.get(lp.point, lp.point) for lp, w in zip(topology.loops, by_loop,
                                                                 strict=True)
                 if w > _NULL_SHARE * max(by_loop + [1e-300])]
        rank = int(np.sum(sv > tol))
        if rank == self.nv or not twice:
            return SuspkitInputError(f"{message} {why}", source=corner.source, key="points")
        first = next(lp.point for lp in topology.loops if link_of.get(lp.point, lp.point)
                     == twice[0])
        wheel = topology.wheel_body
        return SuspkitInputError(
            f"{message}: the design Jacobian has rank {rank} of {self.nv}: "
            f"{', '.join(twice)} are dependent (they hold one motion of the {wheel} twice "
            f"and leave another not held) {why}", source=corner.source, key=f"points.{first}")

    def _evaluate(self, q: np.ndarray, travel_mm: float, rack_mm: float, code=None) -> float:
        """Fill ``self._A`` and ``self._minus_r`` (minus the residual) at q with the
        kernel ``code`` (default :func:`backend.kernel`); return the squared
        residual norm (mm^2)."""
        return (code or backend.kernel()).evaluate(
            *self._kernel, q, np.array([travel_mm, rack_mm]), self._rotation, self._translation,
            self._jac, self._A, self._minus_r, self._scratch)

    def _raise_lockup(self, held: tuple[float, float], requested: tuple[float, float],
                      diverged: bool) -> None:
        def where(travel_mm: float, rack_mm: float) -> str:
            text = f"travel {travel_mm:+.2f} mm"
            return text + (f", rack {rack_mm:+.2f} mm" if self._rack_v is not None else "")

        why = ("no assembly beyond it: a link fully stretched or an arm out of reach"
               if diverged else
               "the linkage becomes singular there: a link fully stretched or a rocker "
               "past center")
        raise LinkageLockupError(
            f"linkage locks up at {where(*held)} (requested {where(*requested)}): {why}",
            source=self.corner.source, travel_mm=held[0], rack_mm=held[1])

    def _start(self, start: Motion | State | None) -> Continuation:
        """The state a solve starts from (the design pose when None)."""
        if start is None:
            return self._design
        cont = start.continuation
        if cont is None:
            raise ValueError("a mirrored motion carries no configuration to start from")
        if cont.q.shape != self._design.q.shape:
            raise ValueError("start is a motion of another linkage")
        return cont

    def _walk(self, cont: Continuation, targets: np.ndarray, order: list[int],
              out: tuple) -> Continuation:
        """Solve the states ``order`` of ``targets`` (N, 2) from ``cont`` into the
        output arrays (:func:`kernel.walk`); returns where the walk ended."""
        q, tangent = cont.q.copy(), cont.tangent.copy()
        history = np.zeros((HISTORY, len(q)))
        reaches = np.zeros((HISTORY + 1, 2))    # to the held state, then to each previous
        reaches[0] = cont.step_taken
        for k, (q_k, reach_k) in enumerate(cont.history):
            history[k] = q_k
            reaches[k + 1] = reach_k
        held = np.array([cont.travel_mm, cont.rack_mm, len(cont.history)], dtype=float)
        order = np.array(order, dtype=np.int64)
        failed, diverged = backend.kernel().walk(
            *self._kernel, q, tangent, history, reaches, held, targets, order, self._settings,
            self._body_rows, *out, self._rotation, self._translation, self._jac, self._A,
            self._minus_r, self._work)
        if failed >= 0:
            self._raise_lockup((float(held[0]), float(held[1])),
                               tuple(targets[order[failed]].tolist()), bool(diverged))
        n = int(held[2])
        return Continuation(q, float(held[0]), float(held[1]), tangent,
                            tuple((history[k], tuple(reaches[k + 1].tolist())) for k in range(n)),
                            tuple(reaches[0].tolist()))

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
        begin = self._start(start)
        n = len(travel)
        targets = np.stack([travel, rack], axis=1)
        turn = 0      # the state nearest design, by the step measure max(|travel|, |rack|)
        if outward and start is None and n > 1:
            turn = int(np.argmin(np.maximum(np.abs(travel), np.abs(rack))))
        q_out = np.empty((n, self.numbers.nq))
        tangents = np.empty((n, self.nv, 2))
        jac = np.empty((n, 6, self.nv))
        rotations = np.empty((n, len(self.bodies) + 1, 3, 3))   # the chassis last
        translations = np.empty((n, len(self.bodies) + 1, 3))
        rotations[:, -1] = np.eye(3)
        translations[:, -1] = 0.0
        residual = np.empty(n)
        iterations = np.empty(n, dtype=np.int64)
        out = (q_out, tangents, jac, rotations, translations, residual, iterations)
        with backend.kernel().first_use:      # the compile note, where one is due
            end = self._walk(begin, targets,
                             list(range(turn, -1, -1)) if turn else list(range(n)), out)
            if turn:
                inputs = targets.tolist()
                end = self._reached_forward(q_out, tangents, inputs, turn)
                if turn < n - 1:     # back at the turn, walking forward
                    end = self._walk(end, targets, list(range(turn + 1, n)), out)
                else:
                    end = self._reached_forward(q_out, tangents, inputs, n - 1)
            np.sqrt(residual, out=residual)
            return evaluate_motion(self, travel.copy(), rack.copy(), q_out, rotations,
                                   translations, jac, tangents, residual, iterations, end)

    def point_body(self, name: str) -> str:
        return self.topology.point_body[name]
