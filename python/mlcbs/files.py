"""Reading inputs and writing results so that nothing is lost or corrupted: text that cannot be decoded is an
InputError naming the file, CSV rows are appended whole under a lock, a torn last line (left by a kill or a
full disk) is cut off before the next row, and files are published under their final names only when
complete, never over an existing file."""

from __future__ import annotations

import csv
import fcntl
import io
import os
from pathlib import Path
from typing import Iterator

from ._core import InputError


def read_text(path: os.PathLike | str) -> str:
    """The UTF-8 text of a file; InputError naming the file for unreadable or undecodable content."""
    try:
        data = Path(path).read_bytes()
    except OSError as e:
        raise InputError(f"{os.fsdecode(path)}: cannot be read ({e.strerror})") from None
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as e:
        line = data[:e.start].count(b"\n") + 1
        raise InputError(f"{os.fsdecode(path)}:{line}: not UTF-8 text (byte {data[e.start]:#04x} at offset "
                         f"{e.start})") from None


def _complete_length(f) -> int:
    """Length of the file up to and including its last newline."""
    f.seek(0, os.SEEK_END)
    end = f.tell()
    while end > 0:
        start = max(0, end - 65536)
        f.seek(start)
        chunk = f.read(end - start)
        i = chunk.rfind(b"\n")
        if i >= 0:
            return start + i + 1
        end = start
    return 0


def append_row(csv_path: Path, row: dict) -> int:
    """Appends one row to a CSV (a new file gets the header first) under an exclusive lock, in one write,
    synced to disk, so that concurrent writers never interleave or write the header twice. A file with other
    columns is refused (InputError). A torn last line is cut off first; returns the bytes cut (0 normally)."""
    header = list(row)
    text = io.StringIO()
    writer = csv.DictWriter(text, fieldnames=header, lineterminator="\n")
    writer.writerow(row)
    header_line = ",".join(header)
    csv_path.parent.mkdir(parents=True, exist_ok=True)
    with open(csv_path, "a+b") as f:
        fcntl.flock(f.fileno(), fcntl.LOCK_EX)  # released when the file is closed
        complete = _complete_length(f)
        f.seek(0)
        first = f.readline().rstrip(b"\r\n").decode("utf-8", "replace")
        size = f.seek(0, os.SEEK_END)
        if size > 0 and (first != header_line if complete > 0 else not header_line.startswith(first)):
            raise InputError(f"{csv_path}: its columns are not those this version writes "
                             f"(differing: {sorted(set(first.split(',')) ^ set(header))}); use a new file")
        torn = size - complete
        if torn:
            f.truncate(complete)
        data = (header_line + "\n" if complete == 0 else "") + text.getvalue()
        f.write(data.encode("utf-8"))
        f.flush()
        os.fsync(f.fileno())
    return torn


def read_rows(csv_path: Path) -> Iterator[dict]:
    """The complete rows of a CSV as dicts; a torn last line (no final newline) is not a row."""
    text = read_text(csv_path)
    if text and not text.endswith("\n"):
        text = text[:text.rfind("\n") + 1]
    yield from csv.DictReader(io.StringIO(text))


def header_of(csv_path: Path) -> list[str] | None:
    """The column names of a CSV, or None if it does not exist or is empty."""
    if not csv_path.exists() or csv_path.stat().st_size == 0:
        return None
    with open(csv_path, "rb") as f:
        first = f.readline()
    if not first.endswith(b"\n"):
        return None  # a torn header: append_row rewrites it
    return next(csv.reader([first.decode("utf-8", "replace").rstrip("\r\n")]), None)


def publish(temporary: Path, final: Path) -> None:
    """Gives a finished file its final name; refuses (InputError) if that name exists, never overwriting."""
    try:
        os.link(temporary, final)  # atomic, and fails if `final` exists
    except FileExistsError:
        raise InputError(f"{final}: already exists; refusing to overwrite it") from None
    os.unlink(temporary)
