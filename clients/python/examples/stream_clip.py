#!/usr/bin/python3
"""Stream a two-person canonical BVH clip through aura-server and print what comes back.

    /usr/bin/python3 stream_clip.py --target 127.0.0.1:50051 a.bvh b.bvh \
        --sources average_man average_woman --targets tall short

Copy this: it is the whole loop a game or tool needs (open a session, send frames at the clip's
rate, consume both target poses per frame). Needs PYTHONPATH=<repo>/clients/python and
AURA_PY_STUBS=<build>/clients/python/gen.
"""

import argparse
import statistics
import time

from aura_client import AuraClient, pose_to_arrays, read_canonical_bvh


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("clip_a")
    parser.add_argument("clip_b")
    parser.add_argument("--target", default="127.0.0.1:50051")
    parser.add_argument("--sources", nargs=2, default=["average_man", "average_woman"])
    parser.add_argument("--targets", nargs=2, default=["tall", "short"])
    parser.add_argument("--token-file", help="bearer token, if the server has auth on")
    parser.add_argument("--lossless", action="store_true", help="QUEUE policy: no frame dropped")
    args = parser.parse_args()

    token = open(args.token_file).read().strip() if args.token_file else None
    clip_a, clip_b = read_canonical_bvh(args.clip_a), read_canonical_bvh(args.clip_b)
    with AuraClient(args.target, token=token) as client:
        session = client.session(*args.sources, *args.targets, lossless=args.lossless,
                                 fps=clip_a.fps)
        latencies_ms = []
        for answer in client.retarget(session, client.frames_from_clips(clip_a, clip_b), fps=clip_a.fps):
            latencies_ms.append((time.monotonic_ns() // 1000 - answer.capture_time_us) / 1e3)
            root_a, rotations_a = pose_to_arrays(answer.target_a)  # hand these to your renderer
            if answer.frame_number % 30 == 0:
                d = answer.diagnostics
                print("frame %4d: %s root at (%.3f, %.3f, %.3f) m, %d interaction points, "
                      "solve %.1f ms, %d dropped" % (answer.frame_number, args.targets[0], *root_a,
                                                     d.interaction_points, d.solve_time_us / 1e3,
                                                     d.frames_dropped))
        if latencies_ms:
            # The median is p50 as the C++ tools define it (core/metrics/percentile.h).
            print("%d frames answered; latency p50 %.2f ms, max %.2f ms" %
                  (len(latencies_ms), statistics.median(latencies_ms), max(latencies_ms)))


if __name__ == "__main__":
    main()
