#!/usr/bin/env python3
"""Writes a seed corpus for frame_validation_fuzzer: streams of length-prefixed (2 bytes,
little endian) RetargetRequest messages, encoded from text format by `protoc --encode`, so
the fuzzer starts from valid sessions and frames instead of having to discover 4 KB of
well-formed quaternions by itself.

    server/fuzz/make_seeds.py OUT_DIR
"""
import os
import struct
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def encode(text):
    return subprocess.run(
        ["protoc", "--proto_path=" + os.path.join(ROOT, "proto"),
         "--encode=aura.v1.RetargetRequest", "aura/v1/retarget_service.proto"],
        input=text.encode(), capture_output=True, check=True).stdout


def stream(*texts):
    return b"".join(struct.pack("<H", len(m)) + m for m in map(encode, texts))


def rotations(w=1.0):
    return "".join("rotations { w: %r } " % w for _ in range(52))


def positions(n):
    return "".join("joint_positions { y: %r } " % (0.05 * i) for i in range(n))


SESSION = 'session { source_a { character: "a" } source_b { character: "b" } target_a: "a" target_b: "b" }'
QUEUE = SESSION[:-1] + ' overload_policy: QUEUE queue_capacity: 3 }'
DESCRIBED = ('session { source_a { skeleton { layout: KINECT_V2_25 %s } } source_b { skeleton { %s } }'
             ' target_a: "a" target_b: "b" weights { interaction: 1 smoothing: 0.5 } }'
             % (positions(25).replace("joint_positions", "rest_joint_positions"),
                "".join("bone_lengths_m: 0.1 " for _ in range(52))))
ROT_FRAME = "frame { frame_number: %d source_a { root_position { y: 0.9 } %s } source_b { %s } }"
POS_FRAME = ("frame { frame_number: %d source_a { layout: KINECT_V2_25 %s } source_b { %s } }"
             % (7, positions(25), rotations()))

SEEDS = {
    "session_frames": stream(SESSION, ROT_FRAME % (1, rotations(), rotations()),
                             ROT_FRAME % (2, rotations(1.0004), rotations())),
    "queue_frames": stream(QUEUE, *[ROT_FRAME % (i, rotations(), rotations()) for i in range(5)]),
    "described_positions": stream(DESCRIBED, POS_FRAME),
    "frame_first": stream(ROT_FRAME % (0, rotations(), rotations()), SESSION),
    "two_sessions": stream(SESSION, SESSION),
}

if __name__ == "__main__":
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    for name, data in SEEDS.items():
        with open(os.path.join(out, name), "wb") as f:
            f.write(data)
        print(name, len(data), "bytes")
