# The one percentile definition (percentile.h), apart so that the clients and the server link
# it without the rest of the area.
aura_library(aura_percentile SOURCES percentile.cc)

# Quality measurements of a retargeting run (contact preservation, penetration, interaction
# error, bone directions, foot skate, jitter, timings): plain functions over posed skins and
# joint frames, plus the accumulator that writes the report JSON (retarget_report.h).
aura_library(aura_metrics
  SOURCES
    posed_skin.cc
    penetration.cc
    contact_preservation.cc
    skin_meter.cc
    motion_quality.cc
    interaction_error.cc
    timing.cc
    retarget_report.cc
  DEPS aura_percentile aura_geometry aura_skinning aura_skeleton TBB::tbb nlohmann_json::nlohmann_json)
