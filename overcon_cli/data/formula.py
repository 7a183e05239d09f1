"""Arithmetic formulas of the catalog (``lhs = rhs``), checked once and turned into nested Python
functions by a small tree walker (nothing is ever handed to ``eval``).

Only numbers, the names a caller allows, ``+ - * /``, powers with a small constant integer
exponent, unary signs and the one-argument functions ``sqrt sin cos tan abs`` are accepted; a
formula is at most :data:`MAX_CHARS` characters and :data:`MAX_NODES` syntax nodes.

>>> f = Formula.parse("R*a24 = a46*a68", {"R", "a24", "a46", "a68"})
>>> f.residual({"R": 2.0, "a24": 1.0, "a46": 1.0, "a68": 2.0})
0.0
>>> Formula.parse("a = b", {"a"})
Traceback (most recent call last):
...
ValueError: unknown name 'b'
>>> Formula.parse("a**a = 0", {"a"})
Traceback (most recent call last):
...
ValueError: a power needs a constant integer exponent between -4 and 4
"""

from __future__ import annotations

import ast
import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from functools import cached_property
from typing import Any

__all__ = ["MAX_CHARS", "MAX_NODES", "Formula"]

MAX_CHARS = 400
MAX_NODES = 300
MAX_CONSTANT = 1e6
_FUNCS: dict[str, Callable[[float], float]] = {
    "sqrt": math.sqrt,
    "sin": math.sin,
    "cos": math.cos,
    "tan": math.tan,
    "abs": abs,
}
_BIN: dict[type[ast.operator], Callable[[float, float], float]] = {
    ast.Add: lambda a, b: a + b,
    ast.Sub: lambda a, b: a - b,
    ast.Mult: lambda a, b: a * b,
    ast.Div: lambda a, b: a / b,
    ast.Pow: lambda a, b: a**b,
}


def _check_call(node: ast.Call) -> None:
    fn = node.func
    if not (isinstance(fn, ast.Name) and fn.id in _FUNCS):
        raise ValueError("only sqrt, sin, cos, tan and abs may be called")
    if len(node.args) != 1 or node.keywords:
        raise ValueError(f"{fn.id} takes exactly one argument")


def _check_binop(node: ast.BinOp) -> None:
    if type(node.op) not in _BIN:
        raise ValueError(f"operator {type(node.op).__name__} not allowed")
    if isinstance(node.op, ast.Pow):
        e = node.right
        if isinstance(e, ast.UnaryOp) and isinstance(e.op, ast.USub):
            e = e.operand
        if not (isinstance(e, ast.Constant) and type(e.value) is int and abs(e.value) <= 4):
            raise ValueError("a power needs a constant integer exponent between -4 and 4")


def _check_constant(node: ast.Constant) -> None:
    v = node.value
    if not isinstance(v, (int, float)) or isinstance(v, bool) or not abs(v) <= MAX_CONSTANT:
        raise ValueError(f"only numeric constants up to {MAX_CONSTANT:g} are allowed")


def _check_unary(node: ast.UnaryOp) -> None:
    if not isinstance(node.op, (ast.USub, ast.UAdd)):
        raise ValueError(f"operator {type(node.op).__name__} not allowed")


_CHECKS: dict[type[ast.AST], Callable[[Any], None]] = {
    ast.Call: _check_call,
    ast.BinOp: _check_binop,
    ast.Constant: _check_constant,
    ast.UnaryOp: _check_unary,
}
_INERT = (ast.Expression, ast.Load, ast.Name, ast.operator, ast.unaryop)


def _check(tree: ast.Expression, allowed: frozenset[str]) -> frozenset[str]:
    """The names ``tree`` uses; ``ValueError`` for anything outside the formula language."""
    nodes = list(ast.walk(tree))
    if len(nodes) > MAX_NODES:
        raise ValueError(f"formula too long ({len(nodes)} syntax nodes, at most {MAX_NODES})")
    names: set[str] = set()
    for node in nodes:
        check = _CHECKS.get(type(node))
        if check is not None:
            check(node)
        elif isinstance(node, ast.Name):
            if node.id not in _FUNCS and node.id not in allowed:
                raise ValueError(f"unknown name {node.id!r}")
            if node.id not in _FUNCS:
                names.add(node.id)
        elif not isinstance(node, _INERT):
            raise ValueError(f"{type(node).__name__} not allowed")
    return frozenset(names)


def _compile(node: ast.expr) -> Callable[[Mapping[str, Any]], Any]:
    """``node`` as a function of the values, on floats or on any number-like values (``+ - *``
    and integer powers): the tree is walked once, when the formula is first evaluated."""
    if isinstance(node, ast.BinOp):
        op, left, right = _BIN[type(node.op)], _compile(node.left), _compile(node.right)
        return lambda env: op(left(env), right(env))
    if isinstance(node, ast.UnaryOp):
        operand = _compile(node.operand)
        if isinstance(node.op, ast.USub):
            return lambda env: -operand(env)
        return operand
    if isinstance(node, ast.Call):
        fn, arg = _FUNCS[node.func.id], _compile(node.args[0])  # type: ignore[attr-defined]
        return lambda env: fn(arg(env))
    if isinstance(node, ast.Name):
        name = node.id
        return lambda env: env[name]
    v = node.value  # type: ignore[attr-defined]
    const = v if type(v) is int else float(v)
    return lambda env: const


@dataclass(frozen=True)
class Formula:
    """An equation ``lhs = rhs`` whose residual is ``lhs - rhs``."""

    text: str
    names: frozenset[str]
    _tree: ast.expr = field(repr=False, compare=False)

    @classmethod
    def parse(cls, text: str, allowed: set[str] | frozenset[str]) -> Formula:
        """Parse and check ``text``; raise ``ValueError`` naming the offending part."""
        if len(text) > MAX_CHARS:
            raise ValueError(f"formula longer than {MAX_CHARS} characters")
        if text.count("=") != 1:
            raise ValueError("a formula needs exactly one '='")
        lhs, rhs = text.split("=")
        try:
            tree = ast.parse(f"({lhs}) - ({rhs})", mode="eval")
        except (SyntaxError, RecursionError, MemoryError, ValueError):
            raise ValueError("cannot parse the formula") from None
        names = _check(tree, frozenset(allowed))
        return cls(text=text, names=names, _tree=tree.body)

    @property
    def polynomial(self) -> bool:
        """Only ``+ - *``, integer powers >= 0, names and numbers (no division, no functions)."""
        for node in ast.walk(self._tree):
            if isinstance(node, ast.Call) or (isinstance(node, ast.BinOp) and isinstance(node.op, ast.Div)):
                return False
            if (
                isinstance(node, ast.BinOp)
                and isinstance(node.op, ast.Pow)
                and not isinstance(node.right, ast.Constant)
            ):
                return False
        return True

    @cached_property
    def _fn(self) -> Callable[[Mapping[str, Any]], Any]:
        return _compile(self._tree)

    def __getstate__(self) -> dict[str, Any]:
        state = dict(self.__dict__)
        state.pop("_fn", None)  # compiled again where it is used (a function does not pickle)
        return state

    def value(self, values: Mapping[str, Any]) -> Any:
        """``lhs - rhs`` at ``values`` (floats, or number-like values for a polynomial formula);
        raises ``ArithmeticError``/``ValueError`` off its domain."""
        return self._fn(values)

    def residual(self, values: Mapping[str, float]) -> float:
        """``lhs - rhs`` at ``values``, or ``inf`` where the formula cannot be evaluated."""
        try:
            v = self.value(values)
        except (ArithmeticError, ValueError):
            return math.inf
        return v if math.isfinite(v) else math.inf
