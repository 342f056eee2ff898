// Joint layouts of position-only capture rigs and their canonical correspondences.
//
// Depth-camera trackers send joint POSITIONS (no rotations). A layout names the rig's joints in
// its own order and says which canonical joint (joints.h) each one stands for, or -1 for points
// that are no canonical joint (face points). The correspondences are approximate by nature:
// "HandLeft" (Kinect v2) is the middle of the hand, taken as left_middle1; "HandTipLeft" the
// tip of the middle finger, taken as left_middle3; "ThumbLeft" as left_thumb3.
#pragma once

#include <string>
#include <vector>

namespace aura {

struct PositionLayout {
  std::string name;
  std::vector<std::string> joint_names;  // rig order (the index the rig's frames use)
  std::vector<int> canonical;            // canonical joint per rig joint, -1: not used
};

// Kinect v2 (Microsoft Kinect for Windows SDK 2.0, JointType order, 25 joints).
const PositionLayout& KinectV2Layout();
// Azure Kinect Body Tracking SDK (k4abt_joint_id_t order, 32 joints; face points unused).
const PositionLayout& AzureKinectLayout();

}  // namespace aura
