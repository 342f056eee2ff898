# One library per area; each area's CMakeLists.txt lists its sources.
add_subdirectory(skeleton)
add_subdirectory(skinning)
add_subdirectory(geometry)
add_subdirectory(body)
add_subdirectory(aura)
add_subdirectory(asset)
add_subdirectory(io)
add_subdirectory(motion)
