aura_library(aura_skeleton SOURCES joints.cc skeleton.cc DEPS Eigen3::Eigen)
