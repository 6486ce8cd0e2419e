"""Command line: ``datcom-py deck.dcm`` runs a deck like ``datcom`` does;
``datcom-py SUBCOMMAND ...`` runs one of the tools below.

Each subcommand lives in its own module of this package, exposing
``add_arguments(parser)`` and ``run(args) -> int``; modules are imported only
when their command is called, so start-up stays light. Only this package
ties ``datcom_py``, ``parsers`` and ``comparisons`` together.
"""

from __future__ import annotations

import argparse
import importlib
import signal
import sys

# name -> (module, one-line help)
COMMANDS: dict[str, tuple[str, str]] = {
    "run": ("datcom_py.cli.run", "run a deck and write datcom.out (the default command)"),
    "check": ("datcom_py.cli.check", "check a deck and print its errors compiler-style"),
    "convert": ("datcom_py.cli.convert", "read a datcom.out report and export it as JSON or CSV"),
    "parity": ("datcom_py.cli.parity", "compare two datcom.out reports value by value"),
    "sections": ("datcom_py.cli.sections", "airfoil section data with both method sets"),
    "validate": ("datcom_py.cli.validate", "re-run a validation case against experiment"),
    "stability": ("datcom_py.cli.stability", "modes, handling qualities and stability verdicts"),
}


def _build_parser(name: str) -> argparse.ArgumentParser:
    module_name, help_text = COMMANDS[name]
    module = importlib.import_module(module_name)
    parser = argparse.ArgumentParser(prog=f"datcom-py {name}" if name != "run" else "datcom-py",
                                     description=help_text)
    module.add_arguments(parser)
    parser.set_defaults(_module=module)
    return parser


def _usage() -> str:
    lines = ["usage: datcom-py DECK.dcm [-o PATH] | datcom-py COMMAND ...", "", "commands:"]
    for name, (_, help_text) in COMMANDS.items():
        lines.append(f"  {name:<10} {help_text}")
    lines += ["", "datcom-py run --help lists the exit status of a run (0 computed, 1 pages marked,",
              "2 input errors, 3 deck unreadable or report unwritable, 4 internal error, 130 interrupted)."]
    return "\n".join(lines)


class Terminated(KeyboardInterrupt):
    """SIGTERM, turned into an interrupt so that every ``finally`` and
    ``except BaseException`` on the way up (the atomic report writer's
    clean-up) runs before the process exits."""


def _on_sigterm(signum, frame):
    raise Terminated()


def _dispatch(argv: list[str]) -> int:
    if not argv or argv[0] in ("-h", "--help"):
        print(_usage())
        return 0 if argv else 2
    if argv[0] in ("-V", "--version"):
        from datcom_py import __version__
        print(f"datcom-py {__version__}")
        return 0
    name = argv[0] if argv[0] in COMMANDS else "run"
    rest = argv[1:] if argv[0] in COMMANDS else argv
    parser = _build_parser(name)
    args = parser.parse_args(rest)
    return int(args._module.run(args) or 0)


def main(argv: list[str] | None = None) -> int:
    """The command line; returns the exit status and never lets a Python
    traceback out: Ctrl-C or SIGTERM -> 130, a file that cannot be read or
    written -> 3, an unexpected exception (a bug) -> 4 with one line
    (``DATCOM_PY_DEBUG=1`` prints its traceback)."""
    from datcom_py.cli.run import INTERNAL, INTERRUPTED, NOT_READ, internal_error_lines
    from datcom_py.errors import DatcomError

    argv = list(sys.argv[1:] if argv is None else argv)
    previous = None
    try:
        previous = signal.signal(signal.SIGTERM, _on_sigterm)
    except ValueError:  # not the main thread: leave signals alone
        pass
    try:
        return _dispatch(argv)
    except KeyboardInterrupt as exc:
        print(f"datcom-py: {'terminated' if isinstance(exc, Terminated) else 'interrupted'}",
              file=sys.stderr)
        return INTERRUPTED
    except OSError as exc:  # a file of a subcommand that cannot be read or written
        where = f" {exc.filename}" if exc.filename else ""
        print(f"datcom-py: cannot use{where}: {exc.strerror or exc}", file=sys.stderr)
        return NOT_READ
    except DatcomError as exc:  # a library error a subcommand did not report itself
        print(f"datcom-py: {exc}", file=sys.stderr)
        return NOT_READ
    except Exception as exc:  # noqa: BLE001 - a bug: one line, not a traceback
        print("\n".join(internal_error_lines(exc)), file=sys.stderr)
        return INTERNAL
    finally:
        if previous is not None:
            signal.signal(signal.SIGTERM, previous)


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
