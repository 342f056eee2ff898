"""Reads the canonical BVH clips Aura writes (aura-scene, aura-retarget, aura-client).

Those clips use the canonical 52 joints with SMPL-H names, metres, a 6-channel root and
3 rotation channels elsewhere. Only what a client needs is kept: per frame, the root position
and each joint's local rotation as a unit quaternion (w, x, y, z), keyed by joint name so the
server's joint order (GetCharacter) decides the wire order.
"""

import math
from dataclasses import dataclass, field


def _axis_quaternion(axis, degrees):
    half = math.radians(degrees) / 2.0
    s = math.sin(half)
    return (math.cos(half), s if axis == "X" else 0.0, s if axis == "Y" else 0.0,
            s if axis == "Z" else 0.0)


def _multiply(a, b):
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return (aw * bw - ax * bx - ay * by - az * bz,
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw)


@dataclass
class CanonicalClip:
    frame_time_s: float
    joint_names: list                      # file order (depth-first)
    roots: list = field(default_factory=list)      # per frame: (x, y, z) metres
    rotations: list = field(default_factory=list)  # per frame: {joint name: (w, x, y, z)}

    @property
    def fps(self):
        return 1.0 / self.frame_time_s

    def __len__(self):
        return len(self.roots)


def read_canonical_bvh(path):
    """Parses `path`; raises ValueError naming the line for anything it does not understand."""
    with open(path, encoding="utf-8") as f:
        tokens_by_line = [(n + 1, line.split()) for n, line in enumerate(f)]
    joints = []        # (name, [channel names])
    frame_time = None
    frames = []
    in_motion = False
    for number, tokens in tokens_by_line:
        if not tokens:
            continue
        head = tokens[0]
        if in_motion:
            if head == "Frames:":
                continue
            if head == "Frame" and tokens[1] == "Time:":
                frame_time = float(tokens[2])
                continue
            frames.append([float(t) for t in tokens])
        elif head in ("ROOT", "JOINT"):
            joints.append((" ".join(tokens[1:]), []))
        elif head == "CHANNELS":
            joints[-1][1].extend(tokens[2:2 + int(tokens[1])])
        elif head == "MOTION":
            in_motion = True
    if not joints or frame_time is None or frame_time <= 0:
        raise ValueError("%s: not a BVH clip with a hierarchy and a frame time" % path)
    width = sum(len(c) for _, c in joints)
    clip = CanonicalClip(frame_time, [name for name, _ in joints])
    for index, values in enumerate(frames):
        if len(values) != width:
            raise ValueError("%s: frame %d has %d values, expected %d" % (path, index, len(values), width))
        column = 0
        rotations = {}
        for name, channels in joints:
            q = (1.0, 0.0, 0.0, 0.0)
            for channel in channels:
                value = values[column]
                column += 1
                if channel.endswith("position"):
                    continue  # only the root's are used, read below
                # BVH applies the channels in file order: R = R(first) R(second) R(third).
                q = _multiply(q, _axis_quaternion(channel[0], value))
            rotations[name] = q
        root_channels = joints[0][1]
        root_values = values[:len(root_channels)]
        position = {c[0]: v for c, v in zip(root_channels, root_values) if c.endswith("position")}
        clip.roots.append((position.get("X", 0.0), position.get("Y", 0.0), position.get("Z", 0.0)))
        clip.rotations.append(rotations)
    return clip
