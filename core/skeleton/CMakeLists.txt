aura_library(aura_skeleton SOURCES joints.cc skeleton.cc joint_map.cc
  DEPS Eigen3::Eigen absl::status absl::statusor)
