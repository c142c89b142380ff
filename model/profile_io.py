"""Car profiles to and from files: CSV (x, y [, segment]) and JSON, and the shipped profiles.

Every reader checks the size before it parses and raises ProfileError with one line that
says what is wrong; nothing is half-read.
"""

from __future__ import annotations

import csv
import io
import json
import math
import re
from functools import cache
from pathlib import Path

from .export import csv_safe
from .impact_model import check_profile
from .numbers import PLAIN_NUMBER, spells_non_finite
from .profile import REGIONS, CarProfile, ProfileError
from .shipped import PROFILES
from .wheels import Wheels

MAX_FILE_BYTES = 64 * 1024
"""Largest profile file accepted [bytes]."""


MAX_DIGITS = 30
"""Longest coordinate accepted, in characters (a metre needs far fewer)."""
MAX_NESTING = 4
"""Deepest nesting of lists and objects in a JSON profile ({"points": [[x, y], ...]})."""


def _text(data: bytes | str) -> str:
    size = len(data.encode("utf-8", "surrogatepass") if isinstance(data, str) else data)
    if size > MAX_FILE_BYTES:
        raise ProfileError(
            f"the file is {size / 1024:.1f} KB ({size:,} bytes); a profile file may be at most "
            f"{MAX_FILE_BYTES // 1024} KB ({MAX_FILE_BYTES:,} bytes)"
        )
    if isinstance(data, bytes):
        try:
            data = data.decode("utf-8-sig")
        except UnicodeDecodeError:
            raise ProfileError("the file is not text (UTF-8): give a CSV or JSON file") from None
    if not data.strip():
        raise ProfileError("the file is empty: give x, y points in metres")
    if "\x00" in data:
        raise ProfileError("the file is not text (it holds NUL bytes): give a CSV or JSON file")
    return data


def _coordinate(text: str, where: str) -> float:
    """A CSV cell as a coordinate [m]; ProfileError saying `where` it is unless it is a plain
    decimal number."""
    if spells_non_finite(text):
        raise ProfileError(f"{where} is not a finite number: {shown(text)}")
    if len(text) > MAX_DIGITS or not PLAIN_NUMBER.fullmatch(text):
        raise ProfileError(f"{where} is not a number in metres: {shown(text)}")
    return float(text)


def shown(text: str, limit: int = 40) -> str:
    """`text` quoted for a one-line error message (repr), cut to `limit` characters."""
    return repr(text if len(text) <= limit else text[:limit] + "…")


def profile_from_csv(data: bytes | str, name: str = "Uploaded profile") -> CarProfile:
    """A profile from CSV: columns x, y in metres and an optional third column naming the
    segment that ends at each point (REGIONS; blank or absent on the first row); an
    optional header row; lines starting with '#' are comments. Any line ending (LF, CRLF,
    CR) will do."""
    try:
        parsed = list(csv.reader(_text(data).splitlines()))
    except csv.Error as error:
        raise ProfileError(f"the file is not CSV ({error})") from None
    rows = [
        [cell.strip() for cell in row]
        for row in parsed
        if row and any(cell.strip() for cell in row) and not row[0].lstrip().startswith("#")
    ]
    if rows and not PLAIN_NUMBER.fullmatch(rows[0][0]):
        rows = rows[1:]  # header
    if not rows:
        raise ProfileError("the CSV file has no data rows (x, y in metres)")
    named = any(len(row) == 3 for row in rows)
    points, segments = [], []
    for number, row in enumerate(rows, start=1):
        where = f"data row {number}"
        if len(row) not in (2, 3):
            raise ProfileError(
                f"{where} has {len(row)} column{'' if len(row) == 1 else 's'}: give x, y in "
                "metres and optionally a segment name"
            )
        points.append(tuple(_coordinate(cell, f"{where}, {axis}") for cell, axis in
                            zip(row[:2], "xy", strict=True)))  # fmt: skip
        if number == 1:
            continue
        segment = row[2].lower() if len(row) == 3 else ""
        if named and not segment:
            raise ProfileError(
                f"{where} has no segment name, though other rows name theirs ({', '.join(REGIONS)})"
            )
        if named and segment not in REGIONS:
            raise ProfileError(
                f"{where}: {shown(row[2])} is not a segment name ({', '.join(REGIONS)})"
            )
        segments.append(segment)
    return _profile(points, tuple(segments) if named else None, name=name)


def _profile(points, segments, **labels) -> CarProfile:
    """The CarProfile, checked against the model's bounds (`check_profile`)."""
    return check_profile(CarProfile(points, segments, **labels))


def _json_points(points) -> list[tuple[float, float]]:
    """The "points" of a JSON profile as (x, y) [m]; ProfileError naming the first bad point."""
    return _json_pairs(points, '"points"', "point", _json_number)


def _json_pairs(values, field: str, item: str, read) -> list[tuple[float, float]]:
    """A JSON list of [x, y] pairs [m], each number read by `read(value, what)`;
    ProfileError naming the `field` or the first bad `item` (counted from 1)."""
    if not isinstance(values, list):
        raise ProfileError(f"{field} must be a list of [x, y] pairs in metres")
    pairs = []
    for number, pair in enumerate(values, start=1):
        if not (isinstance(pair, list) and len(pair) == 2):
            raise ProfileError(f"{item} {number} is not an [x, y] pair of numbers in metres")
        pairs.append(
            tuple(read(v, f"{item} {number}, {axis}") for v, axis in zip(pair, "xy", strict=True))
        )
    return pairs


def _json_number(value, what: str) -> float:
    """A JSON number [m]; ProfileError saying `what` it is otherwise."""
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise ProfileError(f"{what} is not a number in metres")
    if isinstance(value, int) and abs(value) > 10**MAX_DIGITS:
        raise ProfileError(f"{what} is far too large for metres")
    return float(value)


def _wheel_number(value, what: str) -> float:
    """A finite JSON number [m] of the wheels (CarProfile checks the points' finiteness)."""
    number = _json_number(value, what)
    if not math.isfinite(number):
        raise ProfileError(f"{what} is not a finite number")
    return number


def _json_wheels(document: dict) -> Wheels | None:
    """The optional "wheel_centres" [[x, y], ...] and "wheel_radius" [m] of a JSON profile
    (both or neither), checked as numbers; CarProfile checks where they are."""
    given = [key in document for key in ("wheel_centres", "wheel_radius")]
    if not any(given):
        return None
    if not all(given):
        raise ProfileError('give both "wheel_centres" and "wheel_radius" (metres), or neither')
    pairs = _json_pairs(document["wheel_centres"], '"wheel_centres"', "wheel centre", _wheel_number)
    return Wheels(tuple(pairs), _wheel_number(document["wheel_radius"], '"wheel_radius"'))


def _nesting(text: str) -> int:
    """Deepest nesting of [ and { in JSON text, outside strings."""
    depth = deepest = 0
    for token in re.finditer(r'"(?:[^"\\]|\\.)*"|[\[\]{}]', text):
        mark = token.group()
        if mark in "[{":
            depth += 1
            deepest = max(deepest, depth)
        elif mark in "]}":
            depth -= 1
    return deepest


def profile_from_json(data: bytes | str, name: str = "Uploaded profile") -> CarProfile:
    """A profile from JSON: {"name", "note", "points": [[x, y], ...], "segments": [...],
    "wheel_centres": [[x, y], ...], "wheel_radius": r} (segments optional, one name per
    segment; the wheels optional, both fields or neither, in metres)."""
    text = _text(data)
    if _nesting(text) > MAX_NESTING:
        raise ProfileError(
            f"the JSON nests lists or objects more than {MAX_NESTING} deep: a profile is "
            '{"points": [[x, y], ...]}'
        )
    try:
        document = json.loads(text)
    except json.JSONDecodeError as error:
        raise ProfileError(
            f"the file is not valid JSON ({error.msg}, line {error.lineno})"
        ) from None
    except ValueError:  # an integer of thousands of digits
        raise ProfileError("the file holds a number with far too many digits") from None
    if not isinstance(document, dict) or "points" not in document:
        raise ProfileError('a JSON profile needs a "points" list of [x, y] pairs in metres')
    segments = document.get("segments")
    if segments is not None and not (
        isinstance(segments, list) and all(isinstance(s, str) for s in segments)
    ):
        raise ProfileError(f'"segments" must be a list of names ({", ".join(REGIONS)})')
    labels = {key: document.get(key, default) for key, default in (("name", name), ("note", ""))}
    if not all(isinstance(value, str) for value in labels.values()):
        raise ProfileError('"name" and "note" must be text')
    return _profile(
        _json_points(document["points"]),
        None if segments is None else tuple(segments),
        name=labels["name"][:80],
        note=labels["note"][:2000],
        wheels=_json_wheels(document),
    )


def read_profile(data: bytes | str, filename: str) -> CarProfile:
    """A profile from an uploaded or local file, by its extension (.csv or .json); one the
    model takes (`check_profile`), or ProfileError with a one-line reason."""
    stem, _, extension = filename.rpartition(".")
    name = stem or filename
    if extension.lower() == "csv":
        return profile_from_csv(data, name)
    if extension.lower() == "json":
        return profile_from_json(data, name)
    raise ProfileError(f"{shown(filename)}: give a .csv or .json file")


def profile_to_json(profile: CarProfile) -> str:
    """The profile as JSON that `profile_from_json` reads back exactly."""
    return json.dumps(profile.to_dict(), indent=1)


def profile_to_csv(profile: CarProfile) -> str:
    """The profile as CSV (x, y, segment) that `profile_from_csv` reads back exactly."""
    out = io.StringIO()
    out.write(f"# {csv_safe(profile.name)}: car side profile, metres, origin on the ground "
              "below the bonnet leading edge, x rearward, y up\n")  # fmt: skip
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(["x [m]", "y [m]", "segment"])
    for index, (x, y) in enumerate(profile.points):
        writer.writerow(
            [repr(float(x)), repr(float(y)), csv_safe(profile.segments[index - 1]) if index else ""]
        )
    return out.getvalue()


@cache
def shipped_profiles() -> dict[str, CarProfile]:
    """The profiles in assets/profiles, by file stem."""
    stems = sorted(
        file.name[: -len(".json")] for file in PROFILES.iterdir() if file.name.endswith(".json")
    )
    return {
        stem: profile_from_json((PROFILES / f"{stem}.json").read_bytes(), stem) for stem in stems
    }


def load_profile(name_or_path: str) -> CarProfile:
    """A shipped profile by name (file stem), or a profile file by path; ProfileError with a
    one-line reason for anything else."""
    shipped = shipped_profiles()
    if name_or_path in shipped:
        return shipped[name_or_path]
    path = Path(name_or_path)
    try:
        is_file, size = path.is_file(), path.stat().st_size if path.is_file() else 0
    except (OSError, ValueError):  # a name too long, or with a NUL byte, for the system
        is_file, size = False, 0
    if not is_file:
        raise ProfileError(
            f"{shown(name_or_path)} is neither a shipped profile ({', '.join(shipped)}) nor a file"
        )
    if size > MAX_FILE_BYTES:
        raise ProfileError(
            f"{shown(path.name)} is {size:,} bytes; a profile file may be at most "
            f"{MAX_FILE_BYTES:,} bytes"
        )
    try:
        data = path.read_bytes()
    except OSError as error:
        raise ProfileError(f"{shown(path.name)} cannot be read ({error.strerror})") from None
    return read_profile(data, path.name)
