#!/usr/bin/env python3
"""Writes the seed scans of obstacle_extraction_fuzz into corpus/obstacle_extraction_fuzz/.

The bytes follow tests/fuzz/fuzz_input.h: a method byte, 15 config tags (0: the default), the
scan's 4 tags and the pose's 3 (0: the UST-10LX at the origin), a capacity byte, then one range
per beam: a tag below 200 and two bytes, little-endian, for Real(0, 30) m. The scans are ray
casts of circles and a wall, seeded, so the files are the same on every run.
  /usr/bin/python3 tests/fuzz/make_scan_seeds.py
"""
import math
import os
import random
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "corpus", "obstacle_extraction_fuzz")
BEAMS = 1081
ANGLE_MIN = -0.75 * math.pi
STEP = 0.25 * math.pi / 180
NUM_CONFIG_TAGS = 2 + 5 + 8
NUM_SCAN_TAGS = 4 + 3


def cast(angle, circles, wall_x):
    """Range of the first hit from the origin along `angle`, or None."""
    dx, dy = math.cos(angle), math.sin(angle)
    best = None
    for cx, cy, r in circles:
        b = dx * cx + dy * cy
        disc = b * b - (cx * cx + cy * cy - r * r)
        if disc >= 0 and b - math.sqrt(disc) > 0:
            t = b - math.sqrt(disc)
            best = t if best is None else min(best, t)
    if wall_x is not None and dx > 1e-9:
        t = wall_x / dx
        best = t if best is None else min(best, t)
    return best


def encode_range(r):
    if r is None or r > 30.0:
        return bytes([215])  # +inf: no return
    return bytes([0]) + struct.pack("<H", round(r / 30.0 * 65535))


def seed(method, circles, wall_x=None, noise=0.0, capacity=32, rng=None):
    head = bytes([method]) + bytes(NUM_CONFIG_TAGS) + bytes(NUM_SCAN_TAGS) + bytes([capacity + 1])
    body = b""
    for i in range(BEAMS):
        r = cast(ANGLE_MIN + i * STEP, circles, wall_x)
        if r is not None and noise:
            r = max(0.0, r + rng.gauss(0.0, noise))
        body += encode_range(r)
    return head + body


def main():
    os.makedirs(OUT, exist_ok=True)
    rng = random.Random(7)
    posts = [(1.0, -0.5, 0.1), (1.5, 0.5, 0.1), (2.5, -0.4, 0.1)]
    seeds = {
        "seed_empty_clusters": seed(0, []),
        "seed_barrel_clusters": seed(0, [(0.9, 0.1, 0.28)]),
        "seed_posts_noisy_clusters": seed(0, posts, noise=0.03, rng=rng),
        "seed_wall_clusters": seed(0, [], wall_x=1.2),
        "seed_posts_buckets": seed(1, posts),
        "seed_barrel_wall_buckets_cap2": seed(1, [(0.9, 0.1, 0.28)], wall_x=1.8, capacity=2),
    }
    for name, data in seeds.items():
        with open(os.path.join(OUT, name), "wb") as f:
            f.write(data)


if __name__ == "__main__":
    main()
