#include "server/retarget_engine.h"

namespace aura::server {

int JointCount(JointLayout layout) {
  switch (layout) {
    case JointLayout::kCanonical52: return kNumJoints;
    case JointLayout::kKinectV2_25: return 25;
    case JointLayout::kAzureKinect32: return 32;
  }
  return 0;
}

}  // namespace aura::server
