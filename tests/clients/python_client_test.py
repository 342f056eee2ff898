#!/usr/bin/python3
"""ctest: the Python client streams the hug scene through a real aura-server and gets the same
poses as the C++ client (aura-client) on the same input.

Run by ctest with Debian's /usr/bin/python3 (python3-grpcio); the paths come as arguments.
"""

import argparse
import math
import os
import re
import shutil
import subprocess
import sys
import time
import unittest

ARGS = None
# Sanitizer builds run the programs several times slower (tests/clients/CMakeLists.txt).
TIMEOUT_SCALE = float(os.environ.get("AURA_TEST_TIMEOUT_SCALE", "1"))


def hug_scene():
    """The clips the C++ tests share (tests/clients/process.cc HugScene: same cache layout)."""
    cache = os.path.join(ARGS.work, "scenes")
    final = os.path.join(cache, "hug-30fps")
    clips = [os.path.join(final, "a.bvh"), os.path.join(final, "b.bvh")]
    if not all(os.path.exists(c) for c in clips):
        scratch = os.path.join(cache, ".hug-30fps.py%d" % os.getpid())
        subprocess.run([ARGS.scene_tool, "--kind", "hug", "--out", scratch, "--seconds", "1", "--fps", "30",
                        "--assets", ARGS.cast], check=True, timeout=300 * TIMEOUT_SCALE)
        try:
            os.rename(scratch, final)
        except OSError:  # another test got there first
            shutil.rmtree(scratch, ignore_errors=True)
    return clips


class Server:
    def __init__(self, log_path):
        self.log_path = log_path
        self.log = open(log_path, "w")
        self.proc = subprocess.Popen(
            [ARGS.server, "--listen", "127.0.0.1:0", "--assets", ARGS.cast, "--no-build-cast",
             "--threads", "2", "--stats-interval-s", "0"], stdout=self.log, stderr=subprocess.STDOUT)
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            with open(log_path) as f:
                m = re.search(r"listening on port (\d+)", f.read())
            if m:
                self.target = "127.0.0.1:" + m.group(1)
                return
            if self.proc.poll() is not None:
                break
            time.sleep(0.05)
        raise RuntimeError("aura-server did not start; see " + log_path)

    def stop(self):
        self.proc.terminate()
        self.proc.wait(timeout=15)
        self.log.close()


def angle_between(q, r):
    """Rotation angle between unit quaternions, radians (sign-insensitive)."""
    dot = min(1.0, abs(sum(a * b for a, b in zip(q, r))))
    return 2.0 * math.acos(dot)


class PythonClientTest(unittest.TestCase):
    def test_python_client_gets_the_cpp_clients_poses(self):
        from aura_client import AuraClient, pose_to_arrays, read_canonical_bvh

        work = os.path.join(ARGS.work, "python_client")
        shutil.rmtree(work, ignore_errors=True)
        os.makedirs(work)
        clips = hug_scene()
        server = Server(os.path.join(work, "server.log"))
        try:
            cpp = subprocess.run(
                [ARGS.client, "--target", server.target, "--source", *clips, "--targets", "tall",
                 "short", "--source-characters", "average_man", "average_woman", "--policy",
                 "queue", "--as-fast-as-possible", "--out", os.path.join(work, "cpp")],
                capture_output=True, text=True, timeout=300 * TIMEOUT_SCALE)
            self.assertEqual(cpp.returncode, 0, cpp.stderr)

            clip_a, clip_b = read_canonical_bvh(clips[0]), read_canonical_bvh(clips[1])
            with AuraClient(server.target) as client:
                names = client.joint_names()
                self.assertEqual(len(names), 52)
                session = client.session("average_man", "average_woman", "tall", "short",
                                         lossless=True, fps=clip_a.fps)
                answers = list(client.retarget(session, client.frames_from_clips(clip_a, clip_b),
                                               timeout_s=300 * TIMEOUT_SCALE))
            self.assertEqual(len(answers), min(len(clip_a), len(clip_b)))

            for key, target in (("target_a", "tall"), ("target_b", "short")):
                cpp_clip = read_canonical_bvh(os.path.join(work, "cpp", target + ".bvh"))
                self.assertEqual(len(cpp_clip), len(answers))
                worst_angle, worst_root = 0.0, 0.0
                for i, answer in enumerate(answers):
                    self.assertEqual(answer.frame_number, i)
                    root, rotations = pose_to_arrays(getattr(answer, key))
                    worst_root = max(worst_root, max(abs(a - b) for a, b in zip(root, cpp_clip.roots[i])))
                    for j, name in enumerate(names):
                        worst_angle = max(worst_angle, angle_between(rotations[j], cpp_clip.rotations[i][name]))
                print("%s: worst root difference %.2e m, worst joint angle %.2e rad" %
                      (target, worst_root, worst_angle))
                # The C++ client maps the clip through the bone-direction retargeter, Python
                # reads its Euler angles directly: the same poses up to float noise.
                self.assertLess(worst_root, 1e-5, target)
                self.assertLess(worst_angle, 1e-4, target)
        finally:
            server.stop()


if __name__ == "__main__":
    parser = argparse.ArgumentParser()
    for flag in ("--server", "--client", "--scene-tool", "--cast", "--work"):
        parser.add_argument(flag, required=True)
    ARGS, rest = parser.parse_known_args()
    os.makedirs(ARGS.work, exist_ok=True)
    unittest.main(argv=[sys.argv[0]] + rest, verbosity=2)
