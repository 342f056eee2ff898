# Clients of the streaming service: the C++ client library and aura-client (cpp/), the Python
# package (python/, stubs generated here into the build tree) and the aura-load generator
# (load/). gRPC is linked here through aura_service_proto only.
add_subdirectory(cpp)
add_subdirectory(load)
add_subdirectory(python)
