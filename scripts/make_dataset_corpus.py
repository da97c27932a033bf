#!/usr/bin/env python3
"""Writes the seed corpus of fuzz_dataset (tests/fuzz/corpus/dataset/): one
input per file of the tiny dataset (tests/harness/tiny_dataset.h), its first
byte the file's index there and the rest a valid variant of its contents,
written here independently of the C++ (stdlib only: the PNGs through zlib).
Usage: scripts/make_dataset_corpus.py"""
import os
import struct
import zlib

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
OUT = os.path.join(ROOT, "tests", "fuzz", "corpus", "dataset")


def png(width, height, channels, bit_depth, pixel):
    colour_type = {1: 0, 3: 2}[channels]
    raw = b"".join(b"\0" + pixel * width for _ in range(height))
    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data +
                struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))
    ihdr = struct.pack(">IIBBBBB", width, height, bit_depth, colour_type, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", zlib.compress(raw)) +
            chunk(b"IEND", b""))


TICKS = ("tick,t_s,distance_m,x_m,y_m,theta_rad,truth_drot1_rad,truth_dtrans_m,truth_drot2_rad,"
         "drot1_rad,dtrans_m,drot2_rad,camera,laser,camera_frame,kidnapped\n")
SEEDS = {
    "index_json": (0, b'{"format": "salsa-record-2", "scenario": "fuzz", "overrides": [], '
                      b'"ticks": 2, "frames": 1, "scans": 1, '
                      b'"camera": {"width_px": 32, "height_px": 24}, "laser": {"beams": 4}, '
                      b'"truth_grid": {"cell_m": 0.1, "origin_x_m": -1, "origin_y_m": 0, '
                      b'"width": 2, "height": 2, "min_x_m": 0, "min_y_m": 0, "max_x_m": 0.2, '
                      b'"max_y_m": 0.2}, "faults": {"frames_dropped": 1, "frames_frozen": 0, '
                      b'"scans_dropped": 0, "spurious_returns": 7, "noisy_frames": 0, '
                      b'"blurred_frames": 0, "dimmed_frames": 0, "objects_moved": 1, '
                      b'"kidnaps": 0, "odometry_spikes": 0, "slip_ticks": 0}, '
                      b'"moves": [{"body_name": "feature_poster", "t_s": 0.02, '
                      b'"first_camera_frame": -1}], "provenance": {"renderer": {}}}'),
    "scenario_yaml": (1, b"scene: scene.xml\nseed: 8\nrobot:\n  start: {x_m: 1, y_m: 1, "
                         b"heading_deg: 0}\npath:\n  - [1.1, 1]\n"
                         b"camera: {width_px: 32, height_px: 24}\nlaser: {beams: 4}\n"),
    "ticks_csv": (2, (TICKS + "0,0,0,1,1,0,0,0,0,0,0,0,1,1,0,0\n"
                      "1,0.02,0.01,1.01,1,1e-300,0,0.01,0,-0,0.0101,inf,0,0,-1,1\n").encode()),
    "frames_csv": (3, b"frame,tick,t_s,left,right,depth,object_ids,x_m,y_m,theta_rad\n"
                      b"0,0,0,left/000000.png,right/000000.png,depth/000000.png,"
                      b"object_ids/000000.png,1,1,0\n"),
    "scans_csv": (4, b"scan,tick,t_s,r0,r1,r2,r3\n0,0,0,nan,nan,nan,0.5\n"),
    "visible_csv": (5, b"frame,object,pixel_area,bbox_x,bbox_y,bbox_w,bbox_h,in_image_fraction,"
                       b"depth_m\n0,0,1,31,23,1,1,0.5,9\n0,0,768,0,0,32,24,1,1\n"),
    "objects_csv": (6, b"index,name,x_m,y_m,z_m\n0,feature_poster,3,1,1.2\n1,feature_b,0,0,0\n"),
    "objects_moved_csv": (7, b"tick,object,x_m,y_m,z_m\n0,0,1,1,1\n1,0,2,2,2\n"),
    "truth_grid_pgm": (8, b"P5\n2 2\n255\n\xfe\xfe\xfe\x00"),
    "left_png": (9, png(32, 24, 3, 8, b"\x10\x20\x30")),
    "right_png": (10, png(32, 24, 3, 8, b"\x30\x20\x10")),
    "object_ids_png": (11, png(32, 24, 1, 16, struct.pack(">H", 16))),
}

os.makedirs(OUT, exist_ok=True)
for name, (index, data) in SEEDS.items():
    with open(os.path.join(OUT, name), "wb") as f:
        f.write(bytes([index]) + data)
print(f"wrote {len(SEEDS)} seed inputs to {os.path.relpath(OUT, ROOT)}")
