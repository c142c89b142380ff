"""Command line: ``python -m model solve|curves|reconstruct [--input-name VALUE ...]``.

Flags are the ImpactModel input names with dashes; ``--help`` lists each with its unit and
default. A bad value exits with status 2 and one line on stderr.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys

import numpy as np
import param

from .export import curves_to_csv, to_json_value
from .impact import ImpactModel, Quantity, check_speeds
from .profile import ProfileError
from .profile_io import load_profile, shipped_profiles, shown
from .reconstruct import add_reconstruct_command, run_reconstruct
from .solution import OUTPUT_DESCRIPTIONS, OUTPUT_UNITS, PER_SPEED

MAX_SPEEDS = 100_000


class _Parser(argparse.ArgumentParser):
    """An argument parser whose errors are one line on stderr, exit status 2."""

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {message} (see --help)\n")


def _finite_float(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{shown(text)} is not a number") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"{shown(text)} is not a finite number")
    return value


def parse_speeds(text: str) -> np.ndarray:
    """'A:B:STEP' (A to B inclusive, in m/s) or a comma list '5,10,15'; at most MAX_SPEEDS
    speeds, each within the bounds of the `impact_speed` input (`check_speeds`)."""
    shape = f"{shown(text)} is not A:B:STEP (with B >= A, STEP > 0) or a comma list of speeds"
    ranged = ":" in text
    try:
        values = [float(part) for part in text.split(":" if ranged else ",")]
    except ValueError:
        raise argparse.ArgumentTypeError(f"{shape} in m/s") from None
    if not all(math.isfinite(value) for value in values):
        raise argparse.ArgumentTypeError(f"{shown(text)}: speeds must be finite numbers (m/s)")
    if ranged:
        if len(values) != 3 or not values[2] > 0 or values[1] < values[0]:
            raise argparse.ArgumentTypeError(f"{shape} in m/s")
        start, stop, step = values
        intervals = (stop - start) / step  # inf when it overflows
        if not intervals < MAX_SPEEDS:
            raise argparse.ArgumentTypeError(f"{shown(text)} gives more than {MAX_SPEEDS} speeds")
        values = start + step * np.arange(math.floor(intervals + 1e-9) + 1)
    try:
        return check_speeds(values)
    except ValueError as error:
        raise argparse.ArgumentTypeError(f"{shown(text)}: {error}") from None


def _profile(text: str):
    try:
        return load_profile(text)
    except ProfileError as error:
        raise argparse.ArgumentTypeError(str(error)) from None


def _add_input_flags(parser: argparse.ArgumentParser) -> None:
    group = parser.add_argument_group("model inputs (SI units, angles in degrees)")
    group.add_argument(
        "--profile",
        type=_profile,
        metavar="NAME|FILE",
        help="a car side profile instead of the secant line: a shipped one "
        f"({', '.join(shipped_profiles())}) or a .csv/.json file; it sets the bonnet height "
        "and angle",
    )
    for name, parameter in ImpactModel.param.objects().items():
        if name == "name":
            continue
        flag = "--" + name.replace("_", "-")
        doc = parameter.doc
        if isinstance(parameter, Quantity):
            low, high = parameter.bounds
            default = (
                "scaled with height" if parameter.default is None else f"{parameter.default:g}"
            )
            unit = parameter.unit
            group.add_argument(
                flag,
                dest=name,
                type=_finite_float,
                metavar=unit.upper() if unit != "1" else "RATIO",
                help=f"{doc}; {low:g} to {high:g} {unit}, default {default}",
            )
        elif isinstance(parameter, param.Selector):
            group.add_argument(
                flag,
                dest=name,
                choices=parameter.objects,
                help=f"{doc}; default {parameter.default}",
            )
        elif isinstance(parameter, param.Boolean):
            group.add_argument(
                flag,
                dest=name,
                action=argparse.BooleanOptionalAction,
                help=f"{doc}; default {'on' if parameter.default else 'off'}",
            )


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(
        prog="python -m model",
        description="Single-segment rigid-body model of the pedestrian-car collision.",
    )
    commands = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    solve = commands.add_parser("solve", help="outputs at one impact speed")
    solve.add_argument("--json", action="store_true", help="print one JSON object")
    _add_input_flags(solve)
    curves = commands.add_parser("curves", help="outputs over a range of impact speeds")
    curves.add_argument(
        "--speeds",
        type=parse_speeds,
        default=parse_speeds("2:25:0.5"),
        help="impact speeds in m/s, A:B:STEP (inclusive) or a comma list; default 2:25:0.5",
    )
    style = curves.add_mutually_exclusive_group()
    style.add_argument("--csv", action="store_true", help="print CSV (the default)")
    style.add_argument("--json", action="store_true", help="print one JSON object")
    _add_input_flags(curves)
    add_reconstruct_command(commands)
    return parser


def check_inputs(parser, inputs: dict) -> None:
    """One clear line (exit 2) for a value outside its documented bounds, or for the bonnet
    inputs given with a profile, which sets them (solve, curves and reconstruct alike)."""
    for name, value in inputs.items():
        parameter = ImpactModel.param[name]
        if isinstance(parameter, Quantity):
            low, high = parameter.bounds
            if not low <= value <= high:
                flag = "--" + name.replace("_", "-")
                parser.error(
                    f"{flag} must be from {low:g} to {high:g} {parameter.unit}, not {value:g}"
                )
    if "profile" in inputs and {"bonnet_height", "bonnet_angle"} & set(inputs):
        parser.error(
            "--bonnet-height and --bonnet-angle do not combine with --profile, which sets them"
        )


def _format_table(result) -> str:
    lines = []
    for name in ("impact_speed", *PER_SPEED, "bonnet_height", "bonnet_angle", "h"):
        value = getattr(result, name)
        shown = "—" if math.isnan(value) else f"{value:.4g}"
        lines.append(f"{name:>20} = {shown:>8} {OUTPUT_UNITS[name]:<6} {OUTPUT_DESCRIPTIONS[name]}")
    lines.append(f"{'head_contact':>20} = {result.head_contact}")
    lines.append(f"{'region':>20} = {result.region}")
    lines.extend(f"warning: {sentence}" for sentence in result.warnings)
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    """Run the command line with `argv` (default: sys.argv); returns the exit status. A
    reader that closes the output early (``| head``) ends it quietly."""
    try:
        return _run(argv)
    except BrokenPipeError:
        # Python flushes stdout again at exit: point it at /dev/null so that stays quiet
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 0


def _run(argv: list[str] | None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.command == "reconstruct":
        return run_reconstruct(args)
    inputs = {
        name: value
        for name, value in vars(args).items()
        if name in ImpactModel.param and name != "name" and value is not None
    }
    check_inputs(parser, inputs)
    model = ImpactModel(**inputs)
    if args.command == "solve":
        result = model.solve()
        if args.json:
            print(json.dumps(to_json_value(result.to_dict())))
        else:
            print(_format_table(result))
    else:
        curves = model.curves(args.speeds)
        if args.json:
            payload = {
                "inputs": model.inputs(),
                "units": OUTPUT_UNITS,
                **curves.to_dict(),
            }
            print(json.dumps(to_json_value(payload)))
        else:
            sys.stdout.write(curves_to_csv(curves, model.inputs()))
    sys.stdout.flush()  # a closed pipe shows here, inside main
    return 0
