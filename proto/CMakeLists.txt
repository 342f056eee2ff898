# Protobuf schemas.
