# glTF character import. TinyGLTF's Debian package exports TinyGLTF::TinyGLTF (a shared
# library with the implementation compiled in); only this area links it.
aura_library(aura_io
  SOURCES import_status.cc skin_joint_mapping.cc weight_folding.cc mesh_repair.cc
          gltf_accessor.cc gltf_reader.cc gltf_import.cc family.cc
  DEPS aura_geometry aura_skinning aura_skeleton TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json
       absl::status absl::statusor absl::strings)
