"""The side view's animation as an animated GIF a slide program plays, drawn on the server
with Pillow from the same frames the browser plays (dashboard/animation.py): a caption frame
naming the inputs, then the flight to head contact, held at the end."""

from __future__ import annotations

import io

import numpy as np
from PIL import Image, ImageDraw, ImageFont

from model.collision import DiveCar
from model.profile_contact import ProfileSurface
from model.trajectory import Trajectory

from .animation import (
    FRAME_SIZE,
    FRAMES,
    SEGMENT_POINTS,
    X_RANGE,
    Y_RANGE,
    body_points,
    car_outline,
    secant_reach,
    slowness,
)
from .playback import PLAY_SECONDS
from .style import CAR_FILL, CURRENT, OKABE_ITO

SCALE = 2
"""Pixels of the file per pixel of the page's side-view frame."""
FRAME_STEP = 3
"""Every FRAME_STEP-th frame of the flight is a frame of the file."""
FRAME_MS = round(PLAY_SECONDS * 1000 * FRAME_STEP / (FRAMES - 1))
"""Display time of a flight frame [ms], 50 ms: the file plays the flight over PLAY_SECONDS,
as the page does (GIF delays are whole hundredths of a second; players slow delays under
20 ms down)."""
CAPTION_MS, HOLD_MS = 2500, 1500
"""Display time of the caption frame and of the last (head contact) frame [ms]."""


def file_frames(path: Trajectory) -> list[int]:
    """The flight frames the file shows: every FRAME_STEP-th, and the last (head contact)."""
    last = path.time.size - 1
    return sorted({*range(0, last + 1, FRAME_STEP), last})


class Canvas:
    """Metres of the side view's frame to pixels of the file's image."""

    def __init__(self):
        self.width, self.height = FRAME_SIZE[0] * SCALE, FRAME_SIZE[1] * SCALE
        self.per_metre = self.width / (X_RANGE[1] - X_RANGE[0])

    def xy(self, x, y) -> list[tuple[float, float]]:
        x, y = np.atleast_1d(x), np.atleast_1d(y)
        px = (x - X_RANGE[0]) * self.per_metre
        py = self.height - (y - Y_RANGE[0]) * self.per_metre
        return list(zip(px.tolist(), py.tolist(), strict=True))


def animation_gif(
    path: Trajectory, dive_car: DiveCar, surface: ProfileSurface | None, caption: str
) -> bytes:
    """The flight of `path` as an animated GIF [bytes] at SCALE times the page's side view:
    a first frame with `caption` (the inputs), then the file_frames, looping."""
    canvas = Canvas()
    collision = path.collision
    frames, poses = body_points(path, collision.bonnet_height)
    scene = car_outline(collision, dive_car, surface, secant_reach(path.result))
    font = text_font(15 * SCALE)
    background = Image.new("RGB", (canvas.width, canvas.height), "white")
    draw = ImageDraw.Draw(background)
    draw.line(canvas.xy([X_RANGE[0], X_RANGE[1]], [0.0, 0.0]), fill="#555555", width=2 * SCALE)
    car = scene["car"]
    draw.polygon(canvas.xy(car["x"], car["y"]), fill=CAR_FILL, outline="#4D4D4D", width=SCALE)
    wheels = scene["wheels"]
    for (x, y), radius in zip(
        canvas.xy(wheels["x"], wheels["y"]),
        np.multiply(wheels["radius"], canvas.per_metre),
        strict=True,
    ):
        draw.ellipse([x - radius, y - radius, x + radius, y + radius], fill="#4D4D4D")
    images = [caption_frame(background, caption, font)]
    head_radius = path.pedestrian.head_radius * canvas.per_metre
    for i in file_frames(path):
        image = background.copy()
        draw = ImageDraw.Draw(image)
        trace = canvas.xy(frames["head_x"][: i + 1], frames["head_y"][: i + 1])
        if len(trace) > 1:
            draw.line(trace, fill=OKABE_ITO["purple"], width=3 * SCALE)
        points = canvas.xy(
            poses["x"][i * SEGMENT_POINTS : (i + 1) * SEGMENT_POINTS],
            poses["y"][i * SEGMENT_POINTS : (i + 1) * SEGMENT_POINTS],
        )
        for start in range(0, SEGMENT_POINTS, 2):
            draw.line(points[start : start + 2], fill=CURRENT, width=5 * SCALE)
        (hx, hy), (cx, cy) = (
            canvas.xy(frames["head_x"][i], frames["head_y"][i])[0],
            canvas.xy(frames["cg_x"][i], frames["cg_y"][i])[0],
        )
        draw.ellipse(
            [hx - head_radius, hy - head_radius, hx + head_radius, hy + head_radius],
            fill="white",
            outline=CURRENT,
            width=4 * SCALE,
        )
        draw.ellipse([cx - 5 * SCALE, cy - 5 * SCALE, cx + 5 * SCALE, cy + 5 * SCALE], fill="black")
        draw.text((10 * SCALE, 8 * SCALE), frames["time_text"][i], fill="black", font=font)
        images.append(image)
    durations = [CAPTION_MS] + [FRAME_MS] * (len(images) - 2) + [HOLD_MS]
    out = io.BytesIO()
    images[0].save(
        out, format="GIF", save_all=True, append_images=images[1:], duration=durations, loop=0
    )
    return out.getvalue()


def text_font(size: int):
    """DejaVu Sans, the page's first font, which has '×' and '²'; else Pillow's own."""
    try:
        return ImageFont.truetype("DejaVuSans.ttf", size)
    except OSError:
        return ImageFont.load_default(size=size)


def caption_frame(background: Image.Image, caption: str, font) -> Image.Image:
    """The first frame: the car faded, the caption's lines over it."""
    image = Image.blend(background, Image.new("RGB", background.size, "white"), 0.7)
    draw = ImageDraw.Draw(image)
    draw.multiline_text(
        (20 * SCALE, 20 * SCALE), caption, fill="black", font=font, spacing=8 * SCALE
    )
    return image


def animation_caption(inputs: str, speed_text: str, path: Trajectory) -> str:
    """The caption frame's text: what the file shows and for which inputs."""
    return (
        "pedimpact: the pedestrian's flight to head contact\n"
        f"impact speed {speed_text}; {inputs}\n"
        f"seen from beside the car, {slowness(path):.0f}× slower than real time"
    )
