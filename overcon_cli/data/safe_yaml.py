"""A hardened reader for small YAML input files (parameter files, catalogs).

Depends only on PyYAML and the standard library; never prints. Files are read by
:mod:`overcon_cli.data.files` (regular files only, at most 1 MiB, strict UTF-8), plain scalars
resolved by :mod:`overcon_cli.data.yaml_scalars` (YAML 1.2 numbers, with the refusals listed
there).

Rules
-----
YAML (:func:`parse_text`)
    Parsed by a :class:`yaml.SafeLoader` subclass (:class:`StrictSafeLoader`, or its libyaml twin
    :class:`StrictCSafeLoader` when available; both take only *events* from the parser and build
    the result themselves, iteratively, so the rules below hold for both):

    * anchors (``&a``) and aliases (``*a``) are refused as soon as the parser meets them, so an
      alias bomb costs nothing;
    * duplicate keys in any mapping are refused (with both line numbers);
    * nesting deeper than ``max_depth`` (default 20) collections is refused when the 21st opens,
      without recursion, however deep the input is; at most ``max_nodes`` nodes (default 100 000);
    * keys must be strings (``1: x``, ``null: x``, ``true: x`` and collection keys are refused);
    * only one document; explicit tags only ``!``, ``!!str``, ``!!seq``, ``!!map`` (anything else,
      e.g. ``!!python/object``, ``!!binary``, ``!!timestamp``, is refused; nothing the document
      names is ever looked up or called);
    * strings must not contain NUL or lone surrogates (also not through ``"\\0"``/``"\\ud800"``);
    * the result holds only ``dict`` (str keys), ``list``, ``str``, ``int``, ``float``, ``bool``
      and ``None``.

Errors
    Every refusal raises :class:`InputFileError` ``(path, key, reason)`` whose message is one
    line: no newline or control character (they are escaped by :func:`escape_for_line`), long
    parts truncated with an ellipsis (path 160, key 60, reason 240 characters, a quoted value 60).
    Markup (``[red]``) is *not* escaped here: render messages with markup disabled.

>>> parse_text("a13: 0.3\\nalpha24: 1e1\\nname: 1:30\\n", "p.yaml")
{'a13': 0.3, 'alpha24': 10.0, 'name': '1:30'}
>>> parse_text("a: 1\\na: 2\\n", "p.yaml")
Traceback (most recent call last):
...
overcon_cli.model.errors.InputError: p.yaml: a: duplicate key (first at line 1, again at line 2)
>>> escape_for_line("bad\\nname\\x00" + "x" * 100, 20)
'bad\\\\nname\\\\x00xxxxxx…'
"""

from __future__ import annotations

import re
from typing import TYPE_CHECKING, Any

import yaml
from yaml.events import (
    AliasEvent,
    DocumentEndEvent,
    DocumentStartEvent,
    MappingEndEvent,
    MappingStartEvent,
    ScalarEvent,
    SequenceEndEvent,
    SequenceStartEvent,
    StreamEndEvent,
    StreamStartEvent,
)

from overcon_cli.data.files import MAX_BYTES, PathArg, decode_utf8, file_label, read_bytes
from overcon_cli.data.yaml_scalars import ScalarError, quote, resolve_plain, with_text
from overcon_cli.model.errors import InputError, escape_for_line, short_repr

__all__ = [
    "MAX_BYTES",
    "MAX_DEPTH",
    "MAX_NODES",
    "StrictCSafeLoader",
    "StrictSafeLoader",
    "decode_utf8",
    "parse_text",
    "read_bytes",
    "read_document",
]

MAX_DEPTH = 20  #: default limit of nested collections
MAX_NODES = 100_000  #: default limit of scalars plus collections in one document

_BAD_CHAR_RE = re.compile("[\x00\ud800-\udfff]")
_TAG = "tag:yaml.org,2002:"
_SCALAR_TAGS = frozenset({"!", _TAG + "str"})
_SEQ_TAGS = frozenset({"!", _TAG + "seq"})
_MAP_TAGS = frozenset({"!", _TAG + "map"})
_UNSET: Any = object()


def _short_tag(tag: str) -> str:
    return "!!" + tag[len(_TAG) :] if tag.startswith(_TAG) else tag


def _syntax_reason(exc: yaml.YAMLError) -> str:
    """One line describing a PyYAML or libyaml error."""
    if isinstance(exc, yaml.reader.ReaderError):
        char = f"#x{exc.character:04x}" if isinstance(exc.character, int) else "character"
        return f"YAML syntax error: unacceptable {char} at offset {exc.position}"
    mark = getattr(exc, "problem_mark", None) or getattr(exc, "context_mark", None)
    where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark is not None else ""
    problem = getattr(exc, "problem", None) or getattr(exc, "context", None) or type(exc).__name__
    return f"YAML syntax error{where}: {problem}"


class _Frame:
    __slots__ = ("container", "is_map", "key", "lines")

    def __init__(self, is_map: bool) -> None:
        self.is_map = is_map
        self.container: Any = {} if is_map else []
        self.key: Any = _UNSET
        self.lines: dict[str, int] = {}


class _StrictBuilder:
    """Builds plain objects from parser events, iteratively, enforcing the module's rules.

    Mixed into a PyYAML loader class; uses only the parser interface (``check_event``,
    ``peek_event``, ``get_event``), never PyYAML's composer, resolver or constructors.
    """

    label: str = "<string>"
    max_depth: int = MAX_DEPTH
    max_nodes: int = MAX_NODES
    allow_nonfinite: bool = False
    keep_text: bool = False

    if TYPE_CHECKING:  # the parser interface, from yaml.parser.Parser or yaml._yaml.CParser

        def check_event(self, *choices: Any) -> bool: ...
        def peek_event(self) -> Any: ...
        def get_event(self) -> Any: ...

    def get_single_data(self) -> object:
        """Build the stream's only document (``None`` for an empty stream)."""
        self._stack: list[_Frame] = []
        try:
            return self._document()
        except yaml.YAMLError as exc:
            raise self._fail(_syntax_reason(exc)) from None

    def get_single_node(self) -> Any:
        raise TypeError("strict loaders build plain data only; use get_single_data()")

    get_data = get_node = get_single_node

    # -- internals
    def _path(self) -> str | None:
        parts: list[str] = []
        for frame in getattr(self, "_stack", []):
            if frame.is_map:
                if frame.key is _UNSET:
                    break
                parts.append(("." if parts else "") + str(frame.key))
            else:
                parts.append(f"[{len(frame.container)}]")
        return "".join(parts) or None

    def _fail(self, reason: str, key: Any = _UNSET) -> InputError:
        return InputError(self.label, self._path() if key is _UNSET else key, reason)

    @staticmethod
    def _at(event: Any) -> str:
        mark = event.start_mark
        return f"line {mark.line + 1}, column {mark.column + 1}" if mark is not None else "unknown position"

    def _document(self) -> object:
        if not isinstance(self.get_event(), StreamStartEvent):  # pragma: no cover - parser invariant
            raise self._fail("YAML stream does not start")
        if self.check_event(StreamEndEvent):
            self.get_event()
            return None
        event = self.get_event()
        if not isinstance(event, DocumentStartEvent):  # pragma: no cover - parser invariant
            raise self._fail("YAML document does not start")
        value = self._node()
        if not isinstance(self.get_event(), DocumentEndEvent):  # pragma: no cover
            raise self._fail("YAML document does not end")
        if not self.check_event(StreamEndEvent):
            raise self._fail(
                f"more than one YAML document (the second starts at {self._at(self.peek_event())})", None
            )
        self.get_event()
        return value

    def _node(self) -> object:
        stack = self._stack
        nodes = 0
        while True:
            event = self.get_event()
            self._refuse_references(event)
            if isinstance(event, (ScalarEvent, MappingStartEvent, SequenceStartEvent)):
                nodes += 1
                if nodes > self.max_nodes:
                    raise self._fail(f"more than {self.max_nodes} values in the document ({self._at(event)})")
            if isinstance(event, ScalarEvent):
                done = self._scalar(event)
            elif isinstance(event, (MappingStartEvent, SequenceStartEvent)):
                self._open(event)
                continue
            elif isinstance(event, (MappingEndEvent, SequenceEndEvent)):
                done = stack.pop().container
            else:  # pragma: no cover - the parser emits nothing else inside a document
                raise self._fail(f"unexpected YAML event {type(event).__name__}")
            if not stack:
                return done
            self._attach(done, event)

    def _refuse_references(self, event: Any) -> None:
        if isinstance(event, AliasEvent):
            raise self._fail(
                f"aliases (*{escape_for_line(event.anchor, 40)}) are not allowed ({self._at(event)})"
            )
        if getattr(event, "anchor", None) is not None:
            raise self._fail(
                f"anchors (&{escape_for_line(event.anchor, 40)}) are not allowed ({self._at(event)})"
            )

    def _open(self, event: Any) -> None:
        """Start a mapping or a list."""
        stack = self._stack
        is_map = isinstance(event, MappingStartEvent)
        tag = event.tag
        if tag is not None and tag not in (_MAP_TAGS if is_map else _SEQ_TAGS):
            raise self._fail(f"tag {quote(_short_tag(tag))} is not allowed ({self._at(event)})")
        if stack and stack[-1].is_map and stack[-1].key is _UNSET:
            kind = "a mapping" if is_map else "a list"
            raise self._fail(f"mapping keys must be strings, got {kind} ({self._at(event)})")
        if len(stack) >= self.max_depth:
            raise self._fail(f"nested deeper than {self.max_depth} levels ({self._at(event)})")
        stack.append(_Frame(is_map))

    def _attach(self, done: object, event: Any) -> None:
        """Put a finished value into the collection being built: a list item, a key or a value."""
        top = self._stack[-1]
        if not top.is_map:
            top.container.append(done)
        elif top.key is _UNSET:
            if not isinstance(done, str):
                raise self._fail(
                    f"mapping keys must be strings, got {short_repr(done)} ({self._at(event)}; quote it)"
                )
            line = event.start_mark.line + 1 if event.start_mark is not None else 0
            if done in top.lines:
                raise self._fail(
                    f"duplicate key (first at line {top.lines[done]}, again at line {line})",
                    self._path_with(done),
                )
            top.lines[done] = line
            top.key = done
        else:
            top.container[top.key] = done
            top.key = _UNSET

    def _path_with(self, key: str) -> str:
        base = self._path()
        return key if base is None else f"{base}.{key}"

    def _scalar(self, event: Any) -> object:
        value: str = event.value
        bad = _BAD_CHAR_RE.search(value)
        if bad:
            what = "NUL character" if bad.group() == "\x00" else f"lone surrogate U+{ord(bad.group()):04X}"
            raise self._fail(f"{what} in a string ({self._at(event)})")
        tag = event.tag
        if tag is None:
            if event.implicit[0] and event.style in (None, ""):
                try:
                    out = resolve_plain(value, self.allow_nonfinite)
                except ScalarError as exc:
                    raise self._fail(f"{exc} ({self._at(event)})") from None
                return with_text(out, value) if self.keep_text else out
            return value
        if tag in _SCALAR_TAGS:
            return value
        raise self._fail(f"tag {quote(_short_tag(tag))} is not allowed ({self._at(event)})")


class StrictSafeLoader(_StrictBuilder, yaml.SafeLoader):
    """A :class:`yaml.SafeLoader` that builds plain data under the rules of this module.

    ``yaml.load(text, Loader=StrictSafeLoader)`` works (errors are labelled ``<string>``);
    prefer :func:`parse_text`, which labels errors with the file name.
    """


if hasattr(yaml, "CSafeLoader"):

    class StrictCSafeLoader(_StrictBuilder, yaml.CSafeLoader):
        """The libyaml twin of :class:`StrictSafeLoader` (only libyaml's parser is used)."""

else:  # pragma: no cover - PyYAML built without libyaml
    StrictCSafeLoader = None  # type: ignore[assignment,misc]


def parse_text(
    text: str,
    label: str,
    *,
    max_depth: int = MAX_DEPTH,
    max_nodes: int = MAX_NODES,
    allow_nonfinite: bool = False,
    fast: bool = True,
    keep_text: bool = False,
) -> object:
    """Parse one YAML document held in ``text`` under the rules of this module.

    Parameters
    ----------
    text : str
        The document (a leading byte-order mark is skipped by the parser).
    label : str
        Names the source in error messages (a file name).
    max_depth : int
        Most nested collections allowed (default 20).
    max_nodes : int
        Most values (scalars and collections) allowed (default 100 000).
    allow_nonfinite : bool
        Accept ``.inf``, ``-.inf`` and ``.nan`` (default: refuse them).
    fast : bool
        Use libyaml's parser when PyYAML has it (same rules, about 20 times faster).
    keep_text : bool
        Return every number written as a plain scalar as a :class:`~overcon_cli.data.yaml_scalars
        .FloatText` or :class:`~overcon_cli.data.yaml_scalars.IntText`: the ``float``/``int`` with
        the ``text`` it was written as (the exact decimal).

    Returns
    -------
    object
        ``None`` for an empty document, else a plain tree of ``dict`` (str keys), ``list``,
        ``str``, ``int``, ``float``, ``bool`` and ``None``.

    Raises
    ------
    InputFileError
        For every refusal, with a one-line message (never another exception).
    """
    if not isinstance(text, str):
        raise TypeError(f"text must be str, not {type(text).__name__}")
    bad = _BAD_CHAR_RE.search(text)
    if bad:
        line = text.count("\n", 0, bad.start()) + 1
        what = "NUL character" if bad.group() == "\x00" else f"lone surrogate U+{ord(bad.group()):04X}"
        raise InputError(label, None, f"{what} at line {line}: not a text file")
    cls: Any = StrictCSafeLoader if fast and StrictCSafeLoader is not None else StrictSafeLoader
    try:
        loader = cls(text)  # the pure-Python reader checks the characters here
    except yaml.YAMLError as exc:
        raise InputError(label, None, _syntax_reason(exc)) from None
    loader.label, loader.max_depth, loader.max_nodes, loader.allow_nonfinite = (
        label,
        max_depth,
        max_nodes,
        allow_nonfinite,
    )
    loader.keep_text = keep_text
    try:
        return loader.get_single_data()
    finally:
        loader.dispose()


def read_document(
    path: PathArg,
    max_bytes: int = MAX_BYTES,
    *,
    max_depth: int = MAX_DEPTH,
    max_nodes: int = MAX_NODES,
    allow_nonfinite: bool = False,
    fast: bool = True,
    keep_text: bool = False,
) -> object:
    """Read one YAML document from a regular file under all the rules of this module.

    Parameters
    ----------
    path : str, bytes or path-like
        The file; its name (decoded with ``os.fsdecode``) labels every error.
    max_bytes : int
        Size limit in bytes (default 1 MiB).
    max_depth, max_nodes, allow_nonfinite, fast, keep_text
        See :func:`parse_text`.

    Returns
    -------
    object
        ``None`` for an empty document, else a plain ``dict``/``list``/``str``/``int``/``float``/
        ``bool`` tree.

    Raises
    ------
    InputFileError
        For every problem with the file, its encoding or its YAML (never another exception).
    """
    label = file_label(path)
    text = decode_utf8(read_bytes(path, max_bytes), label)
    return parse_text(
        text,
        label,
        max_depth=max_depth,
        max_nodes=max_nodes,
        allow_nonfinite=allow_nonfinite,
        fast=fast,
        keep_text=keep_text,
    )
