"""Side view in the car's frame and the stick-figure animation, played in the browser.

The server computes every frame (body segments, head, c.g., clock) when an input changes
and sends them as compact binary arrays (`frames`, `poses`). The browser's player
(dashboard/playback.py) copies frame i into the display sources in place and emits their
change signal: nothing is sent back to the server while the animation plays, or when it is
paused or scrubbed.
"""

from __future__ import annotations

import numpy as np
from bokeh.models import (
    Circle,
    ColumnDataSource,
    CustomJS,
    DataRange1d,
    HSpan,
    Line,
    MultiLine,
    Patch,
    Scatter,
)
from bokeh.plotting import figure

from model.collision import Collision, DiveCar
from model.penetration import (
    TOUCH,
    body_part,
    body_penetration,
    body_point,
    flight_rows,
    pose_depth,
)
from model.profile_contact import ProfileSurface
from model.trajectory import Trajectory

from .car_drawing import profile_car, secant_car
from .layers import Layers
from .page import PHONE_WIDTH, off_phone, on_phone
from .playback import PLAY_SECONDS, Player
from .sources import replace_data
from .style import (
    CAR_FILL,
    CURRENT,
    INSIDE_CAR,
    MARKER,
    OKABE_ITO,
    REGION_COLOURS,
    add_legend,
    label_glyph,
    row_legend,
    show_drawn_items,
    style_figure,
)

X_TITLE = "distance behind the bonnet edge, car frame (m)"
"""The side view's x-axis title (on a phone on two lines, broken after its comma)."""
HIDDEN_CSS = ":host { display: none !important; }"
"""A legend left out of the page (and so of its figure's layout: BokehJS sizes the band
beside the frame by the legend's element)."""
SIDE_CONTAINER = "side"
"""The CSS container name of the side view's box (dashboard/board.py, COLLISION_CSS)."""
KEY_BESIDE_WIDTH = 560
"""The narrowest side view [CSS px] whose key stands at the frame's right: in a narrower one
(a browser zoomed to 150 % at 1366 × 768, a phone) the key's column left the frame too
narrow for the car at its equal x and y scale, and the key goes under the frame."""
NARROW_SIDE = f"@container {SIDE_CONTAINER} (max-width: {KEY_BESIDE_WIDTH - 1}px)"
WIDE_SIDE = f"@container {SIDE_CONTAINER} (min-width: {KEY_BESIDE_WIDTH}px)"
BESIDE_KEY_CSS = on_phone(HIDDEN_CSS) + f"{NARROW_SIDE} {{ {HIDDEN_CSS} }}"
"""The key at the frame's right, left out on a phone and in a narrow side view."""
UNDER_KEY_CSS = f"{WIDE_SIDE} {{ {off_phone(HIDDEN_CSS)} }}"
"""The key under the frame, left out but on a phone or in a narrow side view."""


FRAMES = 121
"""Frames per flight; played over PLAY_SECONDS whatever the flight time (slow motion)."""
X_RANGE, Y_RANGE = (-1.3, 3.7), (-0.5, 2.45)
"""Metres the side view shows at least; Bokeh widens one of them to the frame's aspect
(match_aspect), so that both axes keep the same scale and a circle stays round. Below the
ground, a strip for the contact label."""
LABEL_X = X_RANGE[0] + 0.08
"""Where the contact label's left end sits [m]: in the strip below the ground, where no body
part, wheel or curve is ever drawn, LABEL_GAP under the ground."""
LABEL_GAP = 3
"""Pixels between the ground and the top of the contact label."""
STRIP_SIZES = 1.6
"""Height of the strip below the ground, in contact label font sizes: LABEL_GAP, the label's
line (1.2 sizes) and a gap to the frame's edge, whatever the frame's scale (STRIP_JS)."""
STRIP_JS = f"""
// The lowest point the side view's y range must hold so that the strip below the ground is
// STRIP_SIZES label sizes tall at the scale the frame gives (match_aspect: the span that
// fits the frame sets the scale, the other is widened about its middle), with the corners
// (X_RANGE, Y_RANGE, the scene) held as well
const width = fig.inner_width, height = fig.inner_height  // the frame's, set at each layout
if (width == null || height == null) return
const size = label.text_font_size
const strip = {STRIP_SIZES} * parseFloat(typeof size === 'string' ? size : size.value)
const xs = corners.data.x, ys = corners.data.y
const across = Math.max(...xs) - Math.min(...xs), top = Math.max(...ys)
let low = Math.min(...ys)
if (width > 0 && height > 2 * strip) {{  // else a frame too short for a scene (text at 150 %)
  const by_height = -strip * top / (height - strip)  // the y span sets the scale
  const by_width = across * (height - 2 * strip) / width - top  // the x span sets it
  low = Math.min(low, (top - by_height) * width / height >= across ? by_height : by_width)
}}
if (bottom.data.y[0] !== low) bottom.data = {{x: [0], y: [low]}}
"""
"""Sets the `bottom` source's one point (which the side view's ranges fit, with the corners)
as the figure's frame, its corners or the label's size change."""
SCENE_MARGIN = 0.15
"""Metres the side view keeps clear beyond the car and the flight when they reach past
X_RANGE or Y_RANGE (scene_extent)."""
FRAME_SIZE = (520, 291)
"""The frame's smallest size [px], at which X_RANGE and Y_RANGE fit it exactly."""
BORDERS = {"left": 70, "right": 10, "top": 8, "bottom": 50}
"""Fixed borders around the frame (axes and labels)."""
PHONE_TITLE_JS = f"""
const ctx = document.createElement('canvas').getContext('2d')
const size = axis.axis_label_text_font_size
ctx.font = `${{typeof size === 'string' ? size : size.value}} ${{axis.axis_label_text_font}}`
const room = cb_obj.outer_width - {BORDERS["left"] + BORDERS["right"]}
const narrow = window.matchMedia('(max-width: {PHONE_WIDTH}px)').matches
  || ctx.measureText(title).width > room
const shown = narrow ? title.replace(', ', ',\\n') : title
if (axis.axis_label !== shown) axis.axis_label = shown
"""
"""The side view's x-axis title on one line, or on two in a window at most PHONE_WIDTH wide
(a phone), where one line was cut at 390 px, and where one line is wider than the frame
(presenting mode at 150 % zoom); set again when the figure's width changes."""

# Stick figure, fractions of stature measured from the ground when standing.
_HIP, _SHOULDER, _HAND, _NECK = 0.53, 0.81, 0.46, 0.86
_LIMB_SPREAD = 0.045

PIN_NUMBER_GAP = 14
"""Pixels between the numbers over the pinned heads, which often meet at one place."""

SEGMENT_POINTS = 10
"""Body segment end points per pose: legs, torso and arms, 5 segments of 2 points."""


def body_points(path: Trajectory, bonnet_height: float) -> tuple[dict, dict]:
    """Every pose of the trajectory in display coordinates (x rearward from the bonnet edge,
    y above the ground) [m], as compact columns: (frames, poses). `frames` has one row per
    frame (head, c.g., clock text); `poses` the SEGMENT_POINTS body points of each frame in
    turn, flattened, so that both travel as binary arrays."""
    ped = path.pedestrian
    stature, cg = ped.stature, ped.cg_height
    axis = np.stack([np.sin(path.theta), np.cos(path.theta)], axis=-1)[:, None, :]
    normal = np.stack([np.cos(path.theta), -np.sin(path.theta)], axis=-1)[:, None, :]
    origin = np.stack([path.cg_x, path.cg_y + bonnet_height], axis=-1)[:, None, :]
    spread = _LIMB_SPREAD * stature
    # (distance along the body from the c.g., offset across it) for each segment's two ends
    hip, shoulder = _HIP * stature - cg, _SHOULDER * stature - cg
    neck, feet, hand = _NECK * stature - cg, -cg, _HAND * stature - cg
    ends = [
        (hip, 0.0), (feet, spread),
        (hip, 0.0), (feet, -spread),
        (hip, 0.0), (neck, 0.0),
        (shoulder, 0.0), (hand, spread),
        (shoulder, 0.0), (hand, -spread),
    ]  # fmt: skip
    along = np.array([a for a, _ in ends])[None, :, None]
    across = np.array([b for _, b in ends])[None, :, None]
    points = origin + along * axis + across * normal  # (frames, SEGMENT_POINTS, 2)
    total = path.time[-1]
    frames = {
        "time_text": [clock_text(t, total, path) for t in path.time],
        "head_x": path.head_x,
        "head_y": path.head_y + bonnet_height,
        "cg_x": path.cg_x,
        "cg_y": path.cg_y + bonnet_height,
        "slowness": np.full(path.time.size, slowness(path)),
    }
    poses = {"x": points[..., 0].ravel(), "y": points[..., 1].ravel()}
    return frames, poses


def scene_extent(poses: dict, frames: dict, head_radius: float, outline: dict) -> dict:
    """The `corners` the side view's ranges fit [m]: X_RANGE and Y_RANGE widened, with
    SCENE_MARGIN, to the whole car (`outline`: car_outline's columns) and the body and head
    over the whole flight (body_points' `poses` and `frames`), so that no window's aspect
    cuts either off."""
    wheels = outline["wheels"]
    low_x = np.concatenate([poses["x"], np.asarray(frames["head_x"]) - head_radius])
    high_x = np.concatenate(
        [
            poses["x"],
            np.asarray(frames["head_x"]) + head_radius,
            outline["car"]["x"],
            np.add(wheels["x"], wheels["radius"]),
        ]
    )
    high_y = np.concatenate([poses["y"], np.asarray(frames["head_y"]) + head_radius])
    return {
        "x": [
            min(X_RANGE[0], float(np.min(low_x)) - SCENE_MARGIN),
            max(X_RANGE[1], float(np.max(high_x)) + SCENE_MARGIN),
        ],
        "y": [Y_RANGE[0], max(Y_RANGE[1], float(np.max(high_y)) + SCENE_MARGIN)],
    }


def frame_data(frames: dict, poses: dict, i: int) -> dict[str, dict]:
    """What frame i shows, per display source: the Python twin of dashboard/playback.js's
    show(i)."""
    k = SEGMENT_POINTS

    def segments(values):
        return values[i * k : (i + 1) * k].reshape(-1, 2).tolist()

    return {
        "body": {
            "xs": segments(poses["x"]),
            "ys": segments(poses["y"]),
            "colour": [frames["body_colour"][i]] * (k // 2),
        },
        "head": {"x": [frames["head_x"][i]], "y": [frames["head_y"][i]]},
        "cg": {"x": [frames["cg_x"][i]], "y": [frames["cg_y"][i]]},
        "trace": {"x": frames["head_x"][: i + 1], "y": frames["head_y"][: i + 1]},
        "clock": {"text": [frames["time_text"][i]]},
    }


def slowness(path: Trajectory) -> float:
    """How many times slower than the real flight a playback over PLAY_SECONDS is [1]."""
    total = path.time[-1]
    return PLAY_SECONDS / total if total > 0 else 1.0


def clock_text(time: float, total: float, path: Trajectory) -> str:
    if path.time.size == 1:
        return "standing: outside the model"
    slow = slowness(path)
    suffix = "" if path.result.head_contact else "\nno head contact"  # clear of the legend
    return f"t = {time * 1e3:.0f} of {total * 1e3:.0f} ms, {slow:.0f}× slower{suffix}"


def car_outline(
    c: Collision, dive_car: DiveCar, surface: ProfileSurface | None, contact_x: float
) -> dict:
    """The car in display coordinates [m] (dashboard/car_drawing.py): a schematic car whose
    bonnet top is the secant line back to `contact_x` [m] at least, its wheels placed by
    `dive_car`; or the dived profile with its own wheels. The `car`, `wheels` and `car_note`
    columns."""
    if surface is not None:
        return profile_car(profile_points(c, surface), surface.profile.wheels).sources()
    return secant_car(
        c.bonnet_height, c.tan_alpha, contact_x, dive_car.wheelbase, dive_car.overhang
    ).sources()


def profile_points(c: Collision, surface: ProfileSurface) -> np.ndarray:
    """The profile after the dive in display coordinates (x from P0, y above ground) [m]."""
    return surface.profile.placed(surface.pitch(c)) + np.array([0.0, c.bonnet_height])


def region_lines(points: np.ndarray, segments, struck: str) -> dict:
    """One line per run of segments of the same region, the struck one thick, each named in
    the key (not by a label on the car, where the body lay over it at head contact): the
    columns of the `regions` source."""
    runs, start = [], 0
    for k in range(1, len(segments) + 1):
        if k == len(segments) or segments[k] != segments[start]:
            runs.append((segments[start], start, k))
            start = k
    lines = {"xs": [], "ys": [], "colour": [], "width": [], "label": []}
    for name, first, stop in runs:
        part = points[first : stop + 1]
        lines["xs"].append(part[:, 0].tolist())
        lines["ys"].append(part[:, 1].tolist())
        lines["colour"].append(REGION_COLOURS[name])
        lines["width"].append(9 if name == struck else 4)
        # the struck region said in words, not only by a thicker line
        lines["label"].append(f"{name} (struck)" if name == struck else name)
    return {"regions": lines}


class SideView:
    """The animated side view and its player (dashboard/playback.py, all browser-side)."""

    def __init__(self):
        self.frames = ColumnDataSource(data={}, name="frames")
        self.poses = ColumnDataSource(data={"x": [], "y": []}, name="poses")
        self.body = ColumnDataSource(data={"xs": [], "ys": [], "colour": []}, name="body")
        self.deepest = ColumnDataSource(data={"x": [], "y": [], "text": []}, name="deepest")
        self.head = ColumnDataSource(data={"x": [], "y": [], "radius": []}, name="head")
        self.cg = ColumnDataSource(data={"x": [], "y": []}, name="cg")
        self.trace = ColumnDataSource(data={"x": [], "y": []}, name="trace")
        self.clock = ColumnDataSource(data={"text": []}, name="clock")
        self.car = ColumnDataSource(data={"x": [], "y": []}, name="car")
        self.wheels = ColumnDataSource(data={"x": [], "y": [], "radius": []}, name="wheels")
        self.car_note = ColumnDataSource(data={"x": [], "y": [], "text": []}, name="car-note")
        self.secant = ColumnDataSource(data={"x": [], "y": []}, name="secant")
        self.wrap = ColumnDataSource(data={"x": [], "y": []}, name="wrap")
        self.contact = ColumnDataSource(
            data={name: [] for name in NO_CONTACT_SCENE["contact"]}, name="contact"
        )
        self.regions = ColumnDataSource(
            data={"xs": [], "ys": [], "colour": [], "width": [], "label": []},
            name="car-regions",
        )
        self.pinned_bodies = ColumnDataSource(
            data={"xs": [], "ys": [], "colour": []}, name="pinned-bodies"
        )
        self.pinned_heads = ColumnDataSource(
            data={"x": [], "y": [], "radius": [], "colour": [], "text": [], "offset": []},
            name="pinned-heads",
        )
        self.figure = self._figure()
        self.player = Player(
            self.frames,
            self.poses,
            {name: getattr(self, name) for name in ("body", "head", "cg", "trace", "clock")},
            FRAMES - 1,
        )

    def _figure(self):
        width = FRAME_SIZE[0] + BORDERS["left"] + BORDERS["right"]
        height = FRAME_SIZE[1] + BORDERS["top"] + BORDERS["bottom"]
        fig = figure(
            width=width,
            height=height,
            min_width=None,
            min_height=None,  # the page's look sets it (dashboard/style.py, side_height)
            sizing_mode="stretch_both",
            x_range=DataRange1d(range_padding=0),
            y_range=DataRange1d(range_padding=0),
            match_aspect=True,
            toolbar_location=None,
            tools="",
            output_backend="canvas",
            name="animation",
            **{f"min_border_{side}": size for side, size in BORDERS.items()},
        )
        layers = self.layers = Layers(fig)
        # the ranges fit these two unseen corners, widened to the frame's aspect
        self.corners = ColumnDataSource({"x": list(X_RANGE), "y": list(Y_RANGE)}, name="corners")
        box = layers.glyph(
            "corners",
            self.corners,
            lambda: Scatter(x="x", y="y", size=0, fill_alpha=0, line_alpha=0),
        )
        # and the bottom that leaves the contact label its strip below the ground (STRIP_JS)
        self.bottom = ColumnDataSource({"x": [0.0], "y": [Y_RANGE[0]]}, name="strip-bottom")
        self.bottom.syncable = False  # set in the browser, for its frame; the server never reads it
        low = layers.glyph(
            "strip bottom",
            self.bottom,
            lambda: Scatter(x="x", y="y", size=0, fill_alpha=0, line_alpha=0),
        )
        fig.x_range.renderers = fig.y_range.renderers = [box, low]
        style_figure(fig)
        fig.xaxis.axis_label = X_TITLE
        fig.yaxis.axis_label = "height (m)"
        ground = ColumnDataSource({"y": [0.0]})
        layers.glyph("ground", ground, lambda: HSpan(y="y", line_color="#555555", line_width=2))
        layers.glyph(
            "car",
            self.car,
            lambda: Patch(x="x", y="y", fill_color=CAR_FILL, line_color="#4D4D4D", line_width=2),
        )
        layers.glyph(
            "wheels",
            self.wheels,
            lambda: Circle(x="x", y="y", radius="radius", fill_color="#4D4D4D", line_alpha=0),
        )
        # a wheel drawn smaller or left out: marked at its axle, its note in the legend
        layers.glyph(
            "car note",
            self.car_note,
            lambda: Scatter(x="x", y="y", marker="triangle", size=13, fill_color="#4D4D4D",
                            line_color="white"),
            later=True,
        )  # fmt: skip
        layers.glyph(
            "regions",
            self.regions,
            lambda: MultiLine(xs="xs", ys="ys", line_color="colour", line_width="width"),
            later=True,
        )
        layers.glyph(
            "secant",
            self.secant,
            lambda: Line(
                x="x", y="y", line_dash="dashed", line_color=OKABE_ITO["black"], line_width=2
            ),
        )
        layers.glyph(
            "wrap",
            self.wrap,
            lambda: Line(
                x="x", y="y", line_color=OKABE_ITO["orange"], line_width=6, line_alpha=0.8
            ),
        )
        # pinned states at head contact, faded, under the current figure
        layers.glyph(
            "pinned bodies",
            self.pinned_bodies,
            lambda: MultiLine(xs="xs", ys="ys", line_color="colour", line_width=4, line_alpha=0.45),
            later=True,
        )
        layers.glyph(
            "pinned heads",
            self.pinned_heads,
            lambda: Circle(
                x="x", y="y", radius="radius", fill_alpha=0, line_color="colour", line_width=3,
                line_alpha=0.55,
            ),
            later=True,
        )  # fmt: skip
        layers.glyph(
            "pin numbers",
            self.pinned_heads,
            lambda: label_glyph(
                text_color="colour", text_font_size="15px", text_font_style="bold",
                text_align="center", text_baseline="bottom", y_offset=-16, x_offset="offset",
            ),
            later=True,
        )  # fmt: skip
        layers.glyph(
            "trace",
            self.trace,
            lambda: Line(x="x", y="y", line_color=OKABE_ITO["purple"], line_width=2.5),
        )
        layers.glyph(
            "body",
            self.body,
            lambda: MultiLine(xs="xs", ys="ys", line_color="colour", line_width=5),
        )
        layers.glyph(
            "deepest",
            self.deepest,
            lambda: Scatter(
                x="x", y="y", marker="circle_x", size=16, line_width=2.5,
                line_color=INSIDE_CAR, fill_color="white",
            ),
            later=True,
        )  # fmt: skip
        layers.glyph(
            "head",
            self.head,
            lambda: Circle(
                x="x", y="y", radius="radius", fill_color="white", line_color=CURRENT, line_width=4
            ),
        )
        black = OKABE_ITO["black"]
        layers.glyph(
            "cg",
            self.cg,
            lambda: Scatter(x="x", y="y", size=10, fill_color=black, line_color=black),
        )
        layers.glyph(
            "contact",
            self.contact,
            lambda: Scatter(
                x="x", y="y", marker="x", size=18, line_width=4, line_color=MARKER,
                fill_color=MARKER,
            ),
        )  # fmt: skip
        contact = layers.glyph(
            "contact label",
            self.contact,
            lambda: label_glyph(
                x=LABEL_X, y=0, y_offset=LABEL_GAP, text_baseline="top", text_color=MARKER
            ),
        )
        layers.glyph(
            "clock",
            self.clock,
            lambda: label_glyph(x=X_RANGE[0] + 0.08, y=Y_RANGE[1] - 0.08, text_baseline="top"),
        )
        entries = [
            ("bonnet secant line", "secant"),
            ("wrap-around distance", "wrap"),
            ("head centre path", "trace"),
            ({"field": "text"}, "car note"),
            ({"field": "label"}, "regions"),
            ({"field": "text"}, "deepest"),  # the marker's words in the key, over nothing
        ]
        # beside the frame, never over the clock or the figure: at its right, and on a phone
        # or in a narrow side view, where that column would squeeze the frame, under it,
        # wrapped to its width. Both are
        # in the figure from the start and one is left out of the page by CSS (HIDDEN_CSS):
        # a legend moved from the browser had no view in BokehJS
        self.legend = layers.key(add_legend(fig, [], "right"), entries)
        self.legend.stylesheets = [BESIDE_KEY_CSS]
        self.phone_legend = layers.key(row_legend(fig, [], "below"), entries)
        self.phone_legend.stylesheets = [*self.phone_legend.stylesheets, UNDER_KEY_CSS]
        title = CustomJS(args={"axis": fig.xaxis[0], "title": X_TITLE}, code=PHONE_TITLE_JS)
        fig.js_on_change("outer_width", title)
        args = {"fig": fig, "corners": self.corners, "bottom": self.bottom}
        strip = CustomJS(args=args | {"label": contact.glyph}, code=STRIP_JS)
        fig.js_on_change("inner_width", strip)
        fig.js_on_change("inner_height", strip)
        self.corners.js_on_change("data", strip)
        contact.glyph.js_on_change("text_font_size", strip)
        return fig

    def show(
        self, path: Trajectory, dive_car: DiveCar, surface: ProfileSurface | None = None
    ) -> None:
        """New frames and scene for a new setting (on the car profile of `surface`, if
        any); shows the last frame (head contact)."""
        collision = path.collision
        d_b, tan_a = collision.bonnet_height, collision.tan_alpha
        frames, poses = body_points(path, d_b)
        frames["body_colour"], deepest = inside_car(path, surface)
        last = path.time.size - 1
        shown = frame_data(frames, poses, last)
        shown["head"] |= {"radius": [path.pedestrian.head_radius]}
        result = path.result
        scene = (
            secant_scene(result, d_b, tan_a)
            if surface is None
            else profile_scene(result, collision, surface)
        )
        outline = car_outline(collision, dive_car, surface, secant_reach(result))
        everything = {
            "frames": frames,
            "poses": poses,
            "deepest": deepest,
            **shown,
            **outline,
            **scene,
            "corners": scene_extent(poses, frames, path.pedestrian.head_radius, outline),
        }
        for name, data in everything.items():
            replace_data(getattr(self, name), data)
        self.player.at_last(last)
        self.layers.make_filled()
        self._contact_pose = {
            "body": shown["body"],
            "head": {name: shown["head"][name][0] for name in ("x", "y", "radius")},
        }
        show_drawn_items(self.legend)
        show_drawn_items(self.phone_legend)

    def contact_pose(self) -> dict:
        """The figure shown at head contact (the last frame): body segments and head."""
        return self._contact_pose

    def show_pins(self, pins) -> None:
        """Draw each pin's pose at head contact (`pose`, from contact_pose) faded in its
        `colour`, its `number` over the head."""
        bodies = {"xs": [], "ys": [], "colour": []}
        heads = {"x": [], "y": [], "radius": [], "colour": [], "text": [], "offset": []}
        for k, pin in enumerate(pins):
            body, head = pin.pose["body"], pin.pose["head"]
            bodies["xs"] += body["xs"]
            bodies["ys"] += body["ys"]
            bodies["colour"] += [pin.colour] * len(body["xs"])
            for name in ("x", "y", "radius"):
                heads[name].append(head[name])
            heads["colour"].append(pin.colour)
            heads["text"].append(str(pin.number))
            heads["offset"].append(PIN_NUMBER_GAP * (k - (len(pins) - 1) / 2))  # side by side
        replace_data(self.pinned_bodies, bodies)
        replace_data(self.pinned_heads, heads)
        self.layers.make_filled()


def inside_car(path: Trajectory, surface: ProfileSurface | None) -> tuple[list[str], dict]:
    """The body's colour in each frame (INSIDE_CAR where it is inside the car) and the
    deepest point it reaches inside the car before the head contact, in display coordinates,
    with the words of its entry in the side view's key: the part of the body and the depth
    (none when it stays outside)."""
    result, c = path.result, path.collision
    none = {"x": [], "y": [], "text": []}
    if not result.head_contact:
        return [CURRENT] * path.time.size, none
    depth = pose_depth(c, result.impact_speed, path.theta, surface)
    colours = np.where(depth > TOUCH, INSIDE_CAR, CURRENT).tolist()
    if not result.body_penetration > 0:  # the result's own search: no deepest point
        return colours, none
    speed = np.array([result.impact_speed])
    deepest = body_penetration(c, speed, np.array([result.theta]), surface)
    if not deepest.depth[0] > 0:
        return colours, none
    rows = flight_rows(c, speed)
    theta = result.omega * deepest.time
    x, y = body_point(rows, theta, deepest.height + rows["feet"])
    part = body_part(deepest.height[0], c.stature)
    label = f"deepest: {part} {deepest.depth[0]:.2f} m inside the car"
    return colours, {"x": x.tolist(), "y": (y + c.bonnet_height).tolist(), "text": [label]}


NO_CONTACT_SCENE = {
    "wrap": {"x": [], "y": []},
    "contact": {"x": [], "y": [], "text": []},
}


def contact_label(x: float, y: float, text: str) -> dict:
    """The `contact` source: the contact point [m], marked where it is, and its label, drawn
    in the strip below the ground (LABEL_X, STRIP_JS)."""
    return {"x": [x], "y": [y], "text": [text]}


def secant_reach(result) -> float:
    """How far back the secant line is the car's bonnet at least: to the head contact [m]."""
    return float(result.C_h) if result.head_contact else 0.0


def secant_scene(result, d_b: float, tan_a: float) -> dict[str, dict]:
    """Secant line, wrap-around path and contact label on the paper's straight bonnet."""
    reach = max(1.3, result.C_h + 0.3) if result.head_contact else 1.3
    scene = {
        "secant": {"x": [0.0, reach], "y": [d_b, d_b + reach * tan_a]},
        "regions": {"xs": [], "ys": [], "colour": [], "width": [], "label": []},
    }
    if not result.head_contact:
        return scene | NO_CONTACT_SCENE
    contact_y = d_b + result.C_h * tan_a
    label = f"contact: C_h {result.C_h:.2f} m, WAD {result.wrap_distance:.2f} m"
    return scene | {
        "wrap": {"x": [0.0, 0.0, result.C_h], "y": [0.0, d_b, contact_y]},
        "contact": contact_label(result.C_h, contact_y, label),
    }


def profile_scene(result, c: Collision, surface: ProfileSurface) -> dict[str, dict]:
    """Coloured regions, wrap-around path along the surface, the secant to the contact
    point and the contact label on a car profile."""
    points = profile_points(c, surface)
    scene = region_lines(points, surface.profile.segments, result.region)
    if not result.head_contact:
        end = points[surface.profile.p0_index + 1]
        secant = {"x": [0.0, float(end[0])], "y": [c.bonnet_height, float(end[1])]}
        return scene | NO_CONTACT_SCENE | {"secant": secant}
    segment, point = surface.contact_point(c, result.theta, result.impact_speed)
    x, y = float(point[0]), float(point[1] + c.bonnet_height)
    path = np.vstack([[points[0, 0], 0.0], points[: segment + 1], [x, y]])
    label = f"{result.region}: C_h {result.C_h:.2f} m, WAD {result.wrap_distance:.2f} m"
    return scene | {
        "secant": {"x": [0.0, x], "y": [c.bonnet_height, y]},
        "wrap": {"x": path[:, 0].tolist(), "y": path[:, 1].tolist()},
        "contact": contact_label(x, y, label),
    }
