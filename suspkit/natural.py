"""Mechanisms in natural coordinates: the independent reference formulation.

A :class:`Mechanism` is pure data: the design position of every point, which
points are fixed to the chassis, the rigid bodies (each a set of points), the
two-force links (a distance between two points), the point-on-line joints,
the drivers and the sliders. Every point of a moving body is an unknown
(x, y, z); a point listed in two bodies is a ball joint, two shared points
are a hinge, a body holding two chassis points turns about their line. There
are no angles and no joint frames: the constraints are

- *dot rows* ``((P_i - P_j) . (P_k - P_l) - c) / s``: a distance (i = k,
  j = l, c = L^2, s = 2 L, so the row is the length error in mm to first
  order), the rigidity of a body (distances between three basis points), a
  point-on-line joint (the point's offset from the line along two body-fixed
  normals) or the spin lock of a universal joint;
- *combination rows* ``P_d - P_a - alpha u - beta v - gamma u x v``
  (u = P_b - P_a, v = P_c - P_a): every further point of a body is fixed to
  the body's three basis points (three rows, mm);
- *drivers* ``P . e - P0 . e - s_k``: a coordinate of a point set to its design
  value plus the driver value ``s_k`` (wheel-center height);
- *sliders*: points translated by ``s_k`` along an axis (a steering rack);
  they are given, not unknowns.

Points whose name starts with ``~`` are virtual: body-fixed helpers (the
spin-axis tip, strut normals, a universal joint's cross axis, a load frame)
that no hardpoint file names.

:class:`NaturalModel` evaluates the rows and their exact Jacobian, solves a
path of driver values by Newton continuation (scipy's LU factorisation,
``least_squares`` with the analytic Jacobian as the fallback), and gives the
tangent and the constraint Jacobian that the statics (Lagrange multipliers) and
the steering axis (null space with the steering link removed) read.

Frame: whatever frame the points are given in (suspkit: ISO 8855 vehicle frame,
mm); driver values in mm. Nothing here knows a suspension type.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.linalg import lu_factor, lu_solve
from scipy.optimize import least_squares

MAX_STEP = 5.0           # continuation sub-step of any driver (mm)
MIN_STEP = 0.01          # smallest sub-step tried before a state counts as unreachable
CONVERGED = 1e-9         # largest row residual (mm) accepted
NEWTON_ITERATIONS = 25
_C1, _C2 = [1, 2, 0], [2, 0, 1]   # cross product u x v = u[C1] v[C2] - u[C2] v[C1]


@dataclass(frozen=True)
class Body:
    """A rigid body: the points it carries (chassis points of its pivots
    included). ``pivot``: two chassis points whose line it turns about, in the
    order of the statics' axial split (the first point's share)."""

    name: str
    points: tuple[str, ...]
    pivot: tuple[str, str] | None = None


@dataclass(frozen=True)
class Link:
    """A two-force link: the distance between points ``a`` and ``b`` is its
    design length. ``steering``: the link that sets the toe (tie rod, toe link)."""

    name: str
    a: str
    b: str
    steering: bool = False


@dataclass(frozen=True)
class OnLine:
    """Point ``point`` (of another body or the chassis) stays on the line of
    ``body`` through ``origin`` along the design direction origin -> point
    (a telescopic strut: the top mount on the upright's strut axis)."""

    name: str
    point: str
    body: str
    origin: str


@dataclass(frozen=True)
class Universal:
    """A universal joint between the chassis and ``body`` at point ``at``:
    ``cross`` (chassis-fixed) stays perpendicular to ``spin`` (body-fixed),
    both given as points at ``at`` + 100 mm along the axis at design."""

    name: str
    body: str
    at: str
    cross: str
    spin: str


@dataclass(frozen=True)
class Driver:
    """``point . axis`` equals its design value plus driver value ``index``."""

    name: str
    point: str
    axis: tuple[float, float, float]
    index: int


@dataclass(frozen=True)
class Slider:
    """Points translated by driver value ``index`` along ``axis`` (a rack)."""

    name: str
    points: tuple[str, ...]
    axis: tuple[float, float, float]
    index: int


@dataclass(frozen=True)
class Mechanism:
    """A mechanism description (see the module docstring). ``design``: every
    point's design position, virtual ones included (mm); ``ground``: the
    chassis points; ``drivers`` with ``n_drivers`` driver values."""

    design: dict
    ground: frozenset
    bodies: tuple[Body, ...]
    links: tuple[Link, ...] = ()
    on_lines: tuple[OnLine, ...] = ()
    universals: tuple[Universal, ...] = ()
    drivers: tuple[Driver, ...] = ()
    sliders: tuple[Slider, ...] = ()
    n_drivers: int = 1

    def body(self, name: str) -> Body:
        return next(b for b in self.bodies if b.name == name)


class NotReached(Exception):
    """A state the continuation could not reach: ``values`` the driver values."""

    def __init__(self, values: np.ndarray, residual: float):
        self.values = values
        self.residual = residual
        super().__init__(f"not reached at {values} (residual {residual:.2e})")


def _skew(v: np.ndarray) -> np.ndarray:
    """(N, 3) -> (N, 3, 3) cross-product matrices."""
    s = np.zeros(v.shape[:-1] + (3, 3))
    s[..., 0, 1], s[..., 0, 2] = -v[..., 2], v[..., 1]
    s[..., 1, 0], s[..., 1, 2] = v[..., 2], -v[..., 0]
    s[..., 2, 0], s[..., 2, 1] = -v[..., 1], v[..., 0]
    return s


def _basis(names: list[str], design: dict, fixed: set) -> tuple[str, str, str]:
    """Three points of a body spanning it well, the body's chassis points first
    (a hinge's two pivots, a ball joint's center), then real before virtual
    points: the farthest pair, then the point farthest from their line."""
    ranked = ([n for n in names if n in fixed] + [n for n in names if n not in fixed
                                                  and not n.startswith("~")]
              + [n for n in names if n not in fixed and n.startswith("~")])
    pts = np.array([design[n] for n in ranked])
    d = np.linalg.norm(pts[:, None] - pts[None], axis=2)
    n_fixed = min(sum(n in fixed for n in names), 2)
    if n_fixed == 2:
        sub = d[:sum(n in fixed for n in names), :sum(n in fixed for n in names)]
        i, j = np.unravel_index(np.argmax(sub), sub.shape)
    elif n_fixed == 1:
        i, j = 0, int(np.argmax(d[0]))
    else:
        i, j = np.unravel_index(np.argmax(d), d.shape)
    area = np.linalg.norm(np.cross(pts - pts[i], pts[j] - pts[i]), axis=1)
    real = np.array([not n.startswith("~") for n in ranked])
    if np.max(area[real]) >= 1e-3 * d[i, j] ** 2:
        area = np.where(real, area, 0.0)
    k = int(np.argmax(area))
    if area[k] < 1e-6 * d[i, j] ** 2:
        raise ValueError(f"the points {', '.join(names)} of a body lie on one line")
    return ranked[i], ranked[j], ranked[k]


class NaturalModel:
    """The compiled rows of a :class:`Mechanism`.

    ``names``: every point (index order of the position array ``X``, (n, 3)
    mm); ``unknown``: indices of the unknown points. Row groups (``owner`` of
    each row): a body's rigidity rows carry the body's name, a link's row its
    name, a joint's rows its name, a driver row the driver's name.
    """

    def __init__(self, mech: Mechanism):
        self.mech = mech
        design = mech.design
        self.names = list(design)
        self.index = {n: i for i, n in enumerate(self.names)}
        self.X0 = np.array([design[n] for n in self.names], dtype=float)
        slid = {p for s in mech.sliders for p in s.points}
        self.given = set(mech.ground) | slid
        moving = []
        for body in mech.bodies:
            moving += [p for p in body.points if p not in self.given and p not in moving]
        for link in mech.links:
            moving += [p for p in (link.a, link.b) if p not in self.given and p not in moving]
        self.unknown = np.array([self.index[p] for p in moving], dtype=int)
        self.unknown_names = moving
        self.columns = (3 * self.unknown[:, None] + np.arange(3)).ravel()
        dot, comb, owners_dot, owners_comb = [], [], [], []
        self.basis = {}
        self._built: list[set] = []
        for body in mech.bodies:
            self._body_rows(body, dot, comb, owners_dot, owners_comb)
        for link in mech.links:
            dot.append(self._distance(link.a, link.b))
            owners_dot.append(link.name)
        for joint in mech.on_lines:
            self._on_line_rows(joint, dot, owners_dot)
        for joint in mech.universals:
            i, c, s = (self.index[n] for n in (joint.at, joint.cross, joint.spin))
            dot.append((s, i, c, i, 0.0, float(np.linalg.norm(self.X0[c] - self.X0[i]))))
            owners_dot.append(joint.name)
        self.dot = np.array(dot, dtype=float).reshape(-1, 6)
        self.dot_idx = self.dot[:, :4].astype(int)
        self.comb = comb
        self.comb_idx = np.array([c[:4] for c in comb], dtype=int).reshape(-1, 4)
        self.comb_coef = np.array([c[4:] for c in comb], dtype=float).reshape(-1, 3)
        self.drv_idx = np.array([self.index[d.point] for d in mech.drivers], dtype=int)
        self.drv_axis = np.array([d.axis for d in mech.drivers], dtype=float).reshape(-1, 3)
        self.drv_k = np.array([d.index for d in mech.drivers], dtype=int)
        self.drv_design = np.einsum("ij,ij->i", self.X0[self.drv_idx], self.drv_axis)
        self.owner = (owners_dot + [o for o in owners_comb for _ in range(3)]
                      + [d.name for d in mech.drivers])
        self.n_dot, self.n_comb = len(self.dot), len(comb)
        self.n_rows = self.n_dot + 3 * self.n_comb + len(mech.drivers)
        self.slide = np.zeros((len(self.names), mech.n_drivers, 3))
        for s in mech.sliders:
            for p in s.points:
                self.slide[self.index[p], s.index] = s.axis
        self.slide_flat = self.slide.transpose(0, 2, 1).reshape(-1, mech.n_drivers)
        self._scatter()

    # -- row construction ---------------------------------------------------------------
    def _distance(self, a: str, b: str) -> tuple:
        i, j = self.index[a], self.index[b]
        length = float(np.linalg.norm(self.X0[i] - self.X0[j]))
        if length < 1e-9:
            raise ValueError(f"{a} and {b} coincide: a link of zero length")
        return (i, j, i, j, length**2, 2.0 * length)

    def _combination(self, d: str, basis: tuple[str, str, str]) -> tuple:
        a, b, c = (self.index[n] for n in basis)
        u, v = self.X0[b] - self.X0[a], self.X0[c] - self.X0[a]
        coef = np.linalg.solve(np.column_stack([u, v, np.cross(u, v)]),
                               self.X0[self.index[d]] - self.X0[a])
        return (self.index[d], a, b, c, *coef)

    def _body_rows(self, body: Body, dot, comb, owners_dot, owners_comb) -> None:
        names = list(dict.fromkeys(body.points))
        basis = _basis(names, self.mech.design, self.given)
        if sum(n in self.given for n in names) > 2:
            raise ValueError(f"body {body.name} holds more than two chassis points")
        self.basis[body.name] = basis
        for x, y in ((0, 1), (0, 2), (1, 2)):
            if basis[x] in self.given and basis[y] in self.given:
                continue
            if any(basis[x] in done and basis[y] in done for done in self._built):
                continue                  # a hinge: that distance is held by the other body
            dot.append(self._distance(basis[x], basis[y]))
            owners_dot.append(body.name)
        for name in names:
            if name not in basis and name not in self.given:
                comb.append(self._combination(name, basis))
                owners_comb.append(body.name)
        self._built.append(set(names))

    def _on_line_rows(self, joint: OnLine, dot, owners_dot) -> None:
        t, o = self.index[joint.point], self.index[joint.origin]
        for k in (1, 2):
            dot.append((t, o, self.index[f"~{joint.name}~n{k}"], o, 0.0, 100.0))
            owners_dot.append(joint.name)

    # -- evaluation -----------------------------------------------------------------------
    def _scatter(self) -> None:
        """Flat Jacobian positions of every row entry (built once; the
        Jacobian is one ``np.bincount`` of these with the entries' values)."""
        width = 3 * len(self.names)
        xyz = np.arange(3)
        rows = np.arange(self.n_dot)[:, None] * width
        self._dot_flat = np.concatenate([(rows + 3 * self.dot_idx[:, t:t + 1] + xyz).ravel()
                                         for t in range(4)])
        m = (self.n_dot + 3 * np.arange(self.n_comb))[:, None, None] + xyz[None, :, None]
        self._comb_flat = np.concatenate([
            (m * width + 3 * self.comb_idx[:, t, None, None] + xyz[None, None, :]).ravel()
            for t in range(4)])
        start = self.n_dot + 3 * self.n_comb
        self._drv_flat = ((start + np.arange(len(self.drv_idx)))[:, None] * width
                          + 3 * self.drv_idx[:, None] + xyz).ravel()
        self._flat = np.concatenate([self._dot_flat, self._comb_flat, self._drv_flat])
        self._size = self.n_rows * width

    def positions(self, q: np.ndarray, values: np.ndarray) -> np.ndarray:
        """All points (n, 3) from the unknowns ``q`` and the driver values."""
        X = (self.X0.ravel() + self.slide_flat @ np.asarray(values, dtype=float)).reshape(-1, 3)
        X[self.unknown] = q.reshape(-1, 3)
        return X

    def residual_jacobian(self, X: np.ndarray, values, jacobian: bool = True):
        """Rows (n_rows,) mm and their Jacobian (n_rows, 3 n) with respect to
        every point's coordinates (chassis and slider points included). ``X``
        may carry leading state axes (S, n, 3) with ``values`` (S, n_drivers):
        then (S, n_rows) and (S, n_rows, 3 n)."""
        X = np.asarray(X, dtype=float)
        values = np.asarray(values, dtype=float)
        single = X.ndim == 2
        if single:
            X, values = X[None], values[None]
        i, j, k, l = self.dot_idx.T
        c, s = self.dot[:, 4], self.dot[:, 5]
        e1, e2 = X[:, i] - X[:, j], X[:, k] - X[:, l]
        r_dot = ((e1 * e2).sum(axis=-1) - c) / s
        d, a, b, cc = self.comb_idx.T
        alpha, beta, gamma = (col[:, None] for col in self.comb_coef.T)
        u, v = X[:, b] - X[:, a], X[:, cc] - X[:, a]
        uxv = u[..., _C1] * v[..., _C2] - u[..., _C2] * v[..., _C1]
        r_comb = (X[:, d] - X[:, a] - alpha * u - beta * v - gamma * uxv).reshape(len(X), -1)
        r_drv = ((X[:, self.drv_idx] * self.drv_axis).sum(axis=-1) - self.drv_design
                 - values[:, self.drv_k])
        r = np.concatenate([r_dot, r_comb, r_drv], axis=1)
        if not jacobian:
            return (r[0] if single else r), None
        g1, g2 = e2 / s[:, None], e1 / s[:, None]
        n_states = len(X)
        parts = [g1, -g1, g2, -g2]
        if self.n_comb:
            eye = np.eye(3)
            sv, su = _skew(v), _skew(u)
            g = gamma[:, :, None]
            parts += [np.broadcast_to(eye, sv.shape),
                      (alpha + beta - 1.0)[:, :, None] * eye - g * (sv - su),
                      -alpha[:, :, None] * eye + g * sv,
                      -beta[:, :, None] * eye - g * su]
        parts.append(np.broadcast_to(self.drv_axis, (n_states,) + self.drv_axis.shape))
        weights = np.concatenate([part.reshape(n_states, -1) for part in parts], axis=1)
        flat = (self._flat + self._size * np.arange(n_states)[:, None]).ravel()
        J = np.bincount(flat, weights=weights.ravel(), minlength=self._size * n_states)
        J = J.reshape(n_states, self.n_rows, -1)
        return (r[0], J[0]) if single else (r, J)

    def driver_jacobian(self, J: np.ndarray) -> np.ndarray:
        """d(rows)/d(driver values) (n_rows, n_drivers) at fixed unknowns."""
        out = J @ self.slide_flat
        start = self.n_dot + 3 * self.n_comb
        out[start + np.arange(len(self.drv_idx)), self.drv_k] -= 1.0
        return out

    # -- solving --------------------------------------------------------------------------
    def newton(self, q: np.ndarray, values: np.ndarray,
               fallback: bool = True) -> tuple[np.ndarray, float, np.ndarray | None]:
        """Unknowns solving every row at ``values`` from the start ``q``, the
        largest row residual (mm) and the Jacobian there (None after the
        fallback). Newton steps with an LU factorisation of the exact Jacobian;
        ``scipy.optimize.least_squares`` (analytic Jacobian) where Newton does
        not converge and ``fallback`` is set."""
        best = (np.inf, q, None)
        for _ in range(NEWTON_ITERATIONS):
            r, J = self.residual_jacobian(self.positions(q, values), values)
            err = float(np.max(np.abs(r)))
            if err < best[0]:
                best = (err, q, J)
            if err < 1e-11 or not np.isfinite(err):
                break
            try:
                q = q - lu_solve(lu_factor(J[:, self.columns], check_finite=False), r,
                                 check_finite=False)
            except (ValueError, np.linalg.LinAlgError):
                break
        err, q, J = best
        if err < CONVERGED or not fallback:
            return q, err, J

        def fun(x):
            return self.residual_jacobian(self.positions(x, values), values, jacobian=False)[0]

        def jac(x):
            return self.residual_jacobian(self.positions(x, values), values)[1][:, self.columns]

        fit = least_squares(fun, q, jac=jac, method="lm", xtol=1e-15, ftol=1e-15, gtol=1e-15,
                            max_nfev=50)
        return fit.x, float(np.max(np.abs(fun(fit.x)))), None

    def tangent(self, q: np.ndarray, values: np.ndarray, J: np.ndarray | None = None
                ) -> np.ndarray:
        """dq / d(driver values) (3 n_unknown, n_drivers) at a solved state
        (``J``: the Jacobian there, when the caller has it)."""
        if J is None:
            _, J = self.residual_jacobian(self.positions(q, values), values)
        return -np.linalg.solve(J[:, self.columns], self.driver_jacobian(J))

    def walk(self, targets: np.ndarray, start: tuple | None = None):
        """Solve the driver values ``targets`` (N, n_drivers) in order by
        continuation from the design pose (or ``start`` = (q, values)), each
        sub-step at most MAX_STEP in every driver along a tangent predictor,
        halved down to MIN_STEP where the state is not reached (then
        :class:`NotReached` with the values where it stopped). Yields the
        unknowns of each target."""
        if start is None:
            q, here = self.X0[self.unknown].ravel().copy(), np.zeros(self.mech.n_drivers)
        else:
            q, here = start[0].copy(), np.asarray(start[1], dtype=float).copy()
        tangent = self.tangent(q, here)
        for target in np.atleast_2d(np.asarray(targets, dtype=float)):
            step = MAX_STEP
            while np.any(here != target):
                gap = target - here
                reach = float(np.max(np.abs(gap)))
                nxt = target if reach <= step else here + gap * (step / reach)
                solved, err, J = self.newton(q + tangent @ (nxt - here), nxt, fallback=False)
                if not err < CONVERGED:
                    solved, err, J = self.newton(q, nxt)
                if not err < CONVERGED:
                    if step <= MIN_STEP:
                        raise NotReached(nxt, err)
                    step /= 2.0
                    continue
                q, here = solved, nxt
                tangent = self.tangent(q, here, J)
            yield q.copy()

    # -- reconstruction from another solver's points --------------------------------------------
    def coordinates(self, points: dict, values) -> np.ndarray:
        """The full position array from states' real points (any solver):
        ``points`` name -> (3,) or (S, 3), ``values`` (n_drivers,) or (S,
        n_drivers); (n, 3) or (S, n, 3). Each virtual point is placed by the
        best rigid fit (Kabsch) of its body's other points from design to now;
        the virtual points of bodies whose other points are collinear are then
        solved from the rows (Gauss-Newton)."""
        values = np.asarray(values, dtype=float)
        single = values.ndim == 1
        values = np.atleast_2d(values)
        X = (self.X0.ravel()[None] + values @ self.slide_flat.T).reshape(len(values), -1, 3)
        for name, p in points.items():
            if name in self.index:
                X[:, self.index[name]] = p
        loose = []
        for body in self.mech.bodies:
            virtual = [p for p in body.points
                       if p.startswith("~") and p not in self.given and p not in points]
            if not virtual:
                continue
            known = [self.index[p] for p in body.points if p not in virtual]
            rot, ok = _fit_rotation(self.X0[known], X[:, known])
            c0, c1 = self.X0[known].mean(axis=0), X[:, known].mean(axis=1)
            placed = np.einsum("vk,sjk->svj", self.X0[[self.index[p] for p in virtual]] - c0, rot)
            X[:, [self.index[p] for p in virtual]] = placed + c1[:, None]
            if not ok:
                loose += [self.index[p] for p in virtual]
        if loose:
            cols = (3 * np.array(loose)[:, None] + np.arange(3)).ravel()
            for state, vals in zip(X, values, strict=True):
                for _ in range(8):
                    r, J = self.residual_jacobian(state, vals)
                    step = np.linalg.lstsq(J[:, cols], r, rcond=None)[0]
                    state.reshape(-1)[cols] -= step
                    if np.max(np.abs(step)) < 1e-13:
                        break
        return X[0] if single else X

    def free_motions(self, X: np.ndarray, values, release: set[str]) -> np.ndarray:
        """Motions of the unknowns (3 n_unknown, k), or (S, 3 n_unknown, k) for
        states (S, n, 3), that keep every row except the drivers and the row
        groups in ``release`` satisfied (to first order): the responses to a
        unit change of each of those rows, from the square Jacobian of the
        whole mechanism (so they span that null space exactly where the
        mechanism is not locked; a locked state raises LinAlgError)."""
        _, J = self.residual_jacobian(X, values)
        start = self.n_dot + 3 * self.n_comb
        free = [i for i, o in enumerate(self.owner) if o in release or i >= start]
        unit = np.zeros((self.n_rows, len(free)))
        unit[free, np.arange(len(free))] = 1.0
        return np.linalg.solve(J[..., self.columns], unit)


def _fit_rotation(a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, bool]:
    """Rotations R (S, 3, 3) with (a - mean a) R^T ~ (b_s - mean b_s) (Kabsch,
    proper) for points a (k, 3) and b (S, k, 3), and whether the points span
    a plane (else the rotation about their line is arbitrary)."""
    a0 = a - a.mean(axis=0)
    b0 = b - b.mean(axis=1, keepdims=True)
    u, sv, vt = np.linalg.svd(np.einsum("ski,kj->sij", b0, a0))
    sign = np.where(np.linalg.det(u @ vt) < 0.0, -1.0, 1.0)
    fix = np.ones((len(b), 3))
    fix[:, 2] = sign
    rot = (u * fix[:, None, :]) @ vt
    return rot, bool(np.all(sv[:, 1] > 1e-9 * np.maximum(sv[:, 0], 1e-300)))


def on_line_normals(design: dict, joint: OnLine) -> dict:
    """The two virtual body points an :class:`OnLine` joint needs (``origin``
    + 100 mm along two normals of its line), to add to ``design`` and to the
    body's points."""
    axis = design[joint.point] - design[joint.origin]
    axis = axis / np.linalg.norm(axis)
    ref = np.array([1.0, 0.0, 0.0]) if abs(axis[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    n1 = np.cross(axis, ref)
    n1 /= np.linalg.norm(n1)
    return {f"~{joint.name}~n1": design[joint.origin] + 100.0 * n1,
            f"~{joint.name}~n2": design[joint.origin] + 100.0 * np.cross(axis, n1)}


def twist(points: np.ndarray, velocities: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Rigid motion (omega, v at the origin) best fitting point velocities
    ``v_i = v + omega x p_i`` (least squares; (k, 3) arrays, or (S, k, 3) for
    S states: then (S, 3) each)."""
    single = points.ndim == 2
    if single:
        points, velocities = points[None], velocities[None]
    A = np.zeros(points.shape[:2] + (3, 6))
    A[..., :3] = -_skew(points)                    # omega x p = -[p]x omega
    A[..., 3:] = np.eye(3)
    A = A.reshape(len(points), -1, 6)
    At = np.swapaxes(A, 1, 2)
    sol = np.linalg.solve(At @ A, (At @ velocities.reshape(len(points), -1, 1)))[..., 0]
    return (sol[0, :3], sol[0, 3:]) if single else (sol[:, :3], sol[:, 3:])


def zero_pitch_axes(t1: tuple, t2: tuple) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The pure rotations (zero pitch, omega != 0) in the span of two twists
    (omega, v at the origin), for S states ((S, 3) arrays): (points on the
    axes nearest the origin (S, 2, 3), unit directions (S, 2, 3), valid
    (S, 2)); a state whose span holds no real zero-pitch line, or a candidate
    that is a translation, is not valid."""
    (w1, v1), (w2, v2) = t1, t2
    a, c = (w1 * v1).sum(-1), (w2 * v2).sum(-1)
    b = 0.5 * ((w1 * v2).sum(-1) + (w2 * v1).sum(-1))
    radius = np.hypot(0.5 * (a - c), b)
    real = (radius > 0.0) & (np.abs(0.5 * (a + c)) <= radius)
    phi = np.arctan2(b, 0.5 * (a - c))
    half = np.arccos(np.clip(-0.5 * (a + c) / np.where(real, radius, 1.0), -1.0, 1.0))
    angle = 0.5 * (phi[:, None] + np.array([1.0, -1.0]) * half[:, None])      # (S, 2)
    cos, sin = np.cos(angle)[..., None], np.sin(angle)[..., None]
    w = cos * w1[:, None] + sin * w2[:, None]
    v = cos * v1[:, None] + sin * v2[:, None]
    size = np.linalg.norm(w, axis=-1)
    valid = real[:, None] & (size > 1e-12 * np.maximum(np.linalg.norm(v, axis=-1), 1e-300))
    safe = np.where(valid, size, 1.0)[..., None]
    wxv = w[..., _C1] * v[..., _C2] - w[..., _C2] * v[..., _C1]
    return wxv / safe**2, w / safe, valid
