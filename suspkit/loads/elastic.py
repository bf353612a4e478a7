"""Large-displacement statics of rigid bodies held by springs, joints and
loads: the equilibrium of minimum potential energy under holonomic
constraints, by Newton's method with the exact stiffness.

Each body has a pose (origin o, rotation R) relative to its reference; a
*handle* is a body point (moves as o + R (p0 - o0)) or a body direction
(R d0); chassis handles are fixed. A *measure* is a function of handles (an
affine combination, a distance, a bilinear form) with its exact gradient and
Hessian. An *element* puts a measure c to work:

- a spring: energy 0.5 k (c - c0)^2 + F (c - c0) (k N/mm, F a preload,
  e.g. the constant tension of a force element along a distance),
- a load: energy -F c with c linear in the handles (a constant force at a
  body point; a constant moment as couples of constant forces, conservative),
- a rigid constraint: c = c0, with a Lagrange multiplier (its force).

Newton works in the tangent space of every body: a step (t, theta) moves
body points by t + theta x r + 0.5 theta x (theta x r) + ... (r from the
body's origin), the exponential map's expansion, so the second derivative of
the Lagrangian in those coordinates is exact and the iteration converges
quadratically: the material stiffness (k grad c grad c^T), the stiffness of
each measure's curvature weighted by its force (a preloaded link or spring),
and the geometric stiffness of every force acting at a lever (the
0.5 (g r^T + r g^T) - (g . r) I term). Steps are retracted with the exact
rotation (Rodrigues). Loads are scaled from 0 (the reference, where every
spring is unloaded and every multiplier 0) to 1 with adaptive increments.

Units: mm, N, N mm, rad. Frame: the world frame of the handles.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from suspkit.errors import SuspkitInputError

CHASSIS = "chassis"
_LEVI = np.zeros((3, 3, 3))
for _i, _j, _k in ((0, 1, 2), (1, 2, 0), (2, 0, 1)):
    _LEVI[_i, _j, _k], _LEVI[_i, _k, _j] = 1.0, -1.0


def skew(p: np.ndarray) -> np.ndarray:
    """The matrix of p x ."""
    return np.array([[0.0, -p[2], p[1]], [p[2], 0.0, -p[0]], [-p[1], p[0], 0.0]])


def rotation(theta: np.ndarray) -> np.ndarray:
    """exp(skew(theta)) (Rodrigues)."""
    angle = float(np.linalg.norm(theta))
    K = skew(theta)
    if angle < 1e-8:
        return np.eye(3) + K + 0.5 * K @ K
    return (np.eye(3) + np.sin(angle) / angle * K
            + (1.0 - np.cos(angle)) / angle**2 * K @ K)


class Affine:
    """c = sum_i A[:, i] . X_i + b over handles X_i: rows (m,)."""

    def __init__(self, handles, A, b=None):
        self.handles = tuple(handles)
        self.A = np.asarray(A, dtype=float).reshape(-1, len(self.handles), 3)
        self.rows = len(self.A)
        self.b = np.zeros(self.rows) if b is None else np.asarray(b, dtype=float)

    def evaluate(self, X):
        c = np.einsum("rkj,kj->r", self.A, X[list(self.handles)]) + self.b
        return c, self.A, None


class Distance:
    """c = |X_b - X_a| (one row)."""

    rows = 1

    def __init__(self, a: int, b: int):
        self.handles = (a, b)

    def evaluate(self, X):
        d = X[self.handles[1]] - X[self.handles[0]]
        length = float(np.linalg.norm(d))
        u = d / length
        P = (np.eye(3) - np.outer(u, u)) / length
        H = np.zeros((1, 2, 3, 2, 3))
        H[0, 0, :, 0], H[0, 1, :, 1], H[0, 0, :, 1], H[0, 1, :, 0] = P, P, -P, -P
        return np.array([length]), np.array([[-u, u]]), H


class Bilinear:
    """c_r = sum over terms (i, j, M) of X_i^T M[r] X_j (M (m, 3, 3))."""

    def __init__(self, terms, rows: int):
        self.handles = tuple(dict.fromkeys(h for i, j, _ in terms for h in (i, j)))
        at = {h: n for n, h in enumerate(self.handles)}
        self.terms = [(at[i], at[j], np.asarray(M, dtype=float)) for i, j, M in terms]
        self.rows = rows

    def evaluate(self, X):
        Y = X[list(self.handles)]
        k = len(self.handles)
        c = np.zeros(self.rows)
        G = np.zeros((self.rows, k, 3))
        H = np.zeros((self.rows, k, 3, k, 3))
        for i, j, M in self.terms:
            c += np.einsum("a,rab,b->r", Y[i], M, Y[j])
            G[:, i] += M @ Y[j]
            G[:, j] += np.einsum("a,rab->rb", Y[i], M)
            H[:, i, :, j] += M
            H[:, j, :, i] += M.transpose(0, 2, 1)
        return c, G, H


def cross_rows(s: int, u: int, factor: float = 1.0) -> tuple:
    """The term of the three rows factor (X_s x X_u) for :class:`Bilinear`."""
    return (s, u, factor * _LEVI)


@dataclass
class Element:
    """A measure at work (module doc): ``stiffness`` (m,) N/mm or None for a
    rigid constraint, ``preload`` (m,) its force at the reference, scaled by
    the load factor when ``scaled``; ``reference`` c0 (set when the model is
    first solved). Its force after a solve (dV/dc, or the multiplier) is in
    :attr:`Equilibrium.forces` under its name."""

    name: str
    measure: object
    stiffness: np.ndarray | None
    preload: np.ndarray
    scaled: bool
    reference: np.ndarray | None


@dataclass(frozen=True, eq=False)
class Equilibrium:
    """A solved state: body ``origins_mm`` (B, 3) and ``rotations`` (B, 3, 3)
    from the reference, handle positions ``handles_mm`` (H, 3), every
    element's force per row (``forces``), the Newton ``iterations`` and load
    ``increments``, the largest generalized force ``residual`` (N, N mm),
    the step sizes of the last increment's iterations (``step_history``) and
    the constraints' ``multipliers`` (their forces, in row order)."""

    origins_mm: np.ndarray
    rotations: np.ndarray
    handles_mm: np.ndarray
    forces: dict[str, np.ndarray]
    iterations: int
    increments: int
    residual: float
    step_history: tuple[float, ...]
    multipliers: np.ndarray


def _stack(parts: list[np.ndarray], width: tuple[int, ...]) -> np.ndarray:
    """The rows of ``parts`` stacked; (0, *width) when there are none."""
    return np.concatenate(parts) if parts else np.zeros((0, *width))


class _Compiled:
    """An :class:`ElasticModel`'s elements in stacked form: affine energies
    and constraints as constant matrices over the handle coordinates (their
    Hessian over the handles is constant too), the other elements kept for
    evaluation; the multiplier rows of each constraint (``rows``)."""

    def __init__(self, model: ElasticModel):
        self.body = np.array(model._body, dtype=int)
        self.ref = np.array(model._ref, dtype=float).reshape(-1, 3)
        self.is_point = np.array(model._is_point, dtype=bool)
        self.moving = np.flatnonzero(self.body >= 0)
        self.lever0 = self.ref.copy()
        points = self.moving[self.is_point[self.moving]]
        self.lever0[points] -= model.origin0[self.body[points]]
        for e in model.elements:
            if e.reference is None:
                e.reference = e.measure.evaluate(self.ref)[0]
        H3, n = 3 * len(self.body), model.n
        self.T_translation = np.zeros((H3, n))
        for h in self.moving:
            if self.is_point[h]:
                self.T_translation[3 * h:3 * h + 3, 6 * self.body[h]:6 * self.body[h] + 3] = \
                    np.eye(3)
        energy, self.nonlinear, self.rows = [], [], {}
        constraint_rows, start = [], 0
        for e in model.elements:
            idx = np.concatenate([np.arange(3 * h, 3 * h + 3) for h in e.measure.handles])
            m = len(e.reference)
            rows = None
            if e.stiffness is None:
                rows = self.rows[id(e)] = np.arange(start, start + m)
                start += m
            if isinstance(e.measure, Affine):
                A = np.zeros((m, H3))
                A[:, idx] = e.measure.A.reshape(m, -1)
                (energy if rows is None else constraint_rows).append((e, A))
            else:
                self.nonlinear.append((e, idx, rows))
        self.C_affine = np.zeros((start, H3))
        self.b_constraint = np.zeros(start)
        self.c0_constraint = np.zeros(start)
        for e in model.elements:
            if e.stiffness is None:
                self.c0_constraint[self.rows[id(e)]] = e.reference
        for e, A in constraint_rows:
            self.C_affine[self.rows[id(e)]] = A
            self.b_constraint[self.rows[id(e)]] = e.measure.b
        self.A_energy = _stack([A for _, A in energy], (H3,))
        self.b_energy = _stack([e.measure.b for e, _ in energy], ())
        self.k_energy = _stack([e.stiffness for e, _ in energy], ())
        self.c0_energy = _stack([e.reference for e, _ in energy], ())
        self.f_energy = _stack([e.preload for e, _ in energy], ())
        self.scaled_energy = _stack([np.full(len(e.reference), e.scaled) for e, _ in energy], ())
        self.H_affine = (self.A_energy.T * self.k_energy) @ self.A_energy


class ElasticModel:
    """Bodies (name -> reference origin, mm), handles and elements."""

    def __init__(self, origins: dict[str, np.ndarray]):
        self.bodies = list(origins)
        self.origin0 = np.array([origins[b] for b in self.bodies], dtype=float)
        self.n = 6 * len(self.bodies)
        self._body: list[int] = []
        self._ref: list[np.ndarray] = []
        self._is_point: list[bool] = []
        self._basis: dict[str, tuple[int, int, int]] = {}
        self.elements: list[Element] = []

    # -- building ---------------------------------------------------------
    def _handle(self, body: str, v: np.ndarray, is_point: bool) -> int:
        self._body.append(-1 if body == CHASSIS else self.bodies.index(body))
        self._ref.append(np.asarray(v, dtype=float).copy())
        self._is_point.append(is_point)
        return len(self._body) - 1

    def point(self, body: str, p: np.ndarray) -> int:
        """A handle on the body point at world position p (mm)."""
        return self._handle(body, p, True)

    def direction(self, body: str, d: np.ndarray) -> int:
        """A handle on a body-fixed direction (world, at the reference)."""
        return self._handle(body, d, False)

    @property
    def n_handles(self) -> int:
        return len(self._body)

    def handle_reference(self, handle: int) -> np.ndarray:
        """The handle's reference position (mm) or direction, world."""
        return self._ref[handle].copy()

    def handle_body(self, handle: int) -> str:
        b = self._body[handle]
        return CHASSIS if b < 0 else self.bodies[b]

    def is_point(self, handle: int) -> bool:
        return self._is_point[handle]

    def basis(self, body: str) -> tuple[int, int, int]:
        """Handles on the body's images of the world axes."""
        if body not in self._basis:
            self._basis[body] = tuple(self.direction(body, e) for e in np.eye(3))
        return self._basis[body]

    def rotation_rows(self, body: str, axes: np.ndarray) -> Affine:
        """axes (m, 3) . v, v = 0.5 sum_k e_k x R e_k: the body's rotation
        vector to first order (sin(angle) times the unit axis)."""
        # a . (e_k x d_k) = (a x e_k) . d_k, and a x e_k = skew(a)[:, k]
        A = np.array([0.5 * skew(a).T for a in np.atleast_2d(axes)])
        return Affine(self.basis(body), A)

    def add(self, name: str, measure, stiffness=None, preload=0.0, scaled=True) -> Element:
        """An element (module doc): ``stiffness`` None = rigid constraint."""
        m = measure.rows
        element = Element(name, measure,
                          None if stiffness is None else np.full(m, stiffness, dtype=float),
                          np.full(m, preload, dtype=float), scaled, None)
        if any(e.name == name for e in self.elements):
            raise ValueError(f"an element named {name!r} exists already")
        self.elements.append(element)
        return element

    def load(self, name: str, body: str, force_N: np.ndarray, at_mm: np.ndarray,
             moment_Nmm: np.ndarray | None = None) -> None:
        """A constant force at a body point and a constant moment (as
        couples of constant forces: conservative, equal to the moment at the
        reference), scaled by the load factor."""
        self.add(name, Affine([self.point(body, at_mm)], -np.asarray(force_N)[None, None, :]),
                 stiffness=0.0, preload=1.0)
        if moment_Nmm is not None and np.any(moment_Nmm):
            A = -0.5 * skew(np.asarray(moment_Nmm)).T[None]
            self.add(name + ".moment", Affine(self.basis(body), A), stiffness=0.0, preload=1.0)

    # -- solving ----------------------------------------------------------
    def _compiled(self) -> _Compiled:
        """The elements stacked for :meth:`_linearize` (built on first use
        after the last :meth:`add`)."""
        if getattr(self, "_compiled_for", None) != len(self.elements):
            self._compiled_cache = _Compiled(self)
            self._compiled_for = len(self.elements)
        return self._compiled_cache

    def _pose_handles(self, origins, rotations):
        """Handle positions (H, 3) and their levers from the body origins."""
        k = self._compiled()
        X = k.ref.copy()
        lever = np.zeros_like(k.ref)
        moving = k.body >= 0
        b = k.body[moving]
        local = np.where(k.is_point[moving, None], k.ref[moving] - self.origin0[b], k.ref[moving])
        lever[moving] = np.einsum("hij,hj->hi", rotations[b], local)
        X[moving] = lever[moving] + np.where(k.is_point[moving, None], origins[b], 0.0)
        return X, lever

    def _handle_map(self, lever) -> np.ndarray:
        """(3H, n): handle displacement per body step (t, theta)."""
        k = self._compiled()
        T = k.T_translation.copy()
        h = k.moving
        r = lever[h]
        rows, cols = 3 * h, 6 * k.body[h] + 3
        # -skew(r): [[0, r2, -r1], [-r2, 0, r0], [r1, -r0, 0]]
        for (a, c, comp, sign) in ((0, 1, 2, 1.0), (0, 2, 1, -1.0), (1, 0, 2, -1.0),
                                   (1, 2, 0, 1.0), (2, 0, 1, 1.0), (2, 1, 0, -1.0)):
            T[rows + a, cols + c] = sign * r[:, comp]
        return T

    def _linearize(self, X, lever, scale, multipliers):
        """Energy gradient (n,), Lagrangian Hessian (n, n), constraint rows
        (mc, n) and violations (mc,) at the handles X."""
        k = self._compiled()
        Xf = X.ravel()
        c = k.A_energy @ Xf + k.b_energy
        w1 = k.k_energy * (c - k.c0_energy) + k.f_energy * np.where(k.scaled_energy, scale, 1.0)
        gX = k.A_energy.T @ w1                   # energy gradient per handle coordinate
        gL = gX + k.C_affine.T @ multipliers     # + constraint forces: geometric stiffness
        HX = k.H_affine.copy()
        C = k.C_affine.copy()
        violation = k.C_affine @ Xf + k.b_constraint
        for e, idx, rows in k.nonlinear:
            c, G, H = e.measure.evaluate(X)
            Gf = G.reshape(len(c), -1)
            if rows is not None:
                w1, w2 = multipliers[rows], None
                C[np.ix_(rows, idx)] = Gf
                violation[rows] = c
            else:
                w1 = e.stiffness * (c - e.reference) + e.preload * (scale if e.scaled else 1.0)
                w2 = e.stiffness
                gX[idx] += w1 @ Gf
            gL[idx] += w1 @ Gf
            block = np.einsum("r,rij->ij", w1, H.reshape(len(c), len(idx), len(idx)))
            if w2 is not None and np.any(w2):
                block += (Gf.T * w2) @ Gf
            HX[np.ix_(idx, idx)] += block
        T = self._handle_map(lever)
        hess = T.T @ HX @ T
        h = k.moving
        g, r = gL.reshape(-1, 3)[h], lever[h]
        geometric = (0.5 * (g[:, :, None] * r[:, None, :] + r[:, :, None] * g[:, None, :])
                     - np.einsum("hi,hi->h", g, r)[:, None, None] * np.eye(3))
        blocks = np.zeros((len(self.bodies), 3, 3))
        np.add.at(blocks, k.body[h], geometric)
        for b in range(len(self.bodies)):
            hess[6 * b + 3:6 * b + 6, 6 * b + 3:6 * b + 6] += blocks[b]
        return T.T @ gX, hess, C @ T, violation - k.c0_constraint

    def _free_body(self, kkt: np.ndarray) -> str:
        """The body that moves most in the KKT matrix's null space."""
        null = np.linalg.svd(kkt)[2][-1][:self.n].reshape(-1, 6)
        return self.bodies[int(np.argmax(np.abs(null).sum(axis=1)))]

    def _reference(self):
        k = self._compiled()
        return k.ref, k.lever0, len(k.c0_constraint)

    def point_map(self, handle: int, at: Equilibrium | None = None) -> np.ndarray:
        """(3, n): the handle's displacement per body step at the reference
        (or at the equilibrium ``at``)."""
        lever = self._reference()[1] if at is None else \
            self._pose_handles(at.origins_mm, at.rotations)[1]
        return self._handle_map(lever)[3 * handle:3 * handle + 3]

    def rotation_map(self, body: str) -> np.ndarray:
        """(3, n): the body's rotation per body step."""
        R = np.zeros((3, self.n))
        b = self.bodies.index(body)
        R[:, 6 * b + 3:6 * b + 6] = np.eye(3)
        return R

    def tangent_compliance(self, loads: np.ndarray | None = None) -> np.ndarray:
        """Body steps (n, m) of the reference under small generalized loads
        (n, m), by the linearized problem [[K, C^T], [C, 0]] (K the stiffness
        at the unloaded reference); default: the model's own loads and
        preloads at factor 1 (n, 1), the first-order estimate of
        :meth:`solve`."""
        grad0, grad1, K, C = self._at_reference()
        m = len(C)
        if loads is None:
            loads = -(grad1 - grad0)[:, None]
        return self._kkt_solve(K, C, np.vstack([loads, np.zeros((m, loads.shape[1]))]))[:self.n]

    def _at_reference(self):
        """(energy gradient at load factor 0 and 1, stiffness, constraint
        rows) at the unloaded reference, computed once per model: the K&C
        tangent and the first Newton step of a solve share it (the gradient
        is affine in the load factor)."""
        k = self._compiled()
        if getattr(k, "reference_linearization", None) is None:
            X, lever, m = self._reference()
            grad0, K, C, _ = self._linearize(X, lever, 0.0, np.zeros(m))
            grad1 = self._linearize(X, lever, 1.0, np.zeros(m))[0]
            k.reference_linearization = (grad0, grad1, K, C)
        return k.reference_linearization

    def compliance_at(self, at: Equilibrium, loads: np.ndarray) -> np.ndarray:
        """Body steps (n, m) under small extra generalized loads (n, m) about
        the loaded equilibrium ``at``: its exact tangent stiffness (material
        plus the preload's geometric stiffness, with its multipliers)."""
        held = getattr(self, "_solved", None)
        if held is not None and held[0] is at:
            K, C = held[1], held[2]
        else:
            X, lever = self._pose_handles(at.origins_mm, at.rotations)
            _, K, C, _ = self._linearize(X, lever, 1.0, at.multipliers)
        m = len(at.multipliers)
        return self._kkt_solve(K, C, np.vstack([loads, np.zeros((m, loads.shape[1]))]))[:self.n]

    def _kkt_solve(self, K, C, rhs):
        m = len(C)
        A = np.zeros((self.n + m, self.n + m))
        A[:self.n, :self.n] = K
        A[:self.n, self.n:] = C.T
        A[self.n:, :self.n] = C
        try:
            solution = np.linalg.solve(A, rhs)
        except np.linalg.LinAlgError:
            solution = None
        if solution is None or not np.all(np.isfinite(solution)):
            raise self._failure()
        return solution

    def _failure(self, reached: float = 0.0, at: tuple | None = None) -> SuspkitInputError:
        """Why a solve failed: a body the model does not hold (a null
        direction of the tangent problem), or loads beyond its reach: no
        equilibrium past the load factor ``reached`` (floored to 0.1 %, so
        that a path stopped short of the load never reads 100 %), where the
        tangent stiffness of the last equilibrium ``at`` (origins,
        rotations, multipliers) runs out: the body that moves most in its
        softest mode is named."""
        _, _, K, C = self._at_reference()
        m = len(C)
        A = np.block([[K, C.T], [C, np.zeros((m, m))]])
        sv = np.linalg.svd(A, compute_uv=False)
        if sv[-1] <= 1e-13 * sv[0]:
            return SuspkitInputError(f"the compliant model is not held: {self._free_body(A)} "
                                     "can move freely (give its bushings a rate, or make a "
                                     "pivot rigid)")
        if at is not None:
            X, lever = self._pose_handles(at[0], at[1])
            _, K, C, _ = self._linearize(X, lever, reached, at[2])
        percent = math.floor(1000.0 * reached) / 10.0
        return SuspkitInputError(f"no compliant equilibrium past {percent:g}% of the load: "
                                 f"the {self._softest_body(K, C)} gives way there (its "
                                 "stiffness runs out: the bushings are too soft to hold it; "
                                 "check their rates)")

    def _softest_body(self, K: np.ndarray, C: np.ndarray) -> str:
        """The body that moves most (mm, rotations as mm at 1 m) in the
        softest mode of the stiffness K on the constraints' tangent space
        (C's null space)."""
        _, s, vt = np.linalg.svd(C) if len(C) else (None, np.zeros(0), np.eye(self.n))
        rank = int(np.sum(s > 1e-12 * s.max())) if len(s) else 0
        null = vt[rank:].T
        reduced = null.T @ K @ null
        mode = (null @ np.linalg.eigh(0.5 * (reduced + reduced.T))[1][:, 0]).reshape(-1, 6)
        size = np.maximum(np.abs(mode[:, :3]).max(axis=1), 1000.0 * np.abs(mode[:, 3:]).max(axis=1))
        return self.bodies[int(np.argmax(size))]

    def solve(self, max_iterations: int = 30, step_tol_mm: float = 1e-9,
              first_increment: float = 1.0, min_increment: float = 1.0 / 256) -> Equilibrium:
        """The equilibrium under the full loads (factor 1), continued from
        the reference with adaptive increments (the first ``first_increment``;
        a failed one is quartered, a converged one doubles the next). Steps
        are measured in mm, rotations as mm at 1 m."""
        B = len(self.bodies)
        origins = self.origin0.copy()
        rotations = np.tile(np.eye(3), (B, 1, 1))
        m = len(self._compiled().c0_constraint)
        lam = np.zeros(m)
        done, increment, iterations, increments = 0.0, first_increment, 0, 0
        history: list[float] = []
        while done < 1.0:
            target = min(1.0, done + increment)
            trial = self._newton(origins, rotations, lam, done, target, max_iterations,
                                 step_tol_mm)
            if trial is None:
                increment /= 4.0
                if increment < min_increment:
                    raise self._failure(done, (origins, rotations, lam))
                continue
            origins, rotations, lam, its, history = trial
            iterations += its
            increments += 1
            done = target
            increment = min(1.0, 2.0 * increment)
        X, lever = self._pose_handles(origins, rotations)
        grad, K, C, _ = self._linearize(X, lever, 1.0, lam)
        residual = float(np.abs(grad + C.T @ lam).max()) if self.n else 0.0
        eq = Equilibrium(origins, rotations, X, self._forces(X, lam),
                         iterations, increments, residual, tuple(history), lam.copy())
        self._solved = (eq, K, C)            # its tangent, for compliance_at
        return eq

    def _newton(self, origins, rotations, lam, start, scale, max_iterations, step_tol_mm):
        """Newton from the equilibrium at load factor ``start`` to ``scale``;
        the first step is the predictor on the tangent of the start (its
        stiffness with its own multipliers), None when it does not converge."""
        origins, rotations = origins.copy(), rotations.copy()
        history = []
        for iteration in range(1, max_iterations + 1):
            if iteration == 1 and start == 0.0:       # from the reference: its tangent
                grad0, grad1, K, C = self._at_reference()
                grad, violation = grad0 + scale * (grad1 - grad0), np.zeros(len(C))
            else:
                X, lever = self._pose_handles(origins, rotations)
                grad, K, C, violation = self._linearize(X, lever, scale, lam)
                if iteration == 1 and start != scale:
                    K = self._linearize(X, lever, start, lam)[1]
            rhs = -np.concatenate([grad, violation])
            solution = self._kkt_solve(K, C, rhs)
            step = solution[:self.n].reshape(-1, 6)
            lam = solution[self.n:]
            size = float(max(np.abs(step[:, :3]).max(initial=0.0),
                             1000.0 * np.abs(step[:, 3:]).max(initial=0.0)))
            history.append(size)
            if not np.isfinite(size) or size > 200.0:
                return None
            origins = origins + step[:, :3]
            for b in range(len(self.bodies)):
                rotations[b] = rotation(step[b, 3:]) @ rotations[b]
            if size <= step_tol_mm:
                return origins, rotations, lam, iteration, history
        return None

    def _forces(self, X, lam) -> dict[str, np.ndarray]:
        """Each element's force per row at the handles X (multipliers lam)."""
        rows = self._compiled().rows
        return {e.name: lam[rows[id(e)]].copy() if e.stiffness is None else
                e.stiffness * (e.measure.evaluate(X)[0] - e.reference) + e.preload
                for e in self.elements}

    @staticmethod
    def forces_on_handles(element: Element, eq: Equilibrium) -> dict[int, np.ndarray]:
        """The force (N, world) the element applies to each of its handles in
        the equilibrium ``eq`` (for a point handle; for direction handles a
        moment-like vector)."""
        _, G, _ = element.measure.evaluate(eq.handles_mm)
        force = eq.forces[element.name]
        return {h: -force @ G[:, i] for i, h in enumerate(element.measure.handles)}
