"""A hardened reader for small YAML input files (parameter files, catalogs).

Depends only on PyYAML and the standard library; never prints.

Rules
-----
File (:func:`read_bytes`, :func:`read_document`)
    Regular files only: a directory, FIFO, character or block device or socket is refused after
    ``os.stat`` and before any ``open``; the file is then opened with ``O_NONBLOCK`` (a file swapped
    for a FIFO between the two calls cannot block) and checked again with ``os.fstat``. The size
    is checked before reading (``max_bytes``, default :data:`MAX_BYTES` = 1 MiB) and at most
    ``max_bytes + 1`` bytes are ever read, so a file that grows meanwhile is caught too.
Text (:func:`decode_utf8`)
    Strict UTF-8 (overlong forms and encoded surrogates are errors); NUL bytes are refused with
    their offset; one leading byte-order mark is dropped; UTF-16/32 files are named as such.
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

Plain scalars (numbers the way a user means them)
    YAML 1.2 core schema, with one deliberate refusal:

    ==========================  ===================================================================
    ``~ null Null NULL``, empty  ``None``
    ``true True TRUE`` ...       ``bool`` (``yes no on off y n`` stay strings, as in YAML 1.2)
    ``12 -3 +0``                 ``int``
    ``040 -007 00``              **error**: a leading zero means octal (32) to YAML 1.1 readers
                                 such as PyYAML's own loaders, but decimal (40) to YAML 1.2
                                 readers; since the same file gives different numbers in
                                 different tools, it is refused: write ``40`` (or ``0o40``).
    ``0o17 0x1F``                ``int`` (1.2 core octal and hexadecimal, unambiguous)
    ``1e308 1E5 .5 -2. 6.02e23`` ``float`` (a dot is not needed, unlike YAML 1.1)
    ``1:30``                     the string ``'1:30'`` (no sexagesimal 90)
    ``1_000``                    the string ``'1_000'`` (no digit separators: YAML 1.2 has none,
                                 and a string can never be silently taken for a number; a caller
                                 expecting a number reports "must be a number, got '1_000'")
    ``2001-12-14``               the string (no timestamps)
    ``1e400 -1e400``             **error**: overflows to infinity
    ``1e-400``                   **error**: a non-zero number that underflows to 0.0
    integer beyond float range   **error** (``|n| > 1.797e308``; checked before conversion, so
                                 10 000 digits cost nothing and never hit Python's int limits)
    ``.inf -.inf .nan``          **error** unless ``allow_nonfinite=True``
    ==========================  ===================================================================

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

import errno
import os
import re
import stat
import sys
from typing import TYPE_CHECKING, Any, Union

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

from overcon_cli.model.errors import InputError, escape_for_line, short_repr

MAX_BYTES = 1 << 20  #: default size limit of an input file: 1 MiB
MAX_DEPTH = 20  #: default limit of nested collections
MAX_NODES = 100_000  #: default limit of scalars plus collections in one document
VALUE_LIMIT = 60

PathArg = Union[str, bytes, "os.PathLike[str]", "os.PathLike[bytes]"]


def _label(path: object) -> str:
    if isinstance(path, (bytes, bytearray)):
        return os.fsdecode(bytes(path))
    if isinstance(path, os.PathLike):
        return _label(os.fspath(path))
    return path if isinstance(path, str) else repr(path)


def _quote(text: str) -> str:
    return "'" + escape_for_line(text, VALUE_LIMIT) + "'"


# ------------------------------------------------------------------------------ files

_FILE_KINDS = (
    (stat.S_ISDIR, "a directory"),
    (stat.S_ISFIFO, "a FIFO (named pipe)"),
    (stat.S_ISCHR, "a character device"),
    (stat.S_ISBLK, "a block device"),
    (stat.S_ISSOCK, "a socket"),
)
_ERRNO_REASONS = {
    errno.ENOENT: "file not found",
    errno.EACCES: "permission denied",
    errno.EPERM: "permission denied",
    errno.ENAMETOOLONG: "file name too long",
    errno.ELOOP: "too many levels of symbolic links",
    errno.ENOTDIR: "a component of the path is not a directory",
    errno.EISDIR: "not a regular file (a directory)",
}


def _not_regular(mode: int) -> str:
    for test, name in _FILE_KINDS:
        if test(mode):
            return f"not a regular file ({name})"
    return "not a regular file"


def _os_reason(exc: OSError, path: PathArg) -> str:
    if exc.errno == errno.ENOENT:
        try:
            if stat.S_ISLNK(os.lstat(path).st_mode):
                return "broken symbolic link (its target does not exist)"
        except (OSError, ValueError):
            pass
    reason = _ERRNO_REASONS.get(exc.errno or 0)
    if reason is None:
        reason = f"cannot read: {os.strerror(exc.errno) if exc.errno else type(exc).__name__}"
    return reason


def _size(n: int) -> str:
    return f"{n} bytes" if n < 1 << 20 or n % (1 << 20) else f"{n >> 20} MiB"


def read_bytes(path: PathArg, max_bytes: int = MAX_BYTES) -> bytes:
    """Read a regular file of at most ``max_bytes`` bytes, never blocking and never reading more.

    Parameters
    ----------
    path : str, bytes or path-like
        The file.
    max_bytes : int
        Size limit; at most ``max_bytes + 1`` bytes are read.

    Returns
    -------
    bytes
        The file's content.

    Raises
    ------
    InputFileError
        When the file is missing, unreadable, not a regular file (directory, FIFO, device,
        socket) or larger than ``max_bytes``.
    """
    label = _label(path)
    limit_text = _size(max_bytes)
    try:
        st = os.stat(path)
    except OSError as exc:
        raise InputError(label, None, _os_reason(exc, path)) from None
    except ValueError:  # embedded NUL in the name
        raise InputError(label, None, "invalid file name (contains a NUL character)") from None
    if not stat.S_ISREG(st.st_mode):
        raise InputError(label, None, _not_regular(st.st_mode))
    if st.st_size > max_bytes:
        raise InputError(label, None, f"file too large ({_size(st.st_size)}; the limit is {limit_text})")
    flags = (
        os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_NOCTTY", 0) | getattr(os, "O_CLOEXEC", 0)
    )
    try:
        fd = os.open(path, flags)
    except OSError as exc:
        raise InputError(label, None, _os_reason(exc, path)) from None
    try:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode):  # replaced between stat and open
            raise InputError(label, None, _not_regular(st.st_mode))
        if st.st_size > max_bytes:
            raise InputError(label, None, f"file too large ({_size(st.st_size)}; the limit is {limit_text})")
        data = _read_at_most(fd, max_bytes + 1)
    except OSError as exc:
        raise InputError(label, None, _os_reason(exc, path)) from None
    finally:
        os.close(fd)
    if len(data) > max_bytes:
        raise InputError(label, None, f"file too large (more than {limit_text})")
    return data


def _read_at_most(fd: int, n: int) -> bytes:
    """Read until end of file or ``n`` bytes, whichever comes first."""
    chunks: list[bytes] = []
    remaining = n
    while remaining > 0:
        chunk = os.read(fd, min(remaining, 1 << 16))
        if not chunk:
            break
        chunks.append(chunk)
        remaining -= len(chunk)
    return b"".join(chunks)


_BOMS = (
    (b"\x00\x00\xfe\xff", "UTF-32"),
    (b"\xff\xfe\x00\x00", "UTF-32"),
    (b"\xfe\xff", "UTF-16"),
    (b"\xff\xfe", "UTF-16"),
)


def decode_utf8(data: bytes, label: str) -> str:
    """Decode strictly as UTF-8, refusing NUL bytes and dropping one leading byte-order mark.

    Raises
    ------
    InputFileError
        For a NUL byte, a UTF-16/32 byte-order mark or any invalid UTF-8 sequence (with offset
        and line).
    """
    for bom, name in _BOMS:
        if data.startswith(bom):
            raise InputError(label, None, f"the file is {name} encoded; only UTF-8 is accepted")
    nul = data.find(b"\x00")
    if nul >= 0:
        line = data.count(b"\n", 0, nul) + 1
        raise InputError(label, None, f"NUL byte at offset {nul} (line {line}): not a text file")
    try:
        text = data.decode("utf-8", "strict")
    except UnicodeDecodeError as exc:
        line = data.count(b"\n", 0, exc.start) + 1
        bad = data[exc.start : min(exc.end, exc.start + 4)].hex(" ")
        raise InputError(
            label, None, f"not valid UTF-8: byte(s) {bad} at offset {exc.start} (line {line})"
        ) from None
    return text.removeprefix("\ufeff")


def read_document(
    path: PathArg,
    max_bytes: int = MAX_BYTES,
    *,
    max_depth: int = MAX_DEPTH,
    max_nodes: int = MAX_NODES,
    allow_nonfinite: bool = False,
    fast: bool = True,
) -> object:
    """Read one YAML document from a regular file under all the rules of this module.

    Parameters
    ----------
    path : str, bytes or path-like
        The file; its name (decoded with ``os.fsdecode``) labels every error.
    max_bytes : int
        Size limit in bytes (default 1 MiB).
    max_depth, max_nodes, allow_nonfinite, fast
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
    label = _label(path)
    text = decode_utf8(read_bytes(path, max_bytes), label)
    return parse_text(
        text, label, max_depth=max_depth, max_nodes=max_nodes, allow_nonfinite=allow_nonfinite, fast=fast
    )


# ------------------------------------------------------------------------------- YAML

_NULLS = frozenset({"", "~", "null", "Null", "NULL"})
_TRUE = frozenset({"true", "True", "TRUE"})
_FALSE = frozenset({"false", "False", "FALSE"})
_INT_RE = re.compile(r"[-+]?[0-9]+")
_OCT_RE = re.compile(r"0o[0-7]+")
_HEX_RE = re.compile(r"0x[0-9a-fA-F]+")
_FLOAT_RE = re.compile(r"[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?")
_INF_RE = re.compile(r"[-+]?\.(?:inf|Inf|INF)")
_NAN_RE = re.compile(r"\.(?:nan|NaN|NAN)")
_NONZERO_RE = re.compile(r"[1-9]")
_BAD_CHAR_RE = re.compile("[\x00\ud800-\udfff]")
_MAX_INT = int(sys.float_info.max)
_MAX_DIGITS = 310  # more decimal digits than any integer inside float range
_TAG = "tag:yaml.org,2002:"
_SCALAR_TAGS = frozenset({"!", _TAG + "str"})
_SEQ_TAGS = frozenset({"!", _TAG + "seq"})
_MAP_TAGS = frozenset({"!", _TAG + "map"})
_UNSET: Any = object()


class _ScalarError(Exception):
    """A plain scalar that must be refused (reason only)."""


def _resolve_plain(text: str, allow_nonfinite: bool) -> object:
    """YAML 1.2 core resolution of an untagged plain scalar, with the refusals of the module."""
    if text in _NULLS:
        return None
    if text in _TRUE:
        return True
    if text in _FALSE:
        return False
    first = text[0]
    if not (first.isdigit() or first in "+-."):
        return text
    if _INT_RE.fullmatch(text):
        digits = text.lstrip("+-")
        if len(digits) > 1 and digits[0] == "0":
            raise _ScalarError(
                f"ambiguous number {_quote(text)}: a leading zero is octal in YAML 1.1 and decimal "
                f"in YAML 1.2; write it without the zero (or 0o... for octal, or quote it for text)"
            )
        value = int(text) if len(digits) <= _MAX_DIGITS else None
        if value is None or abs(value) > _MAX_INT:
            raise _ScalarError(
                f"integer out of range ({len(digits)} digits; the limit is about 1.8e308): {_quote(text)}"
            )
        return value
    if _OCT_RE.fullmatch(text) or _HEX_RE.fullmatch(text):
        if len(text) > 2 + 4 * _MAX_DIGITS:
            raise _ScalarError(f"integer out of range: {_quote(text)}")
        value = int(text[2:], 8 if text[1] == "o" else 16)
        if value > _MAX_INT:
            raise _ScalarError(f"integer out of range: {_quote(text)}")
        return value
    if _FLOAT_RE.fullmatch(text):
        number = float(text)
        if number in (float("inf"), float("-inf")):
            raise _ScalarError(f"number out of range (overflows to infinity): {_quote(text)}")
        if number == 0.0 and _NONZERO_RE.search(re.split("[eE]", text, maxsplit=1)[0]):
            raise _ScalarError(f"number out of range (a non-zero value that underflows to 0): {_quote(text)}")
        return number
    if _INF_RE.fullmatch(text) or _NAN_RE.fullmatch(text):
        if not allow_nonfinite:
            raise _ScalarError(f"non-finite number {_quote(text)} is not allowed")
        return float(text.replace(".", "", 1))
    return text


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
            if isinstance(event, AliasEvent):
                raise self._fail(
                    f"aliases (*{escape_for_line(event.anchor, 40)}) are not allowed ({self._at(event)})"
                )
            if getattr(event, "anchor", None) is not None:
                raise self._fail(
                    f"anchors (&{escape_for_line(event.anchor, 40)}) are not allowed ({self._at(event)})"
                )
            if isinstance(event, (ScalarEvent, MappingStartEvent, SequenceStartEvent)):
                nodes += 1
                if nodes > self.max_nodes:
                    raise self._fail(f"more than {self.max_nodes} values in the document ({self._at(event)})")
            if isinstance(event, ScalarEvent):
                done = self._scalar(event)
            elif isinstance(event, (MappingStartEvent, SequenceStartEvent)):
                is_map = isinstance(event, MappingStartEvent)
                tag = event.tag
                if tag is not None and tag not in (_MAP_TAGS if is_map else _SEQ_TAGS):
                    raise self._fail(f"tag {_quote(_short_tag(tag))} is not allowed ({self._at(event)})")
                if stack and stack[-1].is_map and stack[-1].key is _UNSET:
                    kind = "a mapping" if is_map else "a list"
                    raise self._fail(f"mapping keys must be strings, got {kind} ({self._at(event)})")
                if len(stack) >= self.max_depth:
                    raise self._fail(f"nested deeper than {self.max_depth} levels ({self._at(event)})")
                stack.append(_Frame(is_map))
                continue
            elif isinstance(event, (MappingEndEvent, SequenceEndEvent)):
                done = stack.pop().container
            else:  # pragma: no cover - the parser emits nothing else inside a document
                raise self._fail(f"unexpected YAML event {type(event).__name__}")
            if not stack:
                return done
            top = stack[-1]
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
                    return _resolve_plain(value, self.allow_nonfinite)
                except _ScalarError as exc:
                    raise self._fail(f"{exc} ({self._at(event)})") from None
            return value
        if tag in _SCALAR_TAGS:
            return value
        raise self._fail(f"tag {_quote(_short_tag(tag))} is not allowed ({self._at(event)})")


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
    try:
        return loader.get_single_data()
    finally:
        loader.dispose()
