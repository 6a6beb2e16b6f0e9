"""Bad input is an InputError (a ValueError) naming the file and the problem; command-line entry points
report it in one line and exit with status 2, as the executable does, instead of a traceback."""

from __future__ import annotations

import functools
import sys

from ._core import InputError

__all__ = ["InputError", "reports_input_errors"]


def reports_input_errors(main):
    """Wraps a main(argv) -> int: an InputError becomes 'error: ...' on stderr and exit status 2."""
    @functools.wraps(main)
    def wrapped(*args, **kwargs) -> int:
        try:
            return main(*args, **kwargs)
        except InputError as e:
            print(f"error: {e}", file=sys.stderr)
            return 2
    return wrapped
