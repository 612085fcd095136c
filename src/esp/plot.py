"""Fitness plots as PNG files, drawn with numpy and written with zlib (no plotting
library: the core depends only on mujoco and numpy).

`fitness_png` draws best and mean fitness per generation with axes, tick labels, axis
titles and a legend, in a small built-in 5x7 pixel font.
"""

from __future__ import annotations

import struct
import zlib
from collections.abc import Sequence
from pathlib import Path

import numpy as np

# 5x7 glyphs, one string of 5 bits per row; only the characters the chart uses.
_FONT = {
    "0": "01110 10001 10011 10101 11001 10001 01110",
    "1": "00100 01100 00100 00100 00100 00100 01110",
    "2": "01110 10001 00001 00010 00100 01000 11111",
    "3": "11110 00001 00001 01110 00001 00001 11110",
    "4": "00010 00110 01010 10010 11111 00010 00010",
    "5": "11111 10000 11110 00001 00001 10001 01110",
    "6": "00110 01000 10000 11110 10001 10001 01110",
    "7": "11111 00001 00010 00100 01000 01000 01000",
    "8": "01110 10001 10001 01110 10001 10001 01110",
    "9": "01110 10001 10001 01111 00001 00010 01100",
    ".": "00000 00000 00000 00000 00000 01100 01100",
    "-": "00000 00000 00000 11111 00000 00000 00000",
    " ": "00000 00000 00000 00000 00000 00000 00000",
    "A": "01110 10001 10001 11111 10001 10001 10001",
    "B": "11110 10001 10001 11110 10001 10001 11110",
    "E": "11111 10000 10000 11110 10000 10000 11111",
    "F": "11111 10000 10000 11110 10000 10000 10000",
    "G": "01110 10001 10000 10111 10001 10001 01111",
    "I": "01110 00100 00100 00100 00100 00100 01110",
    "M": "10001 11011 10101 10101 10001 10001 10001",
    "N": "10001 11001 10101 10011 10001 10001 10001",
    "O": "01110 10001 10001 10001 10001 10001 01110",
    "R": "11110 10001 10001 11110 10100 10010 10001",
    "S": "01111 10000 10000 01110 00001 00001 11110",
    "T": "11111 00100 00100 00100 00100 00100 00100",
}

WHITE = (255, 255, 255)
BLACK = (0, 0, 0)
GREY = (220, 220, 220)
BLUE = (31, 119, 180)
ORANGE = (255, 127, 14)


def encode_png(image: np.ndarray) -> bytes:
    """PNG bytes of an (height, width, 3) uint8 RGB image."""
    h, w, _ = image.shape
    # Filter type 0 (none) before every scanline.
    raw = np.concatenate([np.zeros((h, 1), np.uint8), image.reshape(h, w * 3)], axis=1)

    def chunk(kind: bytes, data: bytes) -> bytes:
        return (struct.pack(">I", len(data)) + kind + data
                + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))

    header = struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header)
            + chunk(b"IDAT", zlib.compress(raw.tobytes(), 9)) + chunk(b"IEND", b""))


def _text(img: np.ndarray, x: int, y: int, text: str, color=BLACK, scale: int = 2,
          vertical: bool = False) -> None:
    for k, ch in enumerate(text.upper()):
        rows = _FONT.get(ch, _FONT[" "]).split()
        for r, bits in enumerate(rows):
            for c, bit in enumerate(bits):
                if bit != "1":
                    continue
                if vertical:
                    # Rotated 90 degrees counter-clockwise, reading bottom to top.
                    px, py = x + r * scale, y - (k * 6 + c) * scale
                else:
                    px, py = x + (k * 6 + c) * scale, y + r * scale
                img[max(py, 0):py + scale, max(px, 0):px + scale] = color


def _line(img: np.ndarray, x0: float, y0: float, x1: float, y1: float, color,
          width: int = 2) -> None:
    n = int(max(abs(x1 - x0), abs(y1 - y0))) + 1
    xs = np.rint(np.linspace(x0, x1, n)).astype(int)
    ys = np.rint(np.linspace(y0, y1, n)).astype(int)
    h, w, _ = img.shape
    for dx in range(width):
        for dy in range(width):
            img[np.clip(ys + dy, 0, h - 1), np.clip(xs + dx, 0, w - 1)] = color


def _ticks(lo: float, hi: float, count: int = 5) -> np.ndarray:
    return np.linspace(lo, hi, count)


def fitness_chart(best: Sequence[float], mean: Sequence[float], width: int = 640,
                  height: int = 400) -> np.ndarray:
    """RGB image of best and mean fitness per generation."""
    img = np.full((height, width, 3), WHITE, np.uint8)
    left, right, top, bottom = 90, width - 20, 40, height - 60
    n = len(best)
    lo = min(0.0, float(min(mean, default=0.0)))
    hi = float(max(best, default=1.0))
    hi = hi if hi > lo else lo + 1.0

    def px(g: float) -> float:
        return left + (right - left) * (g / max(1, n - 1))

    def py(v: float) -> float:
        return bottom - (bottom - top) * ((v - lo) / (hi - lo))

    for v in _ticks(lo, hi):
        y = py(v)
        _line(img, left, y, right, y, GREY, 1)
        label = f"{v:.3g}"
        _text(img, left - 8 - 12 * len(label), int(y) - 7, label)
    for g in np.unique(np.rint(_ticks(0, max(0, n - 1))).astype(int)):
        x = px(g)
        _line(img, x, bottom, x, bottom + 6, BLACK, 1)
        _text(img, int(x) - 6 * len(str(g)), bottom + 12, str(g))
    _line(img, left, top, left, bottom, BLACK)
    _line(img, left, bottom, right, bottom, BLACK)
    for series, color in ((mean, ORANGE), (best, BLUE)):
        points = [(px(g), py(v)) for g, v in enumerate(series)]
        for (xa, ya), (xb, yb) in zip(points, points[1:], strict=False):
            _line(img, xa, ya, xb, yb, color)
        if len(points) == 1:
            _line(img, points[0][0] - 2, points[0][1], points[0][0] + 2, points[0][1], color)
    _text(img, (left + right) // 2 - 60, height - 24, "GENERATION")
    _text(img, 14, (top + bottom) // 2 + 42, "FITNESS", vertical=True)
    for k, (name, color) in enumerate((("BEST", BLUE), ("MEAN", ORANGE))):
        x = left + 10 + k * 120
        _line(img, x, 20, x + 24, 20, color, 3)
        _text(img, x + 32, 14, name)
    return img


def write_fitness_png(path: str | Path, best: Sequence[float], mean: Sequence[float]) -> None:
    """Write the fitness chart as a PNG file."""
    Path(path).write_bytes(encode_png(fitness_chart(best, mean)))
