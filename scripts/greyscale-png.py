#!/usr/bin/env python3
"""Writes a greyscale copy of a PNG as a greyscale print would show it: each pixel's CIE
lightness L* (the measure docs/chart.md states its greyscale claims in) as a grey level.

Reads the 8-bit RGB or RGBA, non-interlaced PNGs that iglic writes (alpha is composited
on white); the standard library only, so that the gallery needs nothing installed.

Usage: scripts/greyscale-png.py IN.png OUT.png
"""
import struct
import sys
import zlib


def read_png(path):
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        sys.exit(f"{path}: not a PNG")
    pos, idat, header = 8, [], None
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos:pos + 4])
        kind = data[pos + 4:pos + 8]
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat.append(body)
        pos += 12 + length
    width, height, depth, colour, _, _, interlace = header
    if depth != 8 or colour not in (2, 6) or interlace:
        sys.exit(f"{path}: only 8-bit RGB or RGBA, non-interlaced PNGs are read")
    channels = 3 if colour == 2 else 4
    raw = zlib.decompress(b"".join(idat))
    stride = width * channels
    rows, previous = [], bytearray(stride)
    for y in range(height):
        kind = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            left = line[i - channels] if i >= channels else 0
            up = previous[i]
            corner = previous[i - channels] if i >= channels else 0
            if kind == 1:
                line[i] = (line[i] + left) & 0xFF
            elif kind == 2:
                line[i] = (line[i] + up) & 0xFF
            elif kind == 3:
                line[i] = (line[i] + (left + up) // 2) & 0xFF
            elif kind == 4:
                p = left + up - corner
                pa, pb, pc = abs(p - left), abs(p - up), abs(p - corner)
                predictor = left if pa <= pb and pa <= pc else up if pb <= pc else corner
                line[i] = (line[i] + predictor) & 0xFF
        rows.append(line)
        previous = line
    return width, height, channels, rows


def lightness_table():
    def linear(c):
        c /= 255
        return c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4
    return [linear(c) for c in range(256)]


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: greyscale-png.py IN.png OUT.png")
    width, height, channels, rows = read_png(sys.argv[1])
    linear = lightness_table()
    grey_rows = []
    for line in rows:
        out = bytearray(width + 1)  # filter type 0, then one byte a pixel
        for x in range(width):
            r, g, b = line[x * channels:x * channels + 3]
            if channels == 4:  # composite on white
                a = line[x * channels + 3] / 255
                r, g, b = (round(v * a + 255 * (1 - a)) for v in (r, g, b))
            y = 0.2126 * linear[r] + 0.7152 * linear[g] + 0.0722 * linear[b]
            l_star = 116 * y ** (1 / 3) - 16 if y > 216 / 24389 else y * 24389 / 27
            out[x + 1] = max(0, min(255, round(l_star * 2.55)))
        grey_rows.append(bytes(out))

    def chunk(kind, body):
        return (struct.pack(">I", len(body)) + kind + body +
                struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF))
    png = (b"\x89PNG\r\n\x1a\n" +
           chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0)) +
           chunk(b"IDAT", zlib.compress(b"".join(grey_rows), 9)) + chunk(b"IEND", b""))
    with open(sys.argv[2], "wb") as f:
        f.write(png)


if __name__ == "__main__":
    main()
