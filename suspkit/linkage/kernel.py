"""Loop-closure kinematics of a :class:`~suspkit.linkage.solver.Linkage`, written for numba:
forward kinematics, Pinocchio's world joint Jacobian, the square system's
residual and Jacobian (loop points, K wheel-center z drivers: a corner's travel,
an axle's left and right travels; the rack driver), Pinocchio's
integrate, and one converged state (Newton, then the exact tangent and
det J). The hot loop of a solve, written once for the joint kinds of
:mod:`suspkit.linkage.topology`; tests/test_kernel.py checks it against
Pinocchio's own functions on every shipped corner.

The functions here are plain Python; :mod:`suspkit.linkage.backend` runs them
as they are (interpreted: no compile, no numba import, about 2 ms a state) or
compiled by numba with a disk cache (about 20 us a state after a one-time
compile), whichever the work at hand is cheaper with. Both run the same code.

Conventions are Pinocchio's (so a Motion's q and tangent mean what they
meant): joint frames with the identity rotation at design, placed at
``offset`` from the parent joint's frame; revolute and prismatic about/along
one unit axis, universal R(a1, q0) R(a2, q1), spherical a unit quaternion
(x, y, z, w) with its velocity in the child frame, integrated as q * exp(v).
World joint Jacobian columns: (p x w, w) for a rotation axis w through the
joint origin p, (R a, 0) for a slide. mm, rad.
"""

from __future__ import annotations

import math

import numpy as np

REVOLUTE, PRISMATIC, SPHERICAL, UNIVERSAL = 0, 1, 2, 3
KINDS = {"revolute": REVOLUTE, "prismatic": PRISMATIC, "spherical": SPHERICAL,
         "universal": UNIVERSAL}

OK, DIVERGED, SINGULAR = 0, 1, 2
SCRATCH = 42   # floats of the scratch buffer an evaluation works in


def _axis_rotation(a, angle, out):
    """Rotation (3, 3) by ``angle`` about the unit axis ``a`` (Rodrigues)."""
    c, s = math.cos(angle), math.sin(angle)
    k = 1.0 - c
    x, y, z = a[0], a[1], a[2]
    out[0, 0] = c + k * x * x
    out[0, 1] = k * x * y - s * z
    out[0, 2] = k * x * z + s * y
    out[1, 0] = k * x * y + s * z
    out[1, 1] = c + k * y * y
    out[1, 2] = k * y * z - s * x
    out[2, 0] = k * x * z - s * y
    out[2, 1] = k * y * z + s * x
    out[2, 2] = c + k * z * z


def _quaternion_rotation(q, i, out):
    x, y, z, w = q[i], q[i + 1], q[i + 2], q[i + 3]
    out[0, 0] = 1.0 - 2.0 * (y * y + z * z)
    out[0, 1] = 2.0 * (x * y - z * w)
    out[0, 2] = 2.0 * (x * z + y * w)
    out[1, 0] = 2.0 * (x * y + z * w)
    out[1, 1] = 1.0 - 2.0 * (x * x + z * z)
    out[1, 2] = 2.0 * (y * z - x * w)
    out[2, 0] = 2.0 * (x * z - y * w)
    out[2, 1] = 2.0 * (y * z + x * w)
    out[2, 2] = 1.0 - 2.0 * (x * x + y * y)


def _matmul3(a, b, out):
    for r in range(3):
        for c in range(3):
            out[r, c] = a[r, 0] * b[0, c] + a[r, 1] * b[1, c] + a[r, 2] * b[2, c]


def forward(kind, parent, iq, offset, axes, q, rotation, translation, scratch):
    """World placements (rotation (J, 3, 3), translation (J, 3)) of every joint
    frame at q; joints ordered parents first, parent -1 = the chassis.
    ``scratch``: at least SCRATCH floats (no allocation per call).

    Every array of this module is written element by element, never a whole row
    or slice at once (``a[k] = b``, ``a[:] = x``): numba compiles such an
    assignment with its broadcasting and shape-mismatch error code, seconds of
    the first compile; and every array argument is C-contiguous at every call
    (no ``a[:, c]`` views), so each function has one specialisation."""
    local = scratch[0:9].reshape((3, 3))
    tmp = scratch[9:18].reshape((3, 3))
    shift = scratch[18:21]
    for j in range(kind.shape[0]):
        k = kind[j]
        for r in range(3):
            shift[r] = offset[j, r]
        if k == REVOLUTE:
            _axis_rotation(axes[j, 0], q[iq[j]], local)
        elif k == PRISMATIC:
            for r in range(3):
                for c in range(3):
                    local[r, c] = 1.0 if r == c else 0.0
                shift[r] += axes[j, 0, r] * q[iq[j]]
        elif k == SPHERICAL:
            _quaternion_rotation(q, iq[j], local)
        else:
            _axis_rotation(axes[j, 0], q[iq[j]], tmp)
            _axis_rotation(axes[j, 1], q[iq[j] + 1], rotation[j])
            _matmul3(tmp, rotation[j], local)
        p = parent[j]
        if p < 0:
            for r in range(3):
                for c in range(3):
                    rotation[j, r, c] = local[r, c]
                translation[j, r] = shift[r]
        else:
            _matmul3(rotation[p], local, rotation[j])
            for r in range(3):
                translation[j, r] = (translation[p, r] + rotation[p, r, 0] * shift[0]
                                     + rotation[p, r, 1] * shift[1]
                                     + rotation[p, r, 2] * shift[2])


def _axis_column(jac, col, p, w0, w1, w2):
    """Column (p x w, w) of a rotation about the world axis w = (w0, w1, w2) through p."""
    jac[0, col] = p[1] * w2 - p[2] * w1
    jac[1, col] = p[2] * w0 - p[0] * w2
    jac[2, col] = p[0] * w1 - p[1] * w0
    jac[3, col] = w0
    jac[4, col] = w1
    jac[5, col] = w2


def joint_jacobian(kind, parent, iq, iv, axes, q, rotation, translation, jac, scratch):
    """Pinocchio's world joint Jacobian (6, nv) (data.J after
    computeJointJacobians) from the placements of :func:`forward`."""
    w = scratch[21:24]
    v = scratch[24:27]
    turn = scratch[27:36].reshape((3, 3))
    for j in range(kind.shape[0]):
        k = kind[j]
        p = parent[j]
        col = iv[j]
        origin = translation[j]
        if k == SPHERICAL:
            for c in range(3):
                _axis_column(jac, col + c, origin, rotation[j, 0, c], rotation[j, 1, c],
                             rotation[j, 2, c])
            continue
        a = axes[j, 0]
        for r in range(3):
            w[r] = a[r] if p < 0 else (rotation[p, r, 0] * a[0] + rotation[p, r, 1] * a[1]
                                       + rotation[p, r, 2] * a[2])
        if k == PRISMATIC:
            for r in range(3):
                jac[r, col] = w[r]
                jac[r + 3, col] = 0.0
            continue
        _axis_column(jac, col, origin, w[0], w[1], w[2])
        if k == UNIVERSAL:
            _axis_rotation(a, q[iq[j]], turn)
            b = axes[j, 1]
            for r in range(3):
                v[r] = turn[r, 0] * b[0] + turn[r, 1] * b[1] + turn[r, 2] * b[2]
            for r in range(3):
                w[r] = v[r] if p < 0 else (rotation[p, r, 0] * v[0] + rotation[p, r, 1] * v[1]
                                           + rotation[p, r, 2] * v[2])
            _axis_column(jac, col + 1, origin, w[0], w[1], w[2])


def _point(body, local, rotation, translation, out):
    """World position of a point given in its body's joint frame (-1: the chassis)."""
    for r in range(3):
        if body < 0:
            out[r] = local[r]
        else:
            out[r] = (translation[body, r] + rotation[body, r, 0] * local[0]
                      + rotation[body, r, 1] * local[1] + rotation[body, r, 2] * local[2])


def _add_point_rows(body, x, sign, parent, iv, nvj, jac, out, row0):
    """out[row0:row0 + 3] += sign * the world velocity Jacobian of the body
    point at x: over the joints moving the body, v + w x x."""
    j = body
    while j >= 0:
        for col in range(iv[j], iv[j] + nvj[j]):
            out[row0, col] += sign * (jac[0, col] + jac[4, col] * x[2] - jac[5, col] * x[1])
            out[row0 + 1, col] += sign * (jac[1, col] + jac[5, col] * x[0] - jac[3, col] * x[2])
            out[row0 + 2, col] += sign * (jac[2, col] + jac[3, col] * x[1] - jac[4, col] * x[0])
        j = parent[j]


def _add_point_z_row(body, x, parent, iv, nvj, jac, out, row):
    """out[row] += the z row of :func:`_add_point_rows` (a driver's row)."""
    j = body
    while j >= 0:
        for col in range(iv[j], iv[j] + nvj[j]):
            out[row, col] += jac[2, col] + jac[3, col] * x[1] - jac[4, col] * x[0]
        j = parent[j]


def evaluate(kind, parent, iq, iv, nvj, offset, axes, loop_a, loop_b, local_a, local_b,
             driver_body, driver_local, rack_iq, rack_iv, q, inputs,
             rotation, translation, jac, system, minus_r, scratch):
    """Fill the square system's Jacobian ``system`` and minus its residual
    ``minus_r`` at q; return |r|^2. Rows: the loop points (of body a minus
    body b), then one row per driver d (the z of the point
    ``driver_local[d, :3]`` of the moving body ``driver_body[d]``, in its joint
    frame, minus its design z ``driver_local[d, 3]`` minus ``inputs[d]``: a
    corner's wheel-center travel, an axle's left and right ones), then
    (``rack_iq >= 0``) the rack row (that joint coordinate minus the last
    input). ``inputs`` (K + 1,): the K driver travels (mm) and the
    rack (mm; ignored without a rack row). Leaves the placements and the joint
    Jacobian of q in their buffers."""
    forward(kind, parent, iq, offset, axes, q, rotation, translation, scratch)
    # (no zeroing of jac: joint_jacobian writes every column of every joint)
    joint_jacobian(kind, parent, iq, iv, axes, q, rotation, translation, jac, scratch)
    for r in range(system.shape[0]):
        for c in range(system.shape[1]):
            system[r, c] = 0.0
    xa = scratch[36:39]
    xb = scratch[39:42]
    n_loops = loop_a.shape[0]
    for k in range(n_loops):
        _point(loop_a[k], local_a[k], rotation, translation, xa)
        _point(loop_b[k], local_b[k], rotation, translation, xb)
        for r in range(3):
            minus_r[3 * k + r] = xb[r] - xa[r]
        _add_point_rows(loop_a[k], xa, 1.0, parent, iv, nvj, jac, system, 3 * k)
        _add_point_rows(loop_b[k], xb, -1.0, parent, iv, nvj, jac, system, 3 * k)
    row = 3 * n_loops
    n_drivers = driver_body.shape[0]
    for d in range(n_drivers):
        b = driver_body[d]
        for r in range(3):          # the driver point (no array view: the hot loop)
            xa[r] = (translation[b, r] + rotation[b, r, 0] * driver_local[d, 0]
                     + rotation[b, r, 1] * driver_local[d, 1]
                     + rotation[b, r, 2] * driver_local[d, 2])
        minus_r[row + d] = driver_local[d, 3] + inputs[d] - xa[2]
        _add_point_z_row(driver_body[d], xa, parent, iv, nvj, jac, system, row + d)
    if rack_iq >= 0:
        minus_r[row + n_drivers] = inputs[n_drivers] - q[rack_iq]
        system[row + n_drivers, rack_iv] = 1.0
    res2 = 0.0
    for r in range(minus_r.shape[0]):
        res2 += minus_r[r] * minus_r[r]
    return res2


def integrate(kind, iq, iv, q, v, out):
    """Pinocchio's integrate: q + v joint by joint, a quaternion times exp(v)
    (v in the child frame), renormalised."""
    for j in range(kind.shape[0]):
        a, b = iq[j], iv[j]
        k = kind[j]
        if k == SPHERICAL:
            wx, wy, wz = v[b], v[b + 1], v[b + 2]
            angle = math.sqrt(wx * wx + wy * wy + wz * wz)
            half = 0.5 * angle
            s = math.sin(half) / angle if angle > 1e-12 else 0.5 - angle * angle / 48.0
            ex, ey, ez, ew = s * wx, s * wy, s * wz, math.cos(half)
            x, y, z, w = q[a], q[a + 1], q[a + 2], q[a + 3]
            nx = w * ex + x * ew + y * ez - z * ey
            ny = w * ey - x * ez + y * ew + z * ex
            nz = w * ez + x * ey - y * ex + z * ew
            nw = w * ew - x * ex - y * ey - z * ez
            norm = math.sqrt(nx * nx + ny * ny + nz * nz + nw * nw)
            out[a], out[a + 1], out[a + 2], out[a + 3] = nx / norm, ny / norm, nz / norm, nw / norm
        elif k == UNIVERSAL:
            out[a] = q[a] + v[b]
            out[a + 1] = q[a + 1] + v[b + 1]
        else:
            out[a] = q[a] + v[b]


def lu_in_place(a, piv):
    """In-place LU with partial pivoting of the square ``a``; returns its
    determinant (0.0 when a pivot vanishes)."""
    n = a.shape[0]
    det = 1.0
    for c in range(n):
        best, pivot = abs(a[c, c]), c
        for r in range(c + 1, n):
            if abs(a[r, c]) > best:
                best, pivot = abs(a[r, c]), r
        piv[c] = pivot
        if pivot != c:
            for k in range(n):
                a[c, k], a[pivot, k] = a[pivot, k], a[c, k]
            det = -det
        d = a[c, c]
        det *= d
        if d == 0.0:
            return 0.0
        for r in range(c + 1, n):
            f = a[r, c] / d
            a[r, c] = f
            for k in range(c + 1, n):
                a[r, k] -= f * a[c, k]
    return det


def lu_solve_in_place(lu, piv, b):
    """Solve in place for the columns of b (n, m) with the factors of :func:`_lu`."""
    n, m = b.shape
    for c in range(n):
        p = piv[c]
        if p != c:
            for k in range(m):
                b[c, k], b[p, k] = b[p, k], b[c, k]
    for k in range(m):
        for r in range(n):
            s = b[r, k]
            for c in range(r):
                s -= lu[r, c] * b[c, k]
            b[r, k] = s
        for r in range(n - 1, -1, -1):
            s = b[r, k]
            for c in range(r + 1, n):
                s -= lu[r, c] * b[c, k]
            b[r, k] = s / lu[r, r]


def _copy2(a, out):
    """out[:] = a for (n, m) arrays, element by element."""
    for r in range(a.shape[0]):
        for c in range(a.shape[1]):
            out[r, c] = a[r, c]


def converge(kind, parent, iq, iv, nvj, offset, axes, loop_a, loop_b, local_a, local_b,
             driver_body, driver_local, rack_iq, rack_iv, q, inputs,
             max_iterations, tolerance2, rotation, translation, jac, system, minus_r,
             tangent, work, scratch, piv, step, q_next):
    """Newton from the predicted q (overwritten with the converged one) to
    ``inputs`` (the K driver travels and the rack, :func:`evaluate`), then the
    exact tangent dq/d(inputs) (nv, K + 1; the rack column zero without a rack
    row) by the converged Jacobian. Returns (status, iterations, |r|^2, det J):
    OK, DIVERGED (no convergence: non-finite, a singular step, or a residual
    not falling), SINGULAR (det J == 0 at the converged state; the caller
    compares det J with the design's). Buffers: placements, joint Jacobian,
    system Jacobian and residual of the last evaluation; ``work`` (nv, nv),
    ``scratch`` (SCRATCH,), ``piv`` (nv,) int, ``step`` (nv,), ``q_next`` (nq,)
    (the caller's, so that a state allocates nothing)."""
    nv = minus_r.shape[0]
    lu = work
    column = step.reshape((nv, 1))     # the Newton step as lu_solve_in_place's (nv, 1)
    args = (kind, parent, iq, iv, nvj, offset, axes, loop_a, loop_b, local_a, local_b,
            driver_body, driver_local, rack_iq, rack_iv)
    res = evaluate(*args, q, inputs, rotation, translation, jac, system, minus_r, scratch)
    iterations = -1
    for it in range(max_iterations):
        if res < tolerance2:
            iterations = it
            break
        _copy2(system, lu)
        if lu_in_place(lu, piv) == 0.0:
            return DIVERGED, it, res, 0.0
        for r in range(nv):
            step[r] = minus_r[r]
        lu_solve_in_place(lu, piv, column)
        integrate(kind, iq, iv, q, step, q_next)
        for r in range(q.shape[0]):
            q[r] = q_next[r]
        new_res = evaluate(*args, q, inputs, rotation, translation, jac, system, minus_r,
                           scratch)
        if not math.isfinite(new_res) or (it > 2 and new_res > 0.25 * res):
            return DIVERGED, it + 1, new_res, 0.0
        res = new_res
    if iterations < 0:
        return DIVERGED, max_iterations, res, 0.0
    _copy2(system, lu)
    det = lu_in_place(lu, piv)
    if det == 0.0:
        return SINGULAR, iterations, res, 0.0
    for r in range(nv):
        for c in range(tangent.shape[1]):
            tangent[r, c] = 0.0
    n_drivers = driver_body.shape[0]
    for d in range(n_drivers):
        tangent[3 * loop_a.shape[0] + d, d] = 1.0
    if rack_iq >= 0:
        tangent[nv - 1, n_drivers] = 1.0
    lu_solve_in_place(lu, piv, tangent)
    return OK, iterations, res, det


def body_twists(jac, tangent, support, out):
    """World twists of the bodies per unit of each input (K, B, N, 6): over the
    joints moving body b (``support`` (B, nv), 1.0 where one does), joint
    Jacobian (N, 6, nv) times tangent (N, nv, K)."""
    n_states, _, nv = jac.shape
    for k in range(tangent.shape[2]):
        for b in range(support.shape[0]):
            for n in range(n_states):
                for r in range(6):
                    s = 0.0
                    for j in range(nv):
                        if support[b, j] != 0.0:
                            s += jac[n, r, j] * tangent[n, j, k]
                    out[k, b, n, r] = s


def body_points(rotation, translation, twists, body, local, position, velocity):
    """Positions (M, N, 3) and velocities per unit of each input (K, M, N, 3)
    of body-fixed points: ``body`` (M,) indexes the placements (N, B + 1, ...;
    the last is the chassis, at rest), ``local`` (M, 3) each point in its
    body's joint frame at design; velocity = v + w x p of the body's twist."""
    n_states = rotation.shape[0]
    n_moving = twists.shape[1]
    for m in range(body.shape[0]):
        b = body[m]
        x, y, z = local[m, 0], local[m, 1], local[m, 2]
        for n in range(n_states):
            px = (rotation[n, b, 0, 0] * x + rotation[n, b, 0, 1] * y + rotation[n, b, 0, 2] * z
                  + translation[n, b, 0])
            py = (rotation[n, b, 1, 0] * x + rotation[n, b, 1, 1] * y + rotation[n, b, 1, 2] * z
                  + translation[n, b, 1])
            pz = (rotation[n, b, 2, 0] * x + rotation[n, b, 2, 1] * y + rotation[n, b, 2, 2] * z
                  + translation[n, b, 2])
            position[m, n, 0], position[m, n, 1], position[m, n, 2] = px, py, pz
            for k in range(velocity.shape[0]):
                if b >= n_moving:
                    velocity[k, m, n, 0] = velocity[k, m, n, 1] = velocity[k, m, n, 2] = 0.0
                    continue
                t = twists[k, b, n]
                velocity[k, m, n, 0] = t[0] + t[4] * pz - t[5] * py
                velocity[k, m, n, 1] = t[1] + t[5] * px - t[3] * pz
                velocity[k, m, n, 2] = t[2] + t[3] * py - t[4] * px


def point_velocity(twists, b, point, out):
    """Velocities (K, N, 3) of the body-b points ``point`` (N, 3), v + w x p."""
    for k in range(twists.shape[0]):
        for n in range(point.shape[0]):
            t = twists[k, b, n]
            px, py, pz = point[n, 0], point[n, 1], point[n, 2]
            out[k, n, 0] = t[0] + t[4] * pz - t[5] * py
            out[k, n, 1] = t[1] + t[5] * px - t[3] * pz
            out[k, n, 2] = t[2] + t[3] * py - t[4] * px


def _length(v):
    """Euclidean length of an input step (K + 1,) by math.hypot (pairwise
    beyond two inputs)."""
    if v.shape[0] == 2:
        return math.hypot(v[0], v[1])
    s = 0.0
    for i in range(v.shape[0]):
        s = math.hypot(s, v[i])
    return s


def _row_length(a, i):
    """:func:`_length` of row i of ``a`` (no array view: the hot loop)."""
    if a.shape[1] == 2:
        return math.hypot(a[i, 0], a[i, 1])
    s = 0.0
    for c in range(a.shape[1]):
        s = math.hypot(s, a[i, c])
    return s


def predictor_weights(step, reaches, n_reaches, min_step, weights, sigmas):
    """Weights of the predictor q(h) = w_0 q + sum_i w_i q_i + w_last h dq/dsigma
    for an input step (K + 1,) of length h from the held state q, the previous
    states q_i (newest first) reached by the input steps ``reaches`` (the held
    state's first; (n, K + 1)). Along a straight path through two or three previous
    states at comparable spacings this is the polynomial in configuration
    coordinates through them with the held state's exact tangent (cubic or
    quartic: error O(h^4) or O(h^5)). Returns the number m of previous states
    used (weights[:m + 2] filled; ``sigmas`` (>= n,) scratch), 0 when fewer than
    two qualify (the caller then takes the tangent step alone).

    With sigma_i < 0 the previous states' positions along the step,
    q(sigma) = q + sigma dq/dsigma + sigma^2 r(sigma), r interpolating
    (q_i - q - sigma_i dq/dsigma) / sigma_i^2 at them, so q(h) = q (1 - sum c_i)
    + sum c_i q_i + (1 - sum c_i sigma_i / h) h dq/dsigma with
    c_i = h^2 L_i(h) / sigma_i^2 (L_i: the Lagrange basis on the sigma_i)."""
    h = _length(step)
    if h == 0.0:
        return 0
    m = 0
    sigma, previous = 0.0, -1.0
    for i in range(n_reaches):
        n = _row_length(reaches, i)
        # only trusted across comparable spacings on one straight line (the
        # step before this one pointing the same way, within about 2.5 deg)
        comparable = h < 4.0 * n if previous < 0.0 else 0.25 * n < previous < 4.0 * n
        dot = 0.0
        for c in range(step.shape[0]):
            dot += (step[c] if i == 0 else reaches[i - 1, c]) * reaches[i, c]
        collinear = dot > 0.999 * (h if i == 0 else previous) * n
        if not (n > min_step and comparable and collinear):
            break
        sigma -= n
        sigmas[m] = sigma
        m += 1
        previous = n
    if m < 2:
        return 0
    weights[0] = 1.0
    along = 1.0
    for i in range(m):
        s_i = sigmas[i]
        c = h * h / (s_i * s_i)
        for j in range(m):
            if j != i:
                c *= (h - sigmas[j]) / (s_i - sigmas[j])
        weights[0] -= c
        weights[i + 1] = c
        along -= c * s_i / h
    weights[m + 1] = along
    return m


def _predict(kind, iq, iv, q, tangent, step, history, reaches, n_history, min_step, out,
             delta, weights, sigmas):
    """Predicted configuration for an input step from the held (q, tangent):
    :func:`predictor_weights` of the held history, or the tangent step alone.
    ``delta`` (nv,), ``weights`` (H + 2,), ``sigmas`` (H,): the caller's scratch."""
    nv, n_inputs = tangent.shape
    for r in range(nv):
        s = 0.0
        for c in range(n_inputs):
            s += tangent[r, c] * step[c]
        delta[r] = s
    used = 0
    if n_history >= 2:
        used = predictor_weights(step, reaches, n_history, min_step, weights, sigmas)
    if used == 0:
        integrate(kind, iq, iv, q, delta, out)
        return
    last = weights[used + 1]
    for r in range(q.shape[0]):
        s = weights[0] * q[r]
        for i in range(used):
            s += weights[i + 1] * history[i, r]
        out[r] = s
    for j in range(kind.shape[0]):        # + w_last h dq/dsigma, joint by joint
        a, b = iq[j], iv[j]
        if kind[j] == SPHERICAL:            # dq = q * (w, 0) / 2 for a quaternion
            wx, wy, wz = delta[b], delta[b + 1], delta[b + 2]
            x, y, z, w = q[a], q[a + 1], q[a + 2], q[a + 3]
            f = 0.5 * last
            out[a] += f * (w * wx + y * wz - z * wy)
            out[a + 1] += f * (w * wy - x * wz + z * wx)
            out[a + 2] += f * (w * wz + x * wy - y * wx)
            out[a + 3] += f * (-x * wx - y * wy - z * wz)
            norm = math.sqrt(out[a] ** 2 + out[a + 1] ** 2 + out[a + 2] ** 2 + out[a + 3] ** 2)
            for c in range(4):
                out[a + c] /= norm
        elif kind[j] == UNIVERSAL:
            out[a] += last * delta[b]
            out[a + 1] += last * delta[b + 1]
        else:
            out[a] += last * delta[b]


def walk(kind, parent, iq, iv, nvj, offset, axes, loop_a, loop_b, local_a, local_b,
         driver_body, driver_local, rack_iq, rack_iv,
         q, tangent, history, reaches, held, targets, order, settings, rows,
         q_out, tangent_out, jac_out, rotation_out, translation_out, residual_out,
         iterations_out, rotation, translation, jac, system, minus_r, work):
    """Walk from the held state to targets[order[0]], targets[order[1]], ...
    (each row the inputs of :func:`evaluate`: the K driver travels and the
    rack, mm), each reached in steps of at most ``max_step`` (in every input)
    by predictor (:func:`_predict`) and corrector (:func:`converge`), a
    failing step halved down to ``min_step``; state i's configuration,
    tangent, joint Jacobian, placements of the joints ``rows`` (the chassis
    last: not written), |r|^2 and Newton iterations of its last step go to
    row i of the outputs.

    The held state is updated in place: ``q`` (nq), ``tangent`` (nv, K + 1),
    the previous states ``history`` (H, nq) newest first, ``reaches``
    (H + 1, K + 1): the input step that reached the held state, then the one
    that reached each previous state, and ``held`` = [inputs (K + 1), number
    of previous states]. ``settings`` = [max_step, min_step, det J_design,
    singular ratio, max iterations, tolerance^2]. Returns -1 when every target
    is reached, else the position in ``order`` of the one that locks up (the
    held state is then the last one reached) and 1 / 0 for no assembly / a
    singular or sign-flipped Jacobian."""
    max_step, min_step, det0, singular = settings[0], settings[1], settings[2], settings[3]
    max_iterations, tolerance2 = int(settings[4]), settings[5]
    n_keep = history.shape[0]
    n_inputs = targets.shape[1]
    candidate = np.empty_like(q)
    new_tangent = np.empty_like(tangent)
    scratch = np.empty(SCRATCH)
    step = np.empty(n_inputs)
    start = np.empty(n_inputs)
    target = np.empty(n_inputs)
    nv = tangent.shape[0]        # per-state scratch, allocated once a walk
    piv = np.empty(nv, dtype=np.int64)
    newton_step = np.empty(nv)
    q_next = np.empty_like(q)
    delta = np.empty(nv)
    weights = np.empty(n_keep + 2)
    sigmas = np.empty(n_keep)
    pending = np.empty(64)
    for position in range(order.shape[0]):
        i = order[position]
        total = 0.0
        for c in range(n_inputs):
            start[c] = held[c]
            total = max(total, abs(targets[i, c] - start[c]))
        n_steps = max(1, int(math.ceil(total / max_step)))
        # fractions still to reach, the next one last (halving pushes a nearer one)
        limit = n_steps + 64           # at most 64 halvings pending
        if pending.shape[0] < limit:
            pending = np.empty(limit)
        for k in range(n_steps):
            pending[k] = (n_steps - k) / n_steps
        top = n_steps
        done = 0.0
        iterations = 0
        res2 = 0.0
        while top > 0:
            f = pending[top - 1]
            longest = 0.0
            for c in range(n_inputs):
                target[c] = start[c] + f * (targets[i, c] - start[c])
                step[c] = target[c] - held[c]
                longest = max(longest, abs(step[c]))
            _predict(kind, iq, iv, q, tangent, step, history, reaches, int(held[n_inputs]),
                     min_step, candidate, delta, weights, sigmas)
            status, its, res, det = converge(
                kind, parent, iq, iv, nvj, offset, axes, loop_a, loop_b, local_a, local_b,
                driver_body, driver_local, rack_iq, rack_iv, candidate, target,
                max_iterations, tolerance2, rotation, translation, jac, system,
                minus_r, new_tangent, work, scratch, piv, newton_step, q_next)
            if status != OK or not det / det0 > singular:
                if longest < min_step or top >= limit:
                    return position, 1 if status == DIVERGED else 0
                pending[top] = 0.5 * (done + f)
                top += 1
                continue
            for k in range(n_keep - 1, 0, -1):
                for c in range(q.shape[0]):
                    history[k, c] = history[k - 1, c]
                for c in range(n_inputs):
                    reaches[k + 1, c] = reaches[k, c]
            for c in range(q.shape[0]):
                history[0, c] = q[c]
                q[c] = candidate[c]
            for c in range(n_inputs):
                reaches[1, c] = reaches[0, c]
                reaches[0, c] = step[c]
            held[n_inputs] = min(held[n_inputs] + 1.0, n_keep)
            _copy2(new_tangent, tangent)
            for c in range(n_inputs):
                held[c] = target[c]
            iterations, res2 = its, res
            done = f
            top -= 1
        for c in range(q.shape[0]):
            q_out[i, c] = q[c]
        for r in range(nv):
            for c in range(n_inputs):
                tangent_out[i, r, c] = tangent[r, c]
        for r in range(6):
            for c in range(nv):
                jac_out[i, r, c] = jac[r, c]
        for k in range(rows.shape[0]):
            b = rows[k]
            for r in range(3):
                for c in range(3):
                    rotation_out[i, k, r, c] = rotation[b, r, c]
                translation_out[i, k, r] = translation[b, r]
        residual_out[i] = res2
        iterations_out[i] = iterations
    return -1, 0


TWIST_SCALE_MM = 1000.0   # a twist's linear part (mm/mm) over this is the angular's size
#: a pitch form whose entries are all below this (the twists unit scaled, so the
#: entries are at most 1; a 1e-9 entry is a pitch of about 1e-6 mm): every member
#: zero pitch (two intersecting lines: a pencil)
PENCIL = 1e-9
ROTATES = 1e-12           # |w|^2 of a unit scaled twist below this: a translation
#: how zero_pitch_axis chose a state's member: a root of the pitch form, the
#: pencil's member nearest z, a pencil's rotating basis twist, or none
ROOT, PENCIL_MEMBER, PARALLEL, NO_AXIS = 0, 1, 2, -1


def _up(a, b, g11, g12, g22, w1z, w2z):
    """|w_z| / |w| of the twist a t1 + b t2 (Gram entries g of the angular
    parts), -1.0 for a translation (no axis)."""
    ww = a * a * g11 + 2.0 * a * b * g12 + b * b * g22
    if not ww > ROTATES * (a * a + b * b):
        return -1.0
    return abs(a * w1z + b * w2z) / math.sqrt(ww)


def _unit_scaled(t, out):
    """``t`` (linear part first) with its linear part over TWIST_SCALE_MM, unit length."""
    s = 0.0
    for i in range(6):
        out[i] = t[i] / TWIST_SCALE_MM if i < 3 else t[i]
        s += out[i] * out[i]
    s = math.sqrt(s)
    for i in range(6):
        out[i] /= s


def zero_pitch_axis(first, second, flip, point, direction, member, branch):
    """The zero-pitch axis nearest z of the 2-system spanned by two twists per
    state (``first``, ``second`` (N, 6): linear part first, the velocity of the
    point at the world origin, mm/mm; then the angular velocity): ``point``
    (N, 3) its point nearest the origin (mm), ``direction`` (N, 3) its unit
    direction with +z, both times ``flip`` (3,); NaN where there is none.
    ``member`` (N, 2): the axis' twist a b1 + b b2 as (a, b) in the basis of
    the two twists scaled by :func:`_unit_scaled`; ``branch`` (N,): how it was
    chosen (ROOT, PENCIL_MEMBER, PARALLEL or NO_AXIS), for its derivative
    (:func:`suspkit.linkage.motion.steering_axes` on Jets).

    The pitch w.v / w.w of a cos(t) t1 + sin(t) t2 vanishes where
    q11 c^2 + 2 q12 c s + q22 s^2 = 0 (two roots, or none); of the two axes the
    one with the larger |w_z| / |w| is taken. Where the form vanishes (every
    member zero pitch: two intersecting lines) the member nearest z maximises
    w_z^2 / |w|^2: (a, b) = G^-1 (w1z, w2z) with G the angular parts' Gram matrix;
    where those are parallel (a bump that is a pure translation) the basis twist
    that rotates is taken."""
    b1 = np.empty(6)
    b2 = np.empty(6)
    for k in range(first.shape[0]):
        _unit_scaled(first[k], b1)
        _unit_scaled(second[k], b2)
        q11 = b1[3] * b1[0] + b1[4] * b1[1] + b1[5] * b1[2]
        q22 = b2[3] * b2[0] + b2[4] * b2[1] + b2[5] * b2[2]
        q12 = 0.5 * (b1[3] * b2[0] + b1[4] * b2[1] + b1[5] * b2[2]
                     + b2[3] * b1[0] + b2[4] * b1[1] + b2[5] * b1[2])
        g11 = b1[3] * b1[3] + b1[4] * b1[4] + b1[5] * b1[5]
        g22 = b2[3] * b2[3] + b2[4] * b2[4] + b2[5] * b2[5]
        g12 = b1[3] * b2[3] + b1[4] * b2[4] + b1[5] * b2[5]
        mean, half = 0.5 * (q11 + q22), 0.5 * (q11 - q22)
        radius = math.hypot(half, q12)
        found = True
        chosen = ROOT
        if max(abs(q11), abs(q22), abs(q12)) <= PENCIL:
            if g11 * g22 - g12 * g12 <= PENCIL * g11 * g22 + 1e-300:
                a, b = (1.0, 0.0) if g11 >= g22 else (0.0, 1.0)
                chosen = PARALLEL
            else:
                a, b = g22 * b1[5] - g12 * b2[5], g11 * b2[5] - g12 * b1[5]
                chosen = PENCIL_MEMBER
            found = _up(a, b, g11, g12, g22, b1[5], b2[5]) >= 0.0
        elif abs(mean) > radius * (1.0 + 1e-12):
            found = False
            a = b = 0.0
        else:
            phi = math.atan2(q12, half)
            spread = math.acos(min(1.0, max(-1.0, -mean / radius)))
            t_plus, t_minus = 0.5 * (phi + spread), 0.5 * (phi - spread)
            up_plus = _up(math.cos(t_plus), math.sin(t_plus), g11, g12, g22, b1[5], b2[5])
            up_minus = _up(math.cos(t_minus), math.sin(t_minus), g11, g12, g22, b1[5], b2[5])
            t = t_minus if up_minus > up_plus else t_plus
            a, b = math.cos(t), math.sin(t)
            found = max(up_plus, up_minus) >= 0.0
        if not found:
            for i in range(3):
                point[k, i] = math.nan
                direction[k, i] = math.nan
            member[k, 0] = member[k, 1] = math.nan
            branch[k] = NO_AXIS
            continue
        member[k, 0], member[k, 1] = a, b
        branch[k] = chosen
        wx, wy, wz = a * b1[3] + b * b2[3], a * b1[4] + b * b2[4], a * b1[5] + b * b2[5]
        vx = (a * b1[0] + b * b2[0]) * TWIST_SCALE_MM
        vy = (a * b1[1] + b * b2[1]) * TWIST_SCALE_MM
        vz = (a * b1[2] + b * b2[2]) * TWIST_SCALE_MM
        ww = wx * wx + wy * wy + wz * wz
        up = 1.0 if wz >= 0.0 else -1.0
        scale = up / math.sqrt(ww)
        direction[k, 0], direction[k, 1], direction[k, 2] = wx * scale, wy * scale, wz * scale
        point[k, 0] = (wy * vz - wz * vy) / ww
        point[k, 1] = (wz * vx - wx * vz) / ww
        point[k, 2] = (wx * vy - wy * vx) / ww
        for i in range(3):
            point[k, i] *= flip[i]
            direction[k, i] *= flip[i]


def steering_link_twist(jac, masks, loop_points, steering_loop, inner, wheel_mask,
                        wheel_center, out):
    """The wheel carrier's twist (N, 6; linear part first, at the world origin)
    per mm of steering-link length at fixed travel, for a corner without a rack:
    per state the square system (every loop closure's rows, from the world
    joint Jacobian ``jac`` (N, 6, nv) with ``masks`` (L, nv) +1 / -1 on the joints
    moving each loop's two bodies at ``loop_points`` (L, N, 3) mm, then the
    travel driver's row at ``wheel_center`` (N, 3) over ``wheel_mask`` (nv,)),
    solved with the steering loop's rows along the link from ``inner`` (N, 3)."""
    n, _, nv = jac.shape
    n_loops = masks.shape[0]
    a = np.empty((nv, nv))
    piv = np.zeros(nv, dtype=np.int64)
    b = np.empty((nv, 1))
    for k in range(n):
        for lp in range(n_loops):
            x0, x1, x2 = loop_points[lp, k, 0], loop_points[lp, k, 1], loop_points[lp, k, 2]
            for j in range(nv):
                m = masks[lp, j]
                wx, wy, wz = jac[k, 3, j], jac[k, 4, j], jac[k, 5, j]
                a[3 * lp, j] = m * (jac[k, 0, j] + wy * x2 - wz * x1)
                a[3 * lp + 1, j] = m * (jac[k, 1, j] + wz * x0 - wx * x2)
                a[3 * lp + 2, j] = m * (jac[k, 2, j] + wx * x1 - wy * x0)
        c0, c1 = wheel_center[k, 0], wheel_center[k, 1]
        for j in range(nv):
            a[3 * n_loops, j] = wheel_mask[j] * (jac[k, 2, j] + jac[k, 3, j] * c1
                                                 - jac[k, 4, j] * c0)
        for j in range(nv):
            b[j, 0] = 0.0
        s = steering_loop
        d0 = loop_points[s, k, 0] - inner[k, 0]
        d1 = loop_points[s, k, 1] - inner[k, 1]
        d2 = loop_points[s, k, 2] - inner[k, 2]
        length = math.sqrt(d0 * d0 + d1 * d1 + d2 * d2)
        b[3 * s, 0], b[3 * s + 1, 0], b[3 * s + 2, 0] = d0 / length, d1 / length, d2 / length
        lu_in_place(a, piv)
        lu_solve_in_place(a, piv, b)
        for r in range(6):
            t = 0.0
            for j in range(nv):
                t += wheel_mask[j] * jac[k, r, j] * b[j, 0]
            out[k, r] = t
