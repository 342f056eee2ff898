"""AuraClient: one channel and stub per server (reuse it), deadlines on every call."""

import time

import grpc

from aura_client.stubs import pb, pb_grpc

_CALL_TIMEOUT_S = 30.0


def pose_to_arrays(pose):
    """A wire Pose as ((x, y, z), [(w, x, y, z)] * 52), canonical joint order."""
    r = pose.root_position
    return (r.x, r.y, r.z), [(q.w, q.x, q.y, q.z) for q in pose.rotations]


class AuraClient:
    def __init__(self, target, token=None, tls_ca_pem=None):
        """target: "HOST:PORT". token: the server's bearer token, if it has auth on.
        tls_ca_pem: PEM bytes of the CA that signed the server's certificate (enables TLS)."""
        if tls_ca_pem is not None:
            self._channel = grpc.secure_channel(target, grpc.ssl_channel_credentials(tls_ca_pem))
        else:
            self._channel = grpc.insecure_channel(target)
        self._stub = pb_grpc.RetargeterStub(self._channel)
        # Metadata rather than call credentials: those need TLS, the header works on both.
        self._metadata = (("authorization", "Bearer " + token),) if token else ()
        self._joint_names = None

    def close(self):
        self._channel.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def list_characters(self):
        reply = self._stub.ListCharacters(pb.ListCharactersRequest(), timeout=_CALL_TIMEOUT_S,
                                          metadata=self._metadata)
        return list(reply.characters)

    def get_character(self, name, include_skin=False):
        return self._stub.GetCharacter(pb.GetCharacterRequest(name=name, include_skin=include_skin),
                                       timeout=_CALL_TIMEOUT_S, metadata=self._metadata)

    def stats(self):
        return self._stub.GetStats(pb.GetStatsRequest(), timeout=_CALL_TIMEOUT_S,
                                   metadata=self._metadata)

    def joint_names(self):
        """The server's canonical joint order (the order of every Pose's rotations); every
        character shares it, so the first one listed is asked, once."""
        if self._joint_names is None:
            first = self.list_characters()[0].name
            self._joint_names = list(self.get_character(first).skeleton.joint_names)
        return self._joint_names

    @staticmethod
    def session(source_a, source_b, target_a, target_b, lossless=False, label="python",
                fps=0.0):
        """A SessionOpen with registered source characters. lossless: QUEUE policy (every frame
        answered, the sender slowed down); otherwise LATEST_ONLY (real time, drops counted).
        fps: the source's frame rate (foot-contact speeds); 0 lets the server assume 30."""
        s = pb.SessionOpen(target_a=target_a, target_b=target_b, label=label,
                           overload_policy=pb.QUEUE if lossless else pb.LATEST_ONLY,
                           frame_rate_hz=fps)
        s.source_a.character = source_a
        s.source_b.character = source_b
        return s

    def frames_from_clips(self, clip_a, clip_b, joint_names=None):
        """SourceFrames of two canonical clips (aura_client.bvh), in the server's joint order."""
        names = joint_names or self.joint_names()
        for i in range(min(len(clip_a), len(clip_b))):
            frame = pb.SourceFrame(frame_number=i)
            for clip, pose in ((clip_a, frame.source_a), (clip_b, frame.source_b)):
                x, y, z = clip.roots[i]
                pose.root_position.x, pose.root_position.y, pose.root_position.z = x, y, z
                rotations = clip.rotations[i]
                for name in names:
                    w, qx, qy, qz = rotations.get(name, (1.0, 0.0, 0.0, 0.0))
                    pose.rotations.add(w=w, x=qx, y=qy, z=qz)
            yield frame

    def retarget(self, session, frames, fps=None, timeout_s=600.0):
        """Streams `frames` (SourceFrames) after `session`; yields one RetargetResponse per
        answered frame. fps paces the sending (None: as fast as flow control allows). Each
        frame's capture_time_us is set to the send time (monotonic clock), so a response's
        latency is time.monotonic_ns() // 1000 - response.capture_time_us."""
        def requests():
            yield pb.RetargetRequest(session=session)
            start = time.monotonic()
            for i, frame in enumerate(frames):
                if fps:
                    delay = start + i / fps - time.monotonic()
                    if delay > 0:
                        time.sleep(delay)
                frame.capture_time_us = time.monotonic_ns() // 1000
                yield pb.RetargetRequest(frame=frame)

        yield from self._stub.Retarget(requests(), timeout=timeout_s, metadata=self._metadata)
