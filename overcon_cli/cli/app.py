"""The ``overcon`` command group and the one place errors become exit codes.

Exit codes: 0 success; 1 a check did not pass (not mobile, not certified, counts differ from the
paper); 2 bad input, bad option or an output that could not be written (one line on stderr, no
traceback); 3 internal error (a bug: one line, rerun with ``--debug`` for the traceback);
130 interrupted (Ctrl-C); 141 the reader of the output went away (a broken pipe, as in
``overcon enumerate | head``): quiet, the output cut short; 143 terminated (SIGTERM, as sent by
``timeout``, CI job limits and ``docker stop``): like Ctrl-C, the document closed and one line.

Standard error is only ever a side channel: closed (``2>&-``), full or a pipe nobody reads, it
never changes what goes to stdout nor the exit code (:class:`_QuietStderr`).
"""

from __future__ import annotations

import contextlib
import io
import sys
from collections.abc import Iterator, Sequence
from typing import Any

import click

from overcon_cli import __version__
from overcon_cli.cli.options import catalog_option, common
from overcon_cli.cli.signals import EXIT_TERMINATED, Terminated, sigterm_raises
from overcon_cli.cli.state import state
from overcon_cli.model.errors import OverconError, ParameterError, one_line

__all__ = [
    "EXIT_FAILED",
    "EXIT_INPUT",
    "EXIT_INTERNAL",
    "EXIT_INTERRUPTED",
    "EXIT_OK",
    "EXIT_PIPE",
    "EXIT_TERMINATED",
    "OverconGroup",
    "cli",
    "main",
]

EXIT_OK, EXIT_FAILED, EXIT_INPUT, EXIT_INTERNAL, EXIT_INTERRUPTED = 0, 1, 2, 3, 130
EXIT_PIPE = 141  # 128 + SIGPIPE: what a shell reports for a process a closed pipe stops


class _Reported(Exception):
    """An error already turned into its one-line message and exit code."""

    def __init__(self, message: str, code: int) -> None:
        super().__init__(message)
        self.code = code


class _PipeClosed(Exception):
    """The reader of stdout went away (click would turn the broken pipe into exit 1)."""


class _Stopped(Exception):
    """SIGTERM stopped the command (click would turn the interrupt into an abort, after a blank
    line for the terminal's ``^C``)."""


class OverconGroup(click.Group):
    """A click group whose errors are one line on stderr with a documented exit code."""

    def invoke(self, ctx: click.Context) -> Any:
        try:
            return super().invoke(ctx)
        except (click.exceptions.Exit, click.exceptions.Abort, click.UsageError, _Reported, _PipeClosed):
            raise
        except Terminated:
            raise _Stopped from None
        except click.ClickException as exc:
            raise _Reported(exc.format_message(), EXIT_INPUT) from None
        except OverconError as exc:
            if state(ctx).debug:
                raise
            raise _Reported(self._in_flags(ctx, exc), EXIT_INPUT) from None
        except BrokenPipeError:
            raise _PipeClosed from None
        except (KeyboardInterrupt, OSError):
            raise
        except Exception as exc:  # a bug: stay one line unless --debug
            if state(ctx).debug:
                raise
            raise _Reported(
                f"internal error: {type(exc).__name__}: {exc} (rerun with --debug)", EXIT_INTERNAL
            ) from None

    def _in_flags(self, ctx: click.Context, exc: OverconError) -> str:
        """The error's line, a refused parameter named by the option of the command that sets it
        (core errors name parameters; ``ground 7: ...`` is ``--ground 7: ...`` here)."""
        name = ctx.invoked_subcommand
        command = self.get_command(ctx, name) if name else None
        if isinstance(exc, ParameterError) and command is not None:
            flag = "--" + exc.param.replace("_", "-")
            if any(flag in p.opts for p in command.params):
                return exc.naming(flag)
        return str(exc)

    def main(self, args: Sequence[str] | None = None, prog_name: str | None = None, **extra: Any) -> Any:  # type: ignore[override]
        extra.pop("standalone_mode", None)
        with _quiet_stderr(), sigterm_raises():
            if sys.stdout is None:  # started with stdout closed
                _say("error: cannot write the output: standard output is closed")
                sys.exit(EXIT_INPUT)
            _whole_pipe_writes()
            try:
                code = self._run(args, prog_name, extra)
            except Terminated:  # while another ending was said
                code = EXIT_TERMINATED
            sys.exit(code)

    def _run(self, args: Sequence[str] | None, prog_name: str | None, extra: dict[str, Any]) -> int:
        """Run the command; every way it can end as an exit code (and at most one line)."""
        try:
            rv = super().main(args, prog_name or "overcon", standalone_mode=False, **extra)
            sys.stdout.flush()
        except click.exceptions.Exit as exc:
            return exc.exit_code
        except (_Stopped, Terminated):
            _say("terminated")
            return EXIT_TERMINATED
        except (click.exceptions.Abort, KeyboardInterrupt) as exc:
            if isinstance(exc.__cause__, Terminated):  # before the command started
                _say("terminated")
                return EXIT_TERMINATED
            _say("interrupted")
            return EXIT_INTERRUPTED
        except click.UsageError as exc:
            hint = f" (try '{exc.ctx.command_path} --help')" if exc.ctx is not None else ""
            _say(f"error: {exc.format_message()}{hint}")
            return EXIT_INPUT
        except _Reported as exc:
            _say(f"error: {exc}" if exc.code != EXIT_INTERNAL else str(exc))
            return exc.code
        except (BrokenPipeError, _PipeClosed):
            _quiet_stdout()
            return EXIT_PIPE
        except OSError as exc:  # stdout could not be written (a full disk, a closed pipe)
            _quiet_stdout()
            _say(f"error: cannot write the output: {exc.strerror or exc}")
            return EXIT_INPUT
        return rv if isinstance(rv, int) else EXIT_OK


def _say(message: str) -> None:
    with contextlib.suppress(OSError):  # stderr gone too
        click.echo(f"overcon: {one_line(message, 1000)}", err=True)


def _tolerant(stream: Any) -> None:
    """On a stream whose encoding is not UTF-8 (``PYTHONIOENCODING=ascii``, a Latin-1 terminal),
    write what it cannot encode as ``\\uXXXX`` escapes instead of failing mid-batch."""
    encoding = str(getattr(stream, "encoding", "") or "").lower().replace("_", "-")
    if encoding in ("utf-8", "utf8") or not hasattr(stream, "reconfigure"):
        return
    with contextlib.suppress(ValueError, OSError, AttributeError, TypeError):
        stream.reconfigure(errors="backslashreplace")


class _QuietStderr(io.TextIOBase):
    """Standard error that never fails: a line it cannot write is dropped, and once it has
    failed (closed, a full disk, a pipe nobody reads) every later line is dropped too, so that
    neither stdout nor the exit code depends on it. ``None`` (stderr closed, ``2>&-``) writes
    nowhere. No ``buffer`` attribute: click writes through :meth:`write` too.
    """

    def __init__(self, stream: Any) -> None:
        super().__init__()
        self.stream = stream
        self.failed = stream is None
        self._encoding = str(getattr(stream, "encoding", None) or "utf-8")
        self._errors = str(getattr(stream, "errors", None) or "backslashreplace")

    @property
    def encoding(self) -> str:  # type: ignore[override]
        return self._encoding

    @property
    def errors(self) -> str:  # type: ignore[override]
        return self._errors

    def _call(self, name: str, *args: Any) -> Any:
        if self.failed:
            return None
        try:
            return getattr(self.stream, name)(*args)
        except (OSError, ValueError):  # ValueError: the stream was closed
            self.failed = True
            return None

    def write(self, text: str) -> int:
        if not isinstance(text, str):  # click probes with b"": this is a text stream
            raise TypeError(f"write() argument must be str, not {type(text).__name__}")
        self._call("write", text)
        return len(text)

    def flush(self) -> None:
        self._call("flush")

    def isatty(self) -> bool:
        return bool(self._call("isatty"))

    def writable(self) -> bool:
        return True


@contextlib.contextmanager
def _quiet_stderr() -> Iterator[None]:
    """``sys.stderr`` is a :class:`_QuietStderr` while the command runs (put back after, unless
    it failed: the old stream may still hold what it could not write)."""
    old = sys.stderr
    _tolerant(sys.stdout)
    _tolerant(old)
    quiet = _QuietStderr(old)
    sys.stderr = quiet
    try:
        yield
    finally:
        if sys.stderr is quiet and not quiet.failed:
            sys.stderr = old


def _whole_pipe_writes() -> None:
    """On a pipe, write stdout in pieces of at most ``PIPE_BUF`` bytes.

    Such a write is atomic: when the reader goes away it fails with EPIPE (exit 141) instead of
    returning a partial count, which CPython takes for success (``| head -c 10`` on a 250 kB
    document would otherwise exit 0 with the output cut).
    """
    import os
    import stat

    try:
        fd = sys.stdout.fileno()
        if not stat.S_ISFIFO(os.fstat(fd).st_mode):
            return
        sys.stdout.flush()
        encoding, errors = sys.stdout.encoding, sys.stdout.errors
    except (OSError, ValueError, AttributeError, io.UnsupportedOperation):
        return
    buffered = io.BufferedWriter(_PipePieces(fd), buffer_size=1 << 16)
    sys.stdout = io.TextIOWrapper(buffered, encoding=encoding, errors=errors)


class _PipePieces(io.RawIOBase):
    """A raw writer on a pipe's file descriptor that writes ``PIPE_BUF`` bytes at a time (closing
    it leaves the descriptor open: it is the process's stdout)."""

    def __init__(self, fd: int) -> None:
        super().__init__()
        self.fd = fd

    def write(self, data: Any) -> int:
        import os
        import select

        return os.write(self.fd, memoryview(data)[: select.PIPE_BUF])

    def writable(self) -> bool:
        return True

    def fileno(self) -> int:
        return self.fd


def _quiet_stdout() -> None:
    """After a broken pipe, point stdout at devnull so the interpreter's flush stays silent."""
    import os

    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError):
        pass


@click.group(
    "overcon",
    cls=OverconGroup,
    invoke_without_command=True,
    context_settings={"help_option_names": ["-h", "--help"], "max_content_width": 100},
)
@click.version_option(__version__, prog_name="overcon")
@catalog_option
@common
@click.pass_context
def cli(ctx: click.Context) -> None:
    """Structural synthesis of overconstrained parallel manipulators with general constraint one.

    Exit codes: 0 ok; 1 a check did not pass; 2 bad input, option or output; 3 internal error;
    130 interrupted (Ctrl-C); 141 output cut short (broken pipe); 143 terminated (SIGTERM): the
    output is closed as on Ctrl-C. A closed or full stderr changes neither stdout nor the code.
    """
    state(ctx)
    if ctx.invoked_subcommand is None:
        click.echo(ctx.get_help())


def register() -> None:
    """Attach every command module's commands to :data:`cli`."""
    from overcon_cli.cli import atlas_cmds, catalog_cmds, design_cmds, export_cmds, rrrs_cmds, sweep_cmds

    for module in (catalog_cmds, design_cmds, rrrs_cmds, export_cmds, sweep_cmds, atlas_cmds):
        for command in module.COMMANDS:
            cli.add_command(command)


register()


def main() -> None:
    """Console-script entry point."""
    cli.main()
