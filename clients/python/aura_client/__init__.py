"""Python client for the Aura retargeting service (aura.v1.Retargeter).

    from aura_client import AuraClient, read_canonical_bvh

    client = AuraClient("127.0.0.1:50051")
    clip_a, clip_b = read_canonical_bvh("a.bvh"), read_canonical_bvh("b.bvh")
    for answer in client.retarget(client.session("average_man", "average_woman", "tall", "short"),
                                  client.frames_from_clips(clip_a, clip_b), fps=clip_a.fps):
        use(answer.target_a, answer.target_b)

Needs Debian's python3-grpcio and python3-protobuf (run with /usr/bin/python3) and the
generated stubs (CMake target aura_python_stubs) on sys.path; see aura_client/stubs.py.
"""

from aura_client.bvh import CanonicalClip, read_canonical_bvh
from aura_client.client import AuraClient, pose_to_arrays
from aura_client.stubs import pb, pb_grpc

__all__ = ["AuraClient", "CanonicalClip", "read_canonical_bvh", "pose_to_arrays", "pb", "pb_grpc"]
