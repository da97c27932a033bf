#!/usr/bin/env python3
"""Writes the seed corpus of fuzz_frontend_cache (tests/fuzz/corpus/frontend_cache/):
front-end cache frames files in the layout of harness/frontend_cache_format.h,
built here independently of the C++ writer (FrontEndCacheFormat.TheFuzzCorpusIsInTheFormat
reads them back). Usage: scripts/make_frontend_cache_corpus.py"""
import math
import pathlib
import random
import struct

MASK = (1 << 64) - 1


def checksum(b):
    h = 0xCBF29CE484222325
    n = len(b) // 8 * 8
    for (w,) in struct.iter_unpack("<Q", b[:n]):
        h = ((h ^ w) * 0x100000001B3) & MASK
    for c in b[n:]:
        h = ((h ^ c) * 0x100000001B3) & MASK
    return h


def descriptor_row():
    return struct.pack("<128f", *[random.random() for _ in range(128)])


def frame(i, nfeat=2, nobs=1):
    b = struct.pack("<iBddiii", i, 0, 12.5, 3.25, 100, 9, 2) + struct.pack("<Q", nfeat)
    for f in range(nfeat):
        b += struct.pack("<iiii", 10, 20, 30, 40) + struct.pack("<dddi", 0.5, 0.25, 2.0, f)
        b += struct.pack("<Q", 1) + struct.pack("<fffffii", 12.5, 22.0, 3.0, 45.0, 0.02, 3, 7)
        b += struct.pack("<Q", 1) + descriptor_row()
    b += struct.pack("<Q", nobs)
    for o in range(nobs):
        b += struct.pack("<ddi", 2.25, -0.125, o % nfeat)  # range, bearing, feature
        b += struct.pack("<dddd", 0.01, 0.001, 0.001, 0.0004)  # covariance
        # descriptor rows: the feature's row 0, then one given in full (-1)
        b += struct.pack("<Q", 2) + struct.pack("<i", 0) + struct.pack("<i", -1) + descriptor_row()
        b += struct.pack("<Q", 1) + struct.pack("<dd", 2.0, 0.5)
        b += struct.pack("<ddd", 0.1, 0.2, 2.3) + struct.pack("<i", 3)
    b += struct.pack("<10i", 1, 2, 1, 1, 1, 9, 2, 7, 0, 1) + struct.pack("<Q", 1)
    return b + struct.pack("<iii", 3, 1, 1)


def scan(tick, beams):
    b = struct.pack("<qQ", tick, len(beams))
    for r, g in beams:
        b += struct.pack("<di", r, g)
    return b


def main():
    random.seed(1)
    out = pathlib.Path(__file__).resolve().parent.parent / "tests/fuzz/corpus/frontend_cache"
    out.mkdir(parents=True, exist_ok=True)
    nan = math.nan
    cases = [
        ("two_frames", [frame(0), frame(1)], [scan(0, [(1.5, 3), (nan, -1)]), scan(5, [(0.25, 7), (9.0, 2)])]),
        ("no_observations", [frame(0, 1, 0)], [scan(0, [(nan, -1)])]),
        ("empty", [], []),
    ]
    for name, frames, scans in cases:
        body = b"SALSAFE\n" + struct.pack("<I", 1) + struct.pack("<Q", 4) + b"fuzz"
        body += struct.pack("<Q", len(frames)) + b"".join(frames)
        body += struct.pack("<Q", len(scans)) + b"".join(scans)
        (out / f"{name}.bin").write_bytes(body + struct.pack("<Q", checksum(body)))


if __name__ == "__main__":
    main()
