#!/usr/bin/env python3
"""Writes hill.png, the heightfield of scenes/hill_drive.toml (standard library only).

    python3 scenes/terrain/make_hill.py        # from the repository's top level

The ground: a 200 m x 150 m map (x from -60 m to 140 m, y from -75 m to 75 m) sampled
every metre, 201 x 151 samples, as a 16-bit grey PNG (top row at the largest y, as
docs/scene.md says). Its heights, 0 to 8 m:

- a round hill 6 m high (Gaussian, sigma 18 m) centred at x = 55 m, y = 22 m,
- a gentle rise of 1 in 200 toward +x (1 m across the map), and
- a low ridge 1.5 m high running along y = -30 m (Gaussian across, sigma 8 m).

The scene's vehicle starts at the origin heading +x and turns gently left, climbing the
hill's southern flank. The scene gives `size = ["200 m", "150 m"]`,
`height_range = ["0 m", "8 m"]` and `origin = ["-60 m", "-75 m"]`.
"""
import math
import os
import struct
import zlib

NX, NY = 201, 151
X0, Y0, DX, DY = -60.0, -75.0, 1.0, 1.0
LOW, HIGH = 0.0, 8.0


def height(x, y):
    hill = 6.0 * math.exp(-((x - 55.0) ** 2 + (y - 22.0) ** 2) / (2 * 18.0 ** 2))
    rise = 0.01 * (x - X0) * 0.5
    ridge = 1.5 * math.exp(-((y + 30.0) ** 2) / (2 * 8.0 ** 2))
    return hill + rise + ridge


def main():
    rows = []
    for row in range(NY):
        j = NY - 1 - row  # the top row is the largest y
        y = Y0 + DY * j
        line = bytearray(b"\x00")  # filter type 0
        for i in range(NX):
            x = X0 + DX * i
            t = (height(x, y) - LOW) / (HIGH - LOW)
            v = max(0, min(65535, round(t * 65535)))
            line += struct.pack(">H", v)
        rows.append(bytes(line))
    raw = b"".join(rows)

    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)

    png = b"\x89PNG\r\n\x1a\n"
    png += chunk(b"IHDR", struct.pack(">IIBBBBB", NX, NY, 16, 0, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(raw, 9))
    png += chunk(b"IEND", b"")
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "hill.png")
    with open(out, "wb") as f:
        f.write(png)
    print(f"wrote {out}: {NX} x {NY} samples, {len(png)} bytes")


if __name__ == "__main__":
    main()
