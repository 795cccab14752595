#!/usr/bin/env python3
"""Draws the window icon, assets/icon.png (256 x 256 RGBA), with the standard library only.

Run from the repository root: `python3 assets/make_icon.py`. The picture is the program's
subject seen from above: a tracked vehicle (hull between two tracks with their treads) on
the ground, driving round its turning circle (yellow, as the view draws the CG path) about
the turn centre (red, as the view marks the hull's centre of rotation).
"""

import math
import struct
import zlib
from pathlib import Path

SIZE = 256
SUB = 4  # supersampling per axis

GROUND = (96, 125, 80)
RIM = (60, 80, 50)
PATH = (240, 200, 40)
HULL = (176, 166, 116)
TRACK = (48, 48, 48)
TREAD = (120, 120, 120)
CENTRE = (220, 40, 40)

# Geometry in units of the icon (0..1, y down).
DISC = (0.5, 0.5, 0.48)
TURN_CENTRE = (0.40, 0.60)
TURN_RADIUS = 0.30
PATH_HALF_WIDTH = 0.018
VEHICLE_AT = math.radians(-45.0)  # position on the circle, from +x, y down
VEHICLE_LENGTH = 0.36
VEHICLE_WIDTH = 0.26
TRACK_WIDTH = 0.07


def vehicle_frame():
    """Centre, forward and left unit vectors of the vehicle (turning counter-clockwise on
    the screen, i.e. to its left)."""
    cx, cy = TURN_CENTRE
    px = cx + TURN_RADIUS * math.cos(VEHICLE_AT)
    py = cy + TURN_RADIUS * math.sin(VEHICLE_AT)
    radial = (math.cos(VEHICLE_AT), math.sin(VEHICLE_AT))
    forward = (radial[1], -radial[0])  # counter-clockwise on screen (y down)
    left = (-radial[0], -radial[1])  # towards the turn centre
    return (px, py), forward, left


def colour_at(x, y, frame):
    """The colour of the point (x, y), or None where the icon is transparent."""
    (px, py), fwd, left = frame
    # Vehicle (drawn on top).
    dx, dy = x - px, y - py
    u = dx * fwd[0] + dy * fwd[1]  # along the vehicle
    v = dx * left[0] + dy * left[1]  # across, positive towards the turn centre
    if abs(u) <= VEHICLE_LENGTH / 2 and abs(v) <= VEHICLE_WIDTH / 2:
        if abs(v) >= VEHICLE_WIDTH / 2 - TRACK_WIDTH:
            # Tread bars across the track every 0.035.
            phase = (u + VEHICLE_LENGTH / 2) / 0.035
            return TREAD if phase - math.floor(phase) < 0.3 else TRACK
        # Hull with a darker front plate (the glacis).
        return (140, 132, 92) if u > VEHICLE_LENGTH / 2 - 0.07 else HULL
    # Turn centre.
    cx, cy = TURN_CENTRE
    if math.hypot(x - cx, y - cy) <= 0.04:
        return CENTRE
    # Ground disc with the path on it.
    ox, oy, radius = DISC
    d = math.hypot(x - ox, y - oy)
    if d > radius:
        return None
    if abs(math.hypot(x - cx, y - cy) - TURN_RADIUS) <= PATH_HALF_WIDTH:
        return PATH
    return RIM if d > radius - 0.02 else GROUND


def render():
    frame = vehicle_frame()
    rows = []
    for j in range(SIZE):
        row = bytearray([0])  # PNG filter: none
        for i in range(SIZE):
            acc = [0.0, 0.0, 0.0, 0.0]
            for sj in range(SUB):
                for si in range(SUB):
                    x = (i + (si + 0.5) / SUB) / SIZE
                    y = (j + (sj + 0.5) / SUB) / SIZE
                    c = colour_at(x, y, frame)
                    if c is not None:
                        acc[0] += c[0]
                        acc[1] += c[1]
                        acc[2] += c[2]
                        acc[3] += 1.0
            n = SUB * SUB
            if acc[3] > 0:
                rgb = [round(acc[k] / acc[3]) for k in range(3)]
            else:
                rgb = [0, 0, 0]
            row += bytes(rgb + [round(255 * acc[3] / n)])
        rows.append(bytes(row))
    return b"".join(rows)


def png(width, height, raw):
    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body))

    header = struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)  # 8-bit RGBA
    return (
        b"\x89PNG\r\n\x1a\n"
        + chunk(b"IHDR", header)
        + chunk(b"IDAT", zlib.compress(raw, 9))
        + chunk(b"IEND", b"")
    )


if __name__ == "__main__":
    out = Path(__file__).resolve().parent / "icon.png"
    out.write_bytes(png(SIZE, SIZE, render()))
    print(f"wrote {out}")
