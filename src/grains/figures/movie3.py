"""Movie 3 (the paper's supplementary movies): one pulse in a cut through the middle of the cell.

Each frame draws the grains of the slab |x| < w around the focal plane (:mod:`grains.pulses.movie`) as
discs of their radius in the (y, z) plane, true to scale, coloured by their displacement since the
packing was at rest or by their speed, on one colour scale for the whole movie; the time since
switch-on and whether the force is on stand in the top-left corner, the focal spot (one sigma_y by
sigma_z, centred at the focus height z0 above the bottom wall) is dashed. Encoded as H.264 (yuv420p)
MP4 by the ffmpeg that imageio-ffmpeg bundles; the still is the frame at switch-off (the last one with
the force on), where the grains above the focus have moved farthest under the force. Both are written to a temporary name
and renamed; the same slab gives the same bytes (the encoder's flags are bit-exact, no dates).
"""

from __future__ import annotations

import contextlib
import logging
import os
import time
from pathlib import Path

import numpy as np
from matplotlib.collections import EllipseCollection
from matplotlib.colors import Normalize
from matplotlib.patches import Ellipse

from grains import units
from grains.figures import style

LOG = logging.getLogger("grains")
COLOURS = {"displacement": ("distance from rest", units.LENGTH, "viridis"),
           "speed": ("speed $|v|$", units.VELOCITY, "magma")}
SCALE_QUANTILE = 99.0   # top of the colour scale: this percentile of the quantity over every grain-frame
WIDTH_PX, DPI = 640, 200   # frame width [pixels]; both sides are multiples of 16 (H.264 macroblocks)
BLOCK = 16
CRF_QUALITY = 8         # imageio-ffmpeg's quality (1-10): libx264 -crf 10, the discs' edges stay sharp


@contextlib.contextmanager
def _atomic(path):
    """A temporary name beside ``path`` (same suffix, so ffmpeg picks the format) renamed to ``path``
    once the block succeeds, removed otherwise."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.stem}.tmp-{os.getpid()}{path.suffix}")
    try:
        yield tmp
        os.replace(tmp, path)
    finally:
        with contextlib.suppress(FileNotFoundError):
            tmp.unlink()


def pile_top(slab) -> float:
    """Highest top of a grain of the slab over the movie [d], at most the box height."""
    return float(min(np.nanmax(slab.z.values + slab.radius.values), float(slab.L_z)))


def colour_scale(slab, colour: str) -> Normalize:
    """One scale for every frame: 0 to the SCALE_QUANTILE-th percentile over the grain-frames."""
    values = slab[colour].values
    top = float(np.nanpercentile(values, SCALE_QUANTILE)) if np.isfinite(values).any() else 0.0
    return Normalize(0.0, top if top > 0 else 1.0e-3)


def _frame_size(slab) -> tuple[int, int]:
    """(width, height) in pixels, multiples of BLOCK: the slab's (y, z) extent to scale plus the colour bar."""
    aspect = (pile_top(slab) + 0.5) / float(slab.L_y)
    height = WIDTH_PX * (0.92 * aspect + 0.30)
    return WIDTH_PX, int(BLOCK * round(height / BLOCK))


class Frames:
    """The figure of the movie and one method that draws frame i of the slab into it."""

    def __init__(self, slab, colour: str):
        if colour not in COLOURS:
            raise ValueError(f"colour = {colour!r}: must be one of {sorted(COLOURS)}")
        self.slab, self.colour = slab, colour
        name, unit, cmap = COLOURS[colour]
        self.size = _frame_size(slab)
        self.fig, self.ax = style.figure()
        self.fig.set_size_inches(self.size[0] / DPI, self.size[1] / DPI)
        self.fig.set_dpi(DPI)
        ax, half = self.ax, 0.5 * float(slab.L_y)
        ax.set_xlim(-half, half)
        ax.set_ylim(0.0, pile_top(slab) + 0.5)
        ax.set_aspect("equal")
        ax.set_facecolor("0.92")
        style.label(ax, x=style.axis_text("$y$", units.LENGTH), y=style.axis_text("$z$", units.LENGTH))
        ax.add_patch(Ellipse((0.0, float(slab.z0)), 2 * float(slab.sigma_y), 2 * float(slab.sigma_z), fill=False,
                             linestyle="--", linewidth=0.6, edgecolor="0.3", zorder=3))
        self.norm = colour_scale(slab, colour)
        self.discs = EllipseCollection([], [], [], units="xy", offsets=np.empty((0, 2)),
                                       offset_transform=ax.transData, cmap=cmap, norm=self.norm,
                                       edgecolors="white", linewidths=0.3, zorder=2)
        ax.add_collection(self.discs)
        self.fig.colorbar(self.discs, ax=ax, location="top", shrink=0.7, aspect=30, extend="max",
                          label=style.axis_text(name, unit))
        # the clock and the scene as the axes' two titles, above the pile: over the grains they hid the top left
        self.clock = ax.set_title(self._clock_text(0.0, False), loc="left")
        ax.set_title(f"$P_{{DEM}}$ = {float(slab.P_DEM):g}\ncut $|x| < {float(slab.slab_half_width):g}\\,d$",
                     loc="right")
        self.fig.canvas.draw()                   # lay the figure out once, then keep it: no jitter
        self.fig.set_layout_engine("none")

    @staticmethod
    def _clock_text(time: float, on: bool) -> str:
        """Two lines: the time since switch-on [sqrt(d/g)] and whether the force acts."""
        return f"$t$ = {time:5.2f} {style.unit_text(units.TIME)}\nforce {'on' if on else 'off'}"

    def draw(self, i: int) -> None:
        frame = self.slab.isel(frame=i)
        inside = np.isfinite(frame.y.values)
        r = self.slab.radius.values[inside]
        self.discs.set_widths(2 * r)
        self.discs.set_heights(2 * r)
        self.discs.set_angles(np.zeros_like(r))
        self.discs.set_offsets(np.column_stack([frame.y.values[inside], frame.z.values[inside]]))
        self.discs.set_array(frame[self.colour].values[inside])
        on = bool(frame.force_on)
        self.clock.set_text(self._clock_text(float(frame.time), on))
        self.clock.set_color(style.UNJAMMED if on else "k")

    def pixels(self) -> bytes:
        """The frame as RGBA bytes of self.size."""
        self.fig.canvas.draw()
        buf = np.asarray(self.fig.canvas.buffer_rgba())
        if buf.shape[:2] != self.size[::-1]:
            raise RuntimeError(f"frame of {buf.shape[1]} x {buf.shape[0]} pixels, not {self.size[0]} x {self.size[1]}")
        return buf.tobytes()


def still_frame(slab) -> int:
    """Index of the frame at switch-off: the last recorded with the force on."""
    on = np.flatnonzero(slab.force_on.values == 1)
    return int(on[-1]) if on.size else slab.sizes["frame"] - 1


def render(slab, movie_path, frame_path, colour: str = "displacement", fps: int = 25) -> int:
    """Movie 3 from ``slab`` (grains.pulses.movie) to ``movie_path`` (MP4, H.264, yuv420p, ``fps``) and its
    frame at switch-off to ``frame_path`` (PNG); returns the number of frames encoded."""
    import imageio_ffmpeg

    wall0 = time.perf_counter()
    with style.context():
        frames = Frames(slab, colour)
        n = slab.sizes["frame"]
        with _atomic(movie_path) as tmp:
            writer = imageio_ffmpeg.write_frames(
                str(tmp), frames.size, pix_fmt_in="rgba", pix_fmt_out="yuv420p", fps=fps, codec="libx264",
                quality=CRF_QUALITY, macro_block_size=BLOCK,
                output_params=["-fflags", "+bitexact", "-flags", "+bitexact", "-movflags", "+faststart"])
            writer.send(None)   # start ffmpeg
            try:
                for i in range(n):
                    frames.draw(i)
                    writer.send(frames.pixels())
            finally:
                writer.close()
        frames.draw(still_frame(slab))
        with _atomic(frame_path) as tmp:
            frames.fig.savefig(tmp, format="png", dpi=DPI, metadata=style.PNG_METADATA)
    LOG.info("movie 3: %d frames of %d x %d pixels at %d fps (%.1f s), still at t = %.2f; %.1f s wall", n,
             *frames.size, fps, n / fps, float(slab.time[still_frame(slab)]), time.perf_counter() - wall0)
    return n
