"""Reading users' files: regular files of bounded size, decoded strictly (never blocking, never printing).

Rules
-----
File (:func:`read_bytes`)
    Regular files only: a directory, FIFO, character or block device or socket is refused after
    ``os.stat`` and before any ``open``; the file is then opened with ``O_NONBLOCK`` (a file swapped
    for a FIFO between the two calls cannot block) and checked again with ``os.fstat``. The size
    is checked before reading (``max_bytes``, default :data:`MAX_BYTES` = 1 MiB) and at most
    ``max_bytes + 1`` bytes are ever read, so a file that grows meanwhile is caught too.
Text (:func:`decode_utf8`)
    Strict UTF-8 (overlong forms and encoded surrogates are errors); NUL bytes are refused with
    their offset; one leading byte-order mark is dropped; UTF-16/32 files are named as such.
Errors
    Every refusal raises :class:`~overcon_cli.model.errors.InputError` ``(path, key, reason)``
    whose message is one line (see :mod:`overcon_cli.data.safe_yaml`).


>>> decode_utf8("\ufeffa: 1".encode(), "p.yaml")
'a: 1'
>>> read_bytes("/no/such/file.yaml")
Traceback (most recent call last):
...
overcon_cli.model.errors.InputError: /no/such/file.yaml: file not found
"""

from __future__ import annotations

import errno
import os
import stat
from typing import Union

from overcon_cli.model.errors import InputError

__all__ = ["MAX_BYTES", "PathArg", "decode_utf8", "file_label", "read_at_most", "read_bytes"]

MAX_BYTES = 1 << 20  #: default size limit of an input file: 1 MiB

PathArg = Union[str, bytes, "os.PathLike[str]", "os.PathLike[bytes]"]


def file_label(path: object) -> str:
    """The name of ``path`` as text, for messages (bytes decoded with ``os.fsdecode``).

    Examples
    --------
    >>> file_label(b"p.yaml"), file_label("q.yaml")
    ('p.yaml', 'q.yaml')
    """
    if isinstance(path, (bytes, bytearray)):
        return os.fsdecode(bytes(path))
    if isinstance(path, os.PathLike):
        return file_label(os.fspath(path))
    return path if isinstance(path, str) else repr(path)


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
    label = file_label(path)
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
        data = read_at_most(fd, max_bytes + 1)
    except OSError as exc:
        raise InputError(label, None, _os_reason(exc, path)) from None
    finally:
        os.close(fd)
    if len(data) > max_bytes:
        raise InputError(label, None, f"file too large (more than {limit_text})")
    return data


def read_at_most(fd: int, n: int) -> bytes:
    """Read from the open file ``fd`` until end of file or ``n`` bytes, whichever comes first.

    Parameters
    ----------
    fd : int
        An open file descriptor.
    n : int
        Most bytes to read.

    Returns
    -------
    bytes
        What was read.
    """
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
