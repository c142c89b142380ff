"""Car profiles to and from files: CSV (x, y [, segment]) and JSON, and the shipped profiles.

Every reader checks the size before it parses and raises ProfileError with one line that
says what is wrong; nothing is half-read.
"""

from __future__ import annotations

import csv
import io
import json
from functools import cache
from pathlib import Path

from .profile import REGIONS, CarProfile, ProfileError

PROFILES_DIR = Path(__file__).resolve().parent.parent / "assets" / "profiles"
MAX_FILE_BYTES = 64 * 1024
"""Largest profile file accepted [bytes]."""


def _text(data: bytes | str) -> str:
    size = len(data.encode("utf-8") if isinstance(data, str) else data)
    if size > MAX_FILE_BYTES:
        raise ProfileError(
            f"the file is {size / 1024:.0f} KB; a profile file may be at most "
            f"{MAX_FILE_BYTES // 1024} KB"
        )
    if isinstance(data, str):
        return data
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError:
        raise ProfileError("the file is not text (UTF-8): give a CSV or JSON file") from None


def profile_from_csv(data: bytes | str, name: str = "Uploaded profile") -> CarProfile:
    """A profile from CSV: columns x, y in metres and an optional third column naming the
    segment that ends at each point (REGIONS; blank on the first row); an optional header
    row; lines starting with '#' are comments."""
    rows = [
        [cell.strip() for cell in row]
        for row in csv.reader(io.StringIO(_text(data)))
        if row and any(cell.strip() for cell in row) and not row[0].lstrip().startswith("#")
    ]
    if rows and not _is_number(rows[0][0]):
        rows = rows[1:]  # header
    if not rows:
        raise ProfileError("the CSV file has no data rows (x, y in metres)")
    widths = {len(row) for row in rows}
    if not widths <= {2, 3}:
        raise ProfileError(
            "each CSV row needs two columns, x and y in metres (and optionally a segment name)"
        )
    points = []
    for number, row in enumerate(rows, start=1):
        if not (_is_number(row[0]) and _is_number(row[1])):
            raise ProfileError(f"data row {number} is not two numbers: {', '.join(row[:2])!r}")
        points.append((float(row[0]), float(row[1])))
    segments = None
    if widths == {3}:
        segments = tuple(row[2].lower() for row in rows[1:])
    return CarProfile(points, segments, name=name)


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def profile_from_json(data: bytes | str, name: str = "Uploaded profile") -> CarProfile:
    """A profile from JSON: {"name", "note", "points": [[x, y], ...], "segments": [...]}
    (segments optional, one name per segment)."""
    try:
        document = json.loads(_text(data))
    except json.JSONDecodeError as error:
        raise ProfileError(
            f"the file is not valid JSON ({error.msg}, line {error.lineno})"
        ) from None
    if not isinstance(document, dict) or "points" not in document:
        raise ProfileError('a JSON profile needs a "points" list of [x, y] pairs in metres')
    segments = document.get("segments")
    if segments is not None and not (
        isinstance(segments, list) and all(isinstance(s, str) for s in segments)
    ):
        raise ProfileError(f'"segments" must be a list of names ({", ".join(REGIONS)})')
    return CarProfile(
        document["points"],
        None if segments is None else tuple(segments),
        name=str(document.get("name", name))[:80],
        note=str(document.get("note", ""))[:2000],
    )


def read_profile(data: bytes | str, filename: str) -> CarProfile:
    """A profile from an uploaded or local file, by its extension (.csv or .json)."""
    stem, _, extension = filename.rpartition(".")
    name = stem or filename
    if extension.lower() == "csv":
        return profile_from_csv(data, name)
    if extension.lower() == "json":
        return profile_from_json(data, name)
    raise ProfileError(f"{filename!r}: give a .csv or .json file")


def profile_to_json(profile: CarProfile) -> str:
    """The profile as JSON that `profile_from_json` reads back exactly."""
    return json.dumps(profile.to_dict(), indent=1)


def profile_to_csv(profile: CarProfile) -> str:
    """The profile as CSV (x, y, segment) that `profile_from_csv` reads back exactly."""
    out = io.StringIO()
    out.write(f"# {profile.name}: car side profile, metres, origin on the ground below the "
              "bonnet leading edge, x rearward, y up\n")  # fmt: skip
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(["x [m]", "y [m]", "segment"])
    for index, (x, y) in enumerate(profile.points):
        writer.writerow(
            [repr(float(x)), repr(float(y)), profile.segments[index - 1] if index else ""]
        )
    return out.getvalue()


@cache
def shipped_profiles() -> dict[str, CarProfile]:
    """The profiles in assets/profiles, by file stem."""
    return {
        path.stem: profile_from_json(path.read_bytes(), path.stem)
        for path in sorted(PROFILES_DIR.glob("*.json"))
    }


def load_profile(name_or_path: str) -> CarProfile:
    """A shipped profile by name (file stem), or a profile file by path."""
    shipped = shipped_profiles()
    if name_or_path in shipped:
        return shipped[name_or_path]
    path = Path(name_or_path)
    if not path.is_file():
        raise ProfileError(
            f"{name_or_path!r} is neither a shipped profile ({', '.join(shipped)}) nor a file"
        )
    if path.stat().st_size > MAX_FILE_BYTES:
        raise ProfileError(f"{path.name} is larger than {MAX_FILE_BYTES // 1024} KB")
    return read_profile(path.read_bytes(), path.name)
