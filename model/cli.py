"""Command line: ``python -m model solve|curves|reconstruct|sweep|sensitivity|statures
[--input-name VALUE ...]``.

Flags are the ImpactModel input names with dashes; ``--help`` lists each with its unit and
default. A bad value exits with status 2 and one line on stderr.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
from dataclasses import replace

import numpy as np
import param

from .export import curves_to_csv, sweep_to_csv, to_json_value
from .impact_model import INPUT_UNITS, ImpactModel, Quantity, check_speeds
from .numbers import plain_int, typed_float
from .profile import REGIONS, ProfileError
from .profile_io import load_profile, shipped_profiles, shown
from .reconstruct import (
    DEFAULT_TOLERANCE,
    LEVEL,
    MAX_SAMPLES,
    PEDESTRIAN_INPUTS,
    SPEED_RANGE,
    Reconstruction,
    reconstruct,
)
from .sensitivity import RELATIVE_SPAN, SENSITIVITY_OUTPUTS, sensitivity
from .solution import OUTPUT_DESCRIPTIONS, OUTPUT_UNITS, PER_SPEED
from .statures import KMH_PER_MS, PROTOCOL_SPEED, statures_table
from .sweep import SWEEPABLE, check_sweep, sweep
from .uncertainty import DEFAULT_SAMPLES, InputDistributions, Uniform

MAX_SPEEDS = 100_000


class _Parser(argparse.ArgumentParser):
    """An argument parser whose errors are one line on stderr, exit status 2."""

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {message} (see --help)\n")


def _finite_float(text: str) -> float:
    try:
        value = typed_float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{shown(text)} is not a number") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"{shown(text)} is not a finite number")
    return value


def parse_numbers(text: str, what: str = "speeds", unit: str = "m/s") -> list | np.ndarray:
    """'A:B:STEP' (A to B inclusive) or a comma list 'a,b,c' of finite numbers, at most
    MAX_SPEEDS of them; argparse.ArgumentTypeError (one line naming `what` and `unit`)
    otherwise. The bounds are the caller's to check."""
    shape = f"{shown(text)} is not A:B:STEP (with B >= A, STEP > 0) or a comma list of {what}"
    ranged = ":" in text
    try:
        values = [typed_float(part) for part in text.split(":" if ranged else ",")]
    except ValueError:
        raise argparse.ArgumentTypeError(f"{shape} in {unit}") from None
    if not all(math.isfinite(value) for value in values):
        raise argparse.ArgumentTypeError(f"{shown(text)}: {what} must be finite numbers ({unit})")
    if ranged:
        if len(values) != 3 or not values[2] > 0 or values[1] < values[0]:
            raise argparse.ArgumentTypeError(f"{shape} in {unit}")
        start, stop, step = values
        intervals = (stop - start) / step  # inf when it overflows
        if not intervals < MAX_SPEEDS:
            raise argparse.ArgumentTypeError(f"{shown(text)} gives more than {MAX_SPEEDS} {what}")
        values = start + step * np.arange(math.floor(intervals + 1e-9) + 1)
    elif len(values) > MAX_SPEEDS:
        raise argparse.ArgumentTypeError(f"{shown(text)} gives more than {MAX_SPEEDS} {what}")
    return values


def parse_speeds(text: str) -> np.ndarray:
    """'A:B:STEP' (A to B inclusive, in m/s) or a comma list '5,10,15' (`parse_numbers`),
    each within the bounds of the `impact_speed` input (`check_speeds`)."""
    values = parse_numbers(text)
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
                type=_one_of(parameter.objects, f"one of {', '.join(parameter.objects)}"),
                choices=parameter.objects,  # listed in --help; _one_of refuses first, briefly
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
    _add_sweep_command(commands)
    _add_sensitivity_command(commands)
    _add_statures_command(commands)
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


def model_inputs(args: argparse.Namespace) -> dict:
    """The model inputs given on the command line (`_add_input_flags`), by input name."""
    return {
        name: value
        for name, value in vars(args).items()
        if name in ImpactModel.param and name != "name" and value is not None
    }


# --- `python -m model reconstruct` ----------------------------------------------------------


def _range(text: str) -> tuple[float, float]:
    """'LOW:HIGH' as two finite numbers with LOW ≤ HIGH."""
    try:
        low, high = (typed_float(part) for part in text.split(":"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"{shown(text)} is not LOW:HIGH") from None
    if not (math.isfinite(low) and math.isfinite(high) and low <= high):
        raise argparse.ArgumentTypeError(f"{shown(text)} is not LOW:HIGH with LOW <= HIGH")
    return low, high


def _positive_float(text: str) -> float:
    value = _finite_float(text)
    if not value > 0:
        raise argparse.ArgumentTypeError(f"{shown(text)} must be greater than 0")
    return value


def _whole_number(low: int, high: int | None = None):
    """An argparse type: a whole number from `low` (to `high`, if given)."""

    def parse(text: str) -> int:
        try:
            value = plain_int(text.strip())
        except ValueError:
            raise argparse.ArgumentTypeError(f"{shown(text)} is not a whole number") from None
        if high is not None and not low <= value <= high:
            raise argparse.ArgumentTypeError(f"{shown(text)} must be from {low} to {high}")
        if value < low:
            raise argparse.ArgumentTypeError(f"{shown(text)} must be {low} or more")
        return value

    return parse


def add_reconstruct_command(subparsers) -> argparse.ArgumentParser:
    """Add `reconstruct` (model/reconstruct.py's method) to the subcommands."""
    parser = subparsers.add_parser(
        "reconstruct",
        help="impact speed from where the head struck the car, with its uncertainty",
        description="Impact speed consistent with a measured wrap-around distance and/or "
        "head-contact distance C_h, over sampled pedestrians (an unknown adult unless you give "
        "the pedestrian inputs, which are then taken as known) and the car's bonnet height "
        f"± 0.02 m and angle ± 1.5°; median and {LEVEL:.0%} interval.",
    )
    evidence = parser.add_argument_group("evidence")
    evidence.add_argument(
        "--wrap-distance",
        type=_finite_float,
        metavar="M",
        help="measured wrap-around distance, ground to head contact over the front [m]",
    )
    evidence.add_argument(
        "--head-contact-distance",
        type=_finite_float,
        metavar="M",
        help="measured C_h, horizontal distance from the bonnet edge to the head centre [m]",
    )
    evidence.add_argument(
        "--region",
        type=_one_of(REGIONS, f"a region, one of {', '.join(REGIONS)}"),
        choices=REGIONS,
        help="the region of the car the head struck (needs --profile)",
    )
    evidence.add_argument(
        "--tolerance",
        type=_positive_float,
        default=DEFAULT_TOLERANCE,
        metavar="M",
        help=f"measurement tolerance ± of each distance [m], default {DEFAULT_TOLERANCE:g}",
    )
    parser.add_argument(
        "--samples",
        type=_whole_number(1, MAX_SAMPLES),
        default=DEFAULT_SAMPLES,
        metavar="N",
        help=f"sampled input sets, default {DEFAULT_SAMPLES}",
    )
    parser.add_argument("--seed", type=_whole_number(0), default=0, metavar="N", help="default 0")
    parser.add_argument(
        "--speed-range",
        type=_range,
        default=SPEED_RANGE,
        metavar="LOW:HIGH",
        help="impact speeds searched, a uniform prior [m/s], "
        f"default {SPEED_RANGE[0]:g}:{SPEED_RANGE[1]:g}",
    )
    parser.add_argument(
        "--braking-range",
        type=_range,
        metavar="LOW:HIGH",
        help="braking unknown within this range [m/s²] (instead of --braking)",
    )
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    _add_input_flags(parser)
    parser.set_defaults(reconstruct_parser=parser)
    return parser


def _reconstruct_distributions(args, inputs: dict) -> InputDistributions:
    """Default distributions, the given pedestrian inputs known, braking from its range."""
    distributions = InputDistributions().fixing(n for n in inputs if n in PEDESTRIAN_INPUTS)
    if args.braking_range is not None:
        distributions = replace(distributions, braking=Uniform(*args.braking_range))
    return distributions.applying_to(inputs)


def format_reconstruction(result: Reconstruction, seed: int) -> str:
    """A readable table of a reconstruction."""
    if math.isnan(result.speed_median):
        speed = "none: no sampled input set fits the evidence"
    else:
        low, high = result.speed_low, result.speed_high
        speed = (
            f"median {result.speed_median:.1f} m/s ({result.speed_median * 3.6:.0f} km/h); "
            f"{result.level:.0%} interval {low:.1f} to {high:.1f} m/s "
            f"({low * 3.6:.0f} to {high * 3.6:.0f} km/h)"
        )
    lines = [
        f"{'evidence':>12}  {'; '.join(result.evidence)}",
        f"{'impact speed':>12}  {speed}",
        f"{'consistent':>12}  {result.consistent_fraction:.1%} of {result.samples} sampled "
        f"pedestrians and cars (seed {seed}), speeds {result.speed_range[0]:g} to "
        f"{result.speed_range[1]:g} m/s searched",
    ]
    lines.extend(f"warning: {sentence}" for sentence in result.warnings)
    return "\n".join(lines)


def run_reconstruct(args) -> int:
    """Run `python -m model reconstruct` with parsed `args`; print a table or JSON."""
    parser = args.reconstruct_parser
    if args.wrap_distance is None and args.head_contact_distance is None and args.region is None:
        parser.error("give --wrap-distance, --head-contact-distance and/or --region")
    if args.impact_speed is not None:
        parser.error("--impact-speed is what reconstruct finds: give --speed-range instead")
    if args.braking_range is not None and args.braking is not None:
        parser.error("give --braking or --braking-range, not both")
    inputs = model_inputs(args)
    check_inputs(parser, inputs)
    distributions = _reconstruct_distributions(args, inputs)
    try:
        result = reconstruct(
            args.wrap_distance,
            args.head_contact_distance,
            wrap_tolerance=args.tolerance,
            C_h_tolerance=args.tolerance,
            region=args.region,
            nominal_inputs=inputs,
            distributions=distributions,
            n=args.samples,
            seed=args.seed,
            speed_range=args.speed_range,
        )
    except ValueError as error:
        parser.error(str(error))
    if args.json:
        payload = {
            **result.to_dict(),
            "seed": args.seed,
            "inputs": inputs,
            "sampled_inputs": distributions.sampled(),
        }
        print(json.dumps(to_json_value(payload)))
    else:
        print(format_reconstruction(result, args.seed))
    sys.stdout.flush()  # a closed pipe shows here, inside main
    return 0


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
    inputs = model_inputs(args)
    check_inputs(parser, inputs)
    if args.command in _COMMANDS:
        return _COMMANDS[args.command](parser, args, inputs)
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


def _flag(name: str) -> str:
    return "--" + name.replace("_", "-")


def _one_of(names, what: str):
    """An argparse type: the text if it is one of `names`, else one line that shows the text
    cut short (argparse's `choices` would echo all of it)."""

    def check(text: str) -> str:
        if text not in names:
            raise argparse.ArgumentTypeError(f"{shown(text)} is not {what}")
        return text

    return check


def _add_sweep_command(commands) -> None:
    sweep_parser = commands.add_parser(
        "sweep", help="outputs over the values of any numeric input, the others held"
    )
    sweep_parser.add_argument(
        "--over",
        required=True,
        type=_one_of([name.replace("_", "-") for name in SWEEPABLE], "a numeric input"),
        metavar="INPUT",
        help=f"the input swept: one of {', '.join(n.replace('_', '-') for n in SWEEPABLE)}",
    )
    sweep_parser.add_argument(
        "--values",
        required=True,
        type=lambda text: parse_numbers(text, "values", "the input's unit"),
        metavar="A:B:STEP|a,b,c",
        help="its values in its unit (see the input's flag), A:B:STEP (inclusive) or a comma "
        f"list; at most {MAX_SPEEDS}",
    )
    style = sweep_parser.add_mutually_exclusive_group()
    style.add_argument("--csv", action="store_true", help="print CSV (the default)")
    style.add_argument("--json", action="store_true", help="print one JSON object")
    _add_input_flags(sweep_parser)


def _run_sweep(parser, args, inputs: dict) -> int:
    name = args.over.replace("-", "_")
    if name in inputs:
        parser.error(f"{_flag(name)} is the swept input: give its values with --values")
    held = ImpactModel(**inputs).inputs()
    try:
        values = check_sweep(name, args.values, held["profile"])
    except ValueError as error:
        parser.error(str(error))
    swept = sweep(held, name, values)
    if args.json:
        held.pop(name)
        outputs = {key: value for key, value in swept.to_dict().items() if key != "values"}
        payload = {**outputs, name: values, "inputs": held, "units": {**OUTPUT_UNITS}}
        payload["units"][name] = INPUT_UNITS[name]
        print(json.dumps(to_json_value(payload)))
    else:
        sys.stdout.write(sweep_to_csv(swept, held))
    sys.stdout.flush()
    return 0


def _add_sensitivity_command(commands) -> None:
    ranked = commands.add_parser(
        "sensitivity",
        # argparse formats help with %: the span's percent sign doubled
        help=f"inputs ranked by how much one output changes as each moves ±{RELATIVE_SPAN:.0%}%",
    )
    ranked.add_argument(
        "--output",
        required=True,
        type=_one_of(SENSITIVITY_OUTPUTS, "a numeric output"),
        metavar="OUTPUT",
        help=f"the output: one of {', '.join(SENSITIVITY_OUTPUTS)}",
    )
    ranked.add_argument("--json", action="store_true", help="print one JSON object")
    _add_input_flags(ranked)


def _run_sensitivity(parser, args, inputs: dict) -> int:
    ranked = sensitivity(ImpactModel(**inputs).inputs(), args.output)
    if args.json:
        print(json.dumps(to_json_value(ranked.to_dict())))
        return 0
    unit = OUTPUT_UNITS[args.output]
    lines = [
        f"{args.output} = {ranked.value:.4g} {unit} now; each input moved ±{RELATIVE_SPAN:.0%}:"
    ]
    lines.append(
        f"{'input':>20} {'low':>10} {'high':>10} {'at low':>10} {'at high':>10} "
        f"{'change':>10} {'elasticity':>10}"
    )
    for row in ranked.rows:
        cells = (row.output_at_low, row.output_at_high, row.change, row.elasticity)
        shown_cells = " ".join("—".rjust(10) if math.isnan(v) else f"{v:>10.4g}" for v in cells)
        lines.append(
            f"{row.input:>20} {row.low_value:>10.4g} {row.high_value:>10.4g} {shown_cells}"
            f"  ({INPUT_UNITS[row.input]}; {unit})"
        )
    print("\n".join(lines))
    return 0


def _add_statures_command(commands) -> None:
    table = commands.add_parser(
        "statures",
        help="head contact time and WAD of the test protocols' four statures at 40 km/h",
        description="The 6-year-old child, 5th percentile female, 50th and 95th percentile "
        f"male struck at {PROTOCOL_SPEED * KMH_PER_MS:g} km/h (unless --impact-speed is "
        "given) by the car of the input flags; the line of head contact time against WAD. "
        "These are the single-segment model's figures, not a human-body model's.",
    )
    table.add_argument("--json", action="store_true", help="print one JSON object")
    _add_input_flags(table)


def _run_statures(parser, args, inputs: dict) -> int:
    given = [_flag(name) for name in ("pedestrian_height", "pedestrian_mass") if name in inputs]
    if given:
        verb = "do not combine" if len(given) > 1 else "does not combine"
        parser.error(f"{' and '.join(given)} {verb} with statures, which sets them")
    speed = inputs.pop("impact_speed", PROTOCOL_SPEED)
    table = statures_table(ImpactModel(**inputs).inputs(), speed)
    if args.json:
        print(json.dumps(to_json_value(table.to_dict())))
        return 0
    lines = [
        f"impact speed {table.impact_speed:.4g} m/s ({table.impact_speed * KMH_PER_MS:.4g} km/h)",
        f"{'stature':>22} {'height':>8} {'mass':>7} {'t_hc':>8} {'WAD':>7}  region",
    ]
    for row in table.rows:
        t_hc = "—" if math.isnan(row["t_hc"]) else f"{row['t_hc'] * 1000:.1f} ms"
        wad = "—" if math.isnan(row["wrap_distance"]) else f"{row['wrap_distance']:.3f} m"
        height, mass = row["pedestrian_height"], row["pedestrian_mass"]
        lines.append(
            f"{row['stature']:>22} {height:>6.3f} m {mass:>5.1f} kg {t_hc:>8} {wad:>7}  "
            f"{row['region']}"
        )
    fit = table.fit
    if not math.isnan(fit.slope):
        lines.append(
            f"fit: t_hc = {fit.slope * 1000:.2f} ms/m × WAD + {fit.intercept * 1000:.1f} ms, "
            f"r² = {fit.r2:.3f}"
        )
    lines.extend(f"warning: {sentence}" for sentence in table.warnings)
    lines.append(f"note: {table.note}")
    print("\n".join(lines))
    return 0


_COMMANDS = {"sweep": _run_sweep, "sensitivity": _run_sensitivity, "statures": _run_statures}
"""The commands whose run function takes (parser, args, the inputs given)."""
