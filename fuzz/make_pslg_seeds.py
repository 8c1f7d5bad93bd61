#!/usr/bin/env python3
"""Writes seed PSLGs for fuzz_generate_pslg (the byte layout is in its header comment):
a square, a square with a hole, with an interior segment, two regions, a sharp wedge,
a comb, in several guarantee and coordinate modes. Usage: make_pslg_seeds.py DIR"""
import hashlib
import os
import struct
import sys


def enc(flags, pts, segs, holes=(), regions=(), extra=b""):
    coding = (flags >> 2) & 3
    b = bytearray([flags, len(pts) - 3, len(segs), len(holes) | len(regions) << 2])

    def c(v):
        if coding == 0:
            return struct.pack("b", int(v))
        if coding == 1:
            return struct.pack("<h", int(v * 256))
        if coding == 2:
            return struct.pack("<d", float(v))
        return struct.pack("b", int(v))  # 1e3 + v * 1e-3

    for x, y in pts:
        b += c(x) + c(y)
    for s, t in segs:
        b += bytes([s, t])
    for x, y in holes:
        b += c(x) + c(y)
    for x, y, a in regions:
        b += c(x) + c(y) + bytes([a])
    return bytes(b + extra)


def ring(k, start=0):
    return [(start + i, start + (i + 1) % k) for i in range(k)]


square = [(0, 0), (100, 0), (100, 100), (0, 100)]
inner = [(40, 40), (60, 40), (60, 60), (40, 60)]
cases = [
    (square, ring(4), (), ()),
    (square + inner, ring(4) + ring(4, 4), [(50, 50)], ()),
    (square + [(20, 50), (80, 50)], ring(4) + [(4, 5)], (), ()),
    (square + [(50, 0), (50, 100)], [(0, 4), (4, 1), (1, 2), (2, 5), (5, 3), (3, 0), (4, 5)], (),
     [(25, 50, 1), (75, 50, 2)]),
    ([(0, 0), (120, 0), (120, 10)], ring(3), (), ()),
    ([(0, 0), (100, 0), (100, 50), (80, 50), (80, 10), (60, 10), (60, 50), (40, 50), (40, 10),
      (20, 10), (20, 50), (0, 50)], ring(12), (), ()),
    (square + [(30, 30), (70, 70), (50, 20)], ring(4), (), ()),
]
out = sys.argv[1]
os.makedirs(out, exist_ok=True)
n = 0
for pts, segs, holes, regions in cases:
    for flags in (3, 0, 1, 2, 3 | 4, 3 | 8, 3 | 12, 3 | 16, 3 | 32, 3 | 64):
        if flags & 16:
            extra = bytes([2])
        else:
            extra = b""
        b = enc(flags, pts, segs, holes, regions, extra)
        with open(os.path.join(out, hashlib.sha1(b).hexdigest()), "wb") as f:
            f.write(b)
        n += 1
print(f"{out}: {n} seeds")
