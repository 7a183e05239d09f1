"""Safe arithmetic formulas of the catalog ("lhs = rhs"), compiled once and evaluated on numbers.

Only numbers, the names a caller allows, ``+ - * / **``, unary minus and the functions
``sqrt sin cos tan abs`` are accepted.

>>> f = Formula.parse("R*a24 = a46*a68", {"R", "a24", "a46", "a68"})
>>> f.residual({"R": 2.0, "a24": 1.0, "a46": 1.0, "a68": 2.0})
0.0
"""

from __future__ import annotations

import ast
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

__all__ = ["Formula"]

_FUNCS = {"sqrt": math.sqrt, "sin": math.sin, "cos": math.cos, "tan": math.tan, "abs": abs}
_BINOPS = (ast.Add, ast.Sub, ast.Mult, ast.Div, ast.Pow)


@dataclass(frozen=True)
class Formula:
    """An equation ``lhs = rhs`` whose residual is ``lhs - rhs``."""

    text: str
    names: frozenset[str]
    _code: Any = field(repr=False, compare=False)

    @classmethod
    def parse(cls, text: str, allowed: set[str] | frozenset[str]) -> Formula:
        """Parse ``text``; raise ``ValueError`` naming the offending part.

        >>> Formula.parse("a = b", {"a"})
        Traceback (most recent call last):
        ...
        ValueError: unknown name 'b'
        """
        if text.count("=") != 1:
            raise ValueError("a formula needs exactly one '='")
        lhs, rhs = text.split("=")
        try:
            tree = ast.parse(f"({lhs}) - ({rhs})", mode="eval")
        except SyntaxError as exc:
            raise ValueError(f"cannot parse {text!r}: {exc.msg}") from None
        names: set[str] = set()
        for node in ast.walk(tree):
            if isinstance(node, ast.Name):
                if node.id in _FUNCS:
                    continue
                if node.id not in allowed:
                    raise ValueError(f"unknown name {node.id!r}")
                names.add(node.id)
            elif isinstance(node, ast.Call):
                if not (isinstance(node.func, ast.Name) and node.func.id in _FUNCS):
                    raise ValueError("only sqrt, sin, cos, tan and abs may be called")
            elif isinstance(node, ast.BinOp) and not isinstance(node.op, _BINOPS):
                raise ValueError(f"operator {type(node.op).__name__} not allowed")
            elif isinstance(node, ast.Constant) and not isinstance(node.value, (int, float)):
                raise ValueError("only numeric constants are allowed")
            elif not isinstance(
                node,
                (
                    ast.Expression,
                    ast.BinOp,
                    ast.UnaryOp,
                    ast.USub,
                    ast.UAdd,
                    ast.Name,
                    ast.Load,
                    ast.Constant,
                    ast.Call,
                    *_BINOPS,
                ),
            ):
                raise ValueError(f"{type(node).__name__} not allowed")
        code = compile(tree, "<formula>", "eval")
        return cls(text=text, names=frozenset(names), _code=code)

    def residual(self, values: Mapping[str, float]) -> float:
        """Return ``lhs - rhs`` evaluated at ``values``."""
        return float(eval(self._code, {"__builtins__": {}, **_FUNCS}, dict(values)))
