"""The generated gRPC and Protobuf modules, found on sys.path or in AURA_PY_STUBS.

The stubs are build products (CMake target aura_python_stubs writes them into
<build>/clients/python/gen), never committed, so that they always match the .proto files.
"""

import os
import sys

_stubs_dir = os.environ.get("AURA_PY_STUBS")
if _stubs_dir and _stubs_dir not in sys.path:
    sys.path.insert(0, _stubs_dir)

try:
    from aura.v1 import retarget_service_pb2 as pb  # noqa: E402
    from aura.v1 import retarget_service_pb2_grpc as pb_grpc  # noqa: E402
except ImportError as e:  # pragma: no cover - a setup error, explained for the user
    raise ImportError(
        "aura_client: generated stubs not found. Build them with "
        "`cmake --build BUILD --target aura_python_stubs` and set "
        "AURA_PY_STUBS=BUILD/clients/python/gen (or add it to PYTHONPATH). "
        "Run with /usr/bin/python3, which has Debian's python3-grpcio. (%s)" % e) from e
