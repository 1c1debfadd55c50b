#!/usr/bin/env python3
"""Draws the obstacle maps of scenarios/office.ini and scenarios/field-with-obstacles.ini.

One pixel a cell (100 x 100, h = 1), black = occupied, white = free; row 0 is the top of the
domain (high y), as [domain] obstacles reads it. Only the standard library: the PNG is
written with zlib. Run from anywhere; it writes scenarios/maps/office.png and field.png.
"""
import os
import struct
import zlib

W = H = 100


def png(path, rows):
    raw = b"".join(b"\x00" + bytes(r) for r in rows)
    def chunk(kind, data):
        c = kind + data
        return struct.pack(">I", len(data)) + c + struct.pack(">I", zlib.crc32(c) & 0xFFFFFFFF)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n")
        f.write(chunk(b"IHDR", struct.pack(">IIBBBBB", W, H, 8, 0, 0, 0, 0)))
        f.write(chunk(b"IDAT", zlib.compress(raw, 9)))
        f.write(chunk(b"IEND", b""))


def grid():
    return [[255] * W for _ in range(H)]


def fill(g, x0, y0, x1, y1):
    """Occupies cells x0 <= x < x1, y0 <= y < y1 (world cells: y up)."""
    for y in range(max(y0, 0), min(y1, H)):
        for x in range(max(x0, 0), min(x1, W)):
            g[H - 1 - y][x] = 0


def free(g, x0, y0, x1, y1):
    for y in range(max(y0, 0), min(y1, H)):
        for x in range(max(x0, 0), min(x1, W)):
            g[H - 1 - y][x] = 255


def office():
    # Outer walls 2 cells thick; a corridor y in [45, 55) across; three rooms above it and
    # three below, split by walls at x in [33, 35) and [66, 68); each room opens onto the
    # corridor through a door 6 cells wide.
    g = grid()
    fill(g, 0, 0, W, 2)
    fill(g, 0, H - 2, W, H)
    fill(g, 0, 0, 2, H)
    fill(g, W - 2, 0, W, H)
    fill(g, 0, 43, W, 45)
    fill(g, 0, 55, W, 57)
    for x in (33, 66):
        fill(g, x, 0, x + 2, 45)
        fill(g, x, 55, x + 2, H)
    for cx in (15, 48, 82):
        free(g, cx, 43, cx + 6, 45)
        free(g, cx, 55, cx + 6, 57)
    return g


def field():
    # A pond (an ellipse centred (35, 60), semi-axes 16 and 10) and nine trees (discs of
    # radius 2) in an open field.
    g = grid()
    for y in range(H):
        for x in range(W):
            cx, cy = x + 0.5, y + 0.5
            if ((cx - 35) / 16) ** 2 + ((cy - 60) / 10) ** 2 <= 1:
                fill(g, x, y, x + 1, y + 1)
            for tx, ty in ((70, 20), (80, 35), (65, 50), (85, 70), (60, 85),
                           (20, 20), (40, 25), (15, 85), (75, 90)):
                if (cx - tx) ** 2 + (cy - ty) ** 2 <= 4:
                    fill(g, x, y, x + 1, y + 1)
    return g


if __name__ == "__main__":
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scenarios", "maps")
    os.makedirs(out, exist_ok=True)
    png(os.path.join(out, "office.png"), office())
    png(os.path.join(out, "field.png"), field())
