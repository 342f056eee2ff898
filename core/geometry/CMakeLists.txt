# Every .cc in this folder belongs to aura_geometry, so a new file (remesh.cc, ...) needs no
# edit here; CONFIGURE_DEPENDS re-globs when files are added or removed.
file(GLOB AURA_GEOMETRY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
aura_library(aura_geometry SOURCES ${AURA_GEOMETRY_SOURCES} DEPS Eigen3::Eigen TBB::tbb)
