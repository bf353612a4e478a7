"""Forward-mode derivatives through plain numpy code: a :class:`Jet` is an array
value with its first derivatives with respect to D parameters (a trailing
axis of length D on the derivative array).

A Jet takes part in numpy ufuncs and in the array functions the kinematics and
metric formulas use (einsum, cross, stack, where, clip, norm, ...), so the very
formulas that compute a sweep column compute its exact derivative when fed
Jets. Operands that are not Jets are constants (zero derivative). Comparisons
and ``isfinite`` act on the values and return plain boolean arrays.
"""

from __future__ import annotations

import numpy as np

_HANDLED_FUNCTIONS: dict = {}


def _implements(function):
    def register(func):
        _HANDLED_FUNCTIONS[function] = func
        return func
    return register


class Jet:
    """``value`` (shape S) and ``deriv`` (shape S + (D,)): d value / d parameters."""

    __array_priority__ = 1000

    def __init__(self, value, deriv):
        self.v = np.asarray(value, dtype=float)
        self.d = np.asarray(deriv, dtype=float)
        if self.d.shape[:-1] != self.v.shape:
            self.d = np.broadcast_to(self.d, self.v.shape + self.d.shape[-1:]).copy()

    @classmethod
    def seed(cls, value, columns) -> Jet:
        """A Jet whose derivative is ``columns`` (shape value.shape + (D,))."""
        return cls(value, columns)

    # -- array protocol -------------------------------------------------------
    @property
    def shape(self) -> tuple[int, ...]:
        return self.v.shape

    @property
    def ndim(self) -> int:
        return self.v.ndim

    @property
    def n_params(self) -> int:
        return self.d.shape[-1]

    def __len__(self) -> int:
        return len(self.v)

    def __repr__(self) -> str:
        return f"Jet(value={self.v!r}, D={self.n_params})"

    def __format__(self, spec: str) -> str:
        """The value, formatted (messages print a Jet as its number)."""
        return format(self.v.item() if self.v.ndim == 0 else self.v, spec)

    def copy(self) -> Jet:
        return Jet(self.v.copy(), self.d.copy())

    def __getitem__(self, key) -> Jet:
        return Jet(self.v[key], self.d[_deriv_key(key)])

    def __setitem__(self, key, value) -> None:
        if isinstance(value, Jet):
            self.v[key] = value.v
            self.d[_deriv_key(key)] = value.d
        else:
            value = np.asarray(value, dtype=float)
            self.v[key] = value
            # a constant has no derivative; a NaN ("no value") has none either
            self.d[_deriv_key(key)] = np.where(np.isfinite(value), 0.0, np.nan)[..., None]

    def __array_ufunc__(self, ufunc, method, *inputs, **kwargs):
        if method != "__call__" or kwargs.get("out") is not None:
            return NotImplemented
        rule = _UFUNCS.get(ufunc)
        if rule is None:
            if ufunc in _VALUE_ONLY:
                return ufunc(*(_value(x) for x in inputs), **kwargs)
            return NotImplemented
        return rule(*inputs)

    def __array_function__(self, func, types, args, kwargs):
        impl = _HANDLED_FUNCTIONS.get(func)
        if impl is None:
            return NotImplemented
        return impl(*args, **kwargs)

    # arithmetic through the ufuncs
    def __add__(self, o): return np.add(self, o)
    def __radd__(self, o): return np.add(o, self)
    def __sub__(self, o): return np.subtract(self, o)
    def __rsub__(self, o): return np.subtract(o, self)
    def __mul__(self, o): return np.multiply(self, o)
    def __rmul__(self, o): return np.multiply(o, self)
    def __truediv__(self, o): return np.true_divide(self, o)
    def __rtruediv__(self, o): return np.true_divide(o, self)
    def __pow__(self, o): return np.power(self, o)
    def __neg__(self): return np.negative(self)
    def __pos__(self): return self
    def __abs__(self): return np.absolute(self)
    def __matmul__(self, o): return np.matmul(self, o)
    def __rmatmul__(self, o): return np.matmul(o, self)
    def __lt__(self, o): return self.v < _value(o)
    def __le__(self, o): return self.v <= _value(o)
    def __gt__(self, o): return self.v > _value(o)
    def __ge__(self, o): return self.v >= _value(o)
    def __eq__(self, o): return self.v == _value(o)
    def __ne__(self, o): return self.v != _value(o)
    __hash__ = None


def _deriv_key(key):
    """The index of the derivative array for an index ``key`` of the value."""
    if key is Ellipsis:
        return (Ellipsis, slice(None))
    if isinstance(key, tuple) and any(k is Ellipsis for k in key):
        return (*key, slice(None))
    return key


def _value(x):
    return x.v if isinstance(x, Jet) else x


def _parts(x, n_params: int):
    """(value, derivative or None) of an operand."""
    if isinstance(x, Jet):
        return x.v, x.d
    return np.asarray(x, dtype=float), None


def _n_params(*xs) -> int:
    return next(x.n_params for x in xs if isinstance(x, Jet))


def _unary(f, df):
    def rule(x):
        v = x.v
        return Jet(f(v), df(v)[..., None] * x.d)
    return rule


def _binary(f, da, db):
    """f(a, b) with d f = da(a, b, f) d a + db(a, b, f) d b."""
    def rule(a, b):
        n = _n_params(a, b)
        av, ad = _parts(a, n)
        bv, bd = _parts(b, n)
        fv = f(av, bv)
        deriv = np.zeros(fv.shape + (n,))
        if ad is not None:
            deriv = deriv + da(av, bv, fv)[..., None] * ad
        if bd is not None:
            deriv = deriv + db(av, bv, fv)[..., None] * bd
        return Jet(fv, deriv)
    return rule


def _power(a, b):
    if isinstance(b, Jet):
        raise TypeError("Jet exponents are not supported")
    bv = np.asarray(b, dtype=float)
    return Jet(np.power(a.v, bv), (bv * np.power(a.v, bv - 1.0))[..., None] * a.d)


def _matmul(a, b):
    return _einsum_rule("...ij,...jk->...ik", [a, b])


_DEG = 180.0 / np.pi
_UFUNCS = {
    np.add: _binary(np.add, lambda a, b, f: np.ones_like(f), lambda a, b, f: np.ones_like(f)),
    np.subtract: _binary(np.subtract, lambda a, b, f: np.ones_like(f),
                         lambda a, b, f: -np.ones_like(f)),
    np.multiply: _binary(np.multiply, lambda a, b, f: b * np.ones_like(f),
                         lambda a, b, f: a * np.ones_like(f)),
    np.true_divide: _binary(np.true_divide, lambda a, b, f: np.ones_like(f) / b,
                            lambda a, b, f: -f / b),
    np.arctan2: _binary(np.arctan2, lambda y, x, f: x / (x * x + y * y),
                        lambda y, x, f: -y / (x * x + y * y)),
    np.hypot: _binary(np.hypot, lambda a, b, f: a / f, lambda a, b, f: b / f),
    np.power: _power,
    np.matmul: _matmul,
    np.negative: _unary(np.negative, lambda v: -np.ones_like(v)),
    np.positive: _unary(np.positive, np.ones_like),
    np.sqrt: _unary(np.sqrt, lambda v: 0.5 / np.sqrt(v)),
    np.square: _unary(np.square, lambda v: 2.0 * v),
    np.sin: _unary(np.sin, np.cos),
    np.cos: _unary(np.cos, lambda v: -np.sin(v)),
    np.tan: _unary(np.tan, lambda v: 1.0 / np.cos(v) ** 2),
    np.arcsin: _unary(np.arcsin, lambda v: 1.0 / np.sqrt(1.0 - v * v)),
    np.arctan: _unary(np.arctan, lambda v: 1.0 / (1.0 + v * v)),
    np.degrees: _unary(np.degrees, lambda v: np.full_like(v, _DEG)),
    np.radians: _unary(np.radians, lambda v: np.full_like(v, 1.0 / _DEG)),
    np.absolute: _unary(np.absolute, np.sign),
}
_VALUE_ONLY = {np.isfinite, np.isnan, np.isinf, np.less, np.less_equal, np.greater,
               np.greater_equal, np.equal, np.not_equal, np.sign}


# -- array functions ------------------------------------------------------------
def _einsum_rule(subscripts: str, operands: list):
    inputs, output = subscripts.replace(" ", "").split("->")
    terms = inputs.split(",")
    n = _n_params(*operands)
    values = [_value(x) for x in operands]
    result = np.einsum(subscripts, *values)
    deriv = np.zeros(np.shape(result) + (n,))
    for k, x in enumerate(operands):
        if isinstance(x, Jet):
            sub = ",".join(t + "Z" if i == k else t for i, t in enumerate(terms))
            ops = [x.d if i == k else v for i, v in enumerate(values)]
            deriv = deriv + np.einsum(f"{sub}->{output}Z", *ops)
    return Jet(result, deriv)


@_implements(np.einsum)
def _einsum(subscripts, *operands, **kwargs):
    if "->" not in subscripts:
        raise ValueError("Jet einsum needs an explicit output ('ij,j->i')")
    return _einsum_rule(subscripts, list(operands))


@_implements(np.cross)
def _cross(a, b, axis=-1):
    if axis != -1:
        raise ValueError("Jet cross: vectors on the last axis only")
    n = _n_params(a, b)
    av, ad = _parts(a, n)
    bv, bd = _parts(b, n)
    value = np.cross(av, bv)
    deriv = np.zeros(value.shape + (n,))
    if ad is not None:
        deriv = deriv + np.cross(ad, bv[..., None], axisa=-2, axisb=-2, axisc=-2)
    if bd is not None:
        deriv = deriv + np.cross(av[..., None], bd, axisa=-2, axisb=-2, axisc=-2)
    return Jet(value, deriv)


def _full_deriv(x, n: int):
    v, d = _parts(x, n)
    return d if d is not None else np.zeros(v.shape + (n,))


def _deriv_axis(axis: int) -> int:
    return axis - 1 if axis < 0 else axis


@_implements(np.stack)
def _stack(arrays, axis=0):
    n = _n_params(*arrays)
    return Jet(np.stack([_value(x) for x in arrays], axis=axis),
               np.stack([_full_deriv(x, n) for x in arrays], axis=_deriv_axis(axis)))


@_implements(np.concatenate)
def _concatenate(arrays, axis=0):
    n = _n_params(*arrays)
    return Jet(np.concatenate([_value(x) for x in arrays], axis=axis),
               np.concatenate([_full_deriv(x, n) for x in arrays], axis=_deriv_axis(axis)))


@_implements(np.column_stack)
def _column_stack(arrays):
    cols = [x[:, None] if np.ndim(_value(x)) == 1 else x for x in arrays]
    return _concatenate(cols, axis=1)


@_implements(np.where)
def _where(condition, x, y):
    n = _n_params(x, y)
    cond = np.asarray(condition, dtype=bool)
    xv, yv = _value(x), _value(y)
    value = np.where(cond, xv, yv)
    dx, dy = _full_deriv(x, n), _full_deriv(y, n)
    return Jet(value, np.where(cond[..., None], dx, dy))


@_implements(np.clip)
def _clip(a, a_min=None, a_max=None):
    value = np.clip(a.v, a_min, a_max)
    inside = value == a.v
    return Jet(value, np.where(inside[..., None], a.d, 0.0))


@_implements(np.sum)
def _sum(a, axis=None, keepdims=False):
    if axis is None:
        axis = tuple(range(a.ndim))
    axes = (axis,) if isinstance(axis, int) else tuple(axis)
    daxes = tuple(_deriv_axis(ax) for ax in axes)
    return Jet(np.sum(a.v, axis=axes, keepdims=keepdims),
               np.sum(a.d, axis=daxes, keepdims=keepdims))


@_implements(np.linalg.norm)
def _norm(x, ord=None, axis=None, keepdims=False):
    if ord is not None:
        raise ValueError("Jet norm: Euclidean only")
    return np.sqrt(_sum(x * x, axis=axis, keepdims=keepdims))


@_implements(np.broadcast_to)
def _broadcast_to(x, shape):
    shape = tuple(np.atleast_1d(shape))
    return Jet(np.broadcast_to(x.v, shape).copy(),
               np.broadcast_to(x.d, shape + (x.n_params,)).copy())


@_implements(np.copy)
def _copy(a, **kwargs):
    return a.copy()


@_implements(np.atleast_1d)
def _atleast_1d(a):
    return a if a.ndim else a[None]


@_implements(np.shape)
def _shape(a):
    return a.shape


@_implements(np.ndim)
def _ndim(a):
    return a.ndim


def value_of(x) -> np.ndarray:
    """The value of a Jet (or the array itself)."""
    return _value(x)


def deriv_of(x, n_params: int) -> np.ndarray:
    """The derivative of a Jet (zeros for a constant), shape value.shape + (n_params,)."""
    return _full_deriv(x, n_params)


def implicit_root(residual, root: float, *params):
    """The root x of ``residual(x, *params) = 0`` (found by the caller, a
    plain number) with its exact derivative by the implicit function theorem,
    dx = -(dr/dparams dparams) / (dr/dx), when any of ``params`` is a Jet
    (``root`` itself otherwise). ``residual`` must take Jets."""
    jets = [p for p in params if isinstance(p, Jet)]
    if not jets:
        return root
    n = jets[0].n_params

    def grown(p):
        if not isinstance(p, Jet):
            return p
        return Jet(p.v, np.concatenate([p.d, np.zeros(p.d.shape[:-1] + (1,))], axis=-1))

    seed = np.zeros(np.shape(root) + (n + 1,))
    seed[..., n] = 1.0
    r = residual(Jet(root, seed), *map(grown, params))
    return Jet(root, -r.d[..., :n] / r.d[..., n:])
