# glTF character import. TinyGLTF's Debian package exports TinyGLTF::TinyGLTF (a shared
# library with the implementation compiled in); only this area links it.
aura_library(aura_io
  SOURCES joint_map.cc weight_folding.cc mesh_repair.cc gltf_accessor.cc gltf_reader.cc
          gltf_import.cc family.cc
  DEPS aura_geometry aura_skinning TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json)
