#include "core/motion/capture_layouts.h"

#include <utility>

#include "core/skeleton/joints.h"

namespace aura {
namespace {

PositionLayout Make(std::string name, std::vector<std::pair<std::string, int>> joints) {
  PositionLayout layout{std::move(name), {}, {}};
  for (auto& [joint_name, canonical] : joints) {
    layout.joint_names.push_back(std::move(joint_name));
    layout.canonical.push_back(canonical);
  }
  return layout;
}

}  // namespace

// SpineMid sits at the bottom of the rib cage, SMPL's spine2; SpineShoulder between the
// shoulders, SMPL's spine3 (its neck joint is higher, at the neck's base, Kinect's Neck).
const PositionLayout& KinectV2Layout() {
  static const PositionLayout layout = Make("kinect_v2", {{"SpineBase", kPelvis},
                                                          {"SpineMid", kSpine2},
                                                          {"Neck", kNeck},
                                                          {"Head", kHead},
                                                          {"ShoulderLeft", kLeftShoulder},
                                                          {"ElbowLeft", kLeftElbow},
                                                          {"WristLeft", kLeftWrist},
                                                          {"HandLeft", kLeftMiddle1},
                                                          {"ShoulderRight", kRightShoulder},
                                                          {"ElbowRight", kRightElbow},
                                                          {"WristRight", kRightWrist},
                                                          {"HandRight", kRightMiddle1},
                                                          {"HipLeft", kLeftHip},
                                                          {"KneeLeft", kLeftKnee},
                                                          {"AnkleLeft", kLeftAnkle},
                                                          {"FootLeft", kLeftFoot},
                                                          {"HipRight", kRightHip},
                                                          {"KneeRight", kRightKnee},
                                                          {"AnkleRight", kRightAnkle},
                                                          {"FootRight", kRightFoot},
                                                          {"SpineShoulder", kSpine3},
                                                          {"HandTipLeft", kLeftMiddle3},
                                                          {"ThumbLeft", kLeftThumb3},
                                                          {"HandTipRight", kRightMiddle3},
                                                          {"ThumbRight", kRightThumb3}});
  return layout;
}

// SPINE_NAVEL is at the navel, SMPL's spine1; SPINE_CHEST at the sternum, spine3. Nose, eyes
// and ears would need head-frame offsets the canonical skeleton does not carry.
const PositionLayout& AzureKinectLayout() {
  static const PositionLayout layout = Make("azure_kinect", {{"PELVIS", kPelvis},
                                                             {"SPINE_NAVEL", kSpine1},
                                                             {"SPINE_CHEST", kSpine3},
                                                             {"NECK", kNeck},
                                                             {"CLAVICLE_LEFT", kLeftCollar},
                                                             {"SHOULDER_LEFT", kLeftShoulder},
                                                             {"ELBOW_LEFT", kLeftElbow},
                                                             {"WRIST_LEFT", kLeftWrist},
                                                             {"HAND_LEFT", kLeftMiddle1},
                                                             {"HANDTIP_LEFT", kLeftMiddle3},
                                                             {"THUMB_LEFT", kLeftThumb3},
                                                             {"CLAVICLE_RIGHT", kRightCollar},
                                                             {"SHOULDER_RIGHT", kRightShoulder},
                                                             {"ELBOW_RIGHT", kRightElbow},
                                                             {"WRIST_RIGHT", kRightWrist},
                                                             {"HAND_RIGHT", kRightMiddle1},
                                                             {"HANDTIP_RIGHT", kRightMiddle3},
                                                             {"THUMB_RIGHT", kRightThumb3},
                                                             {"HIP_LEFT", kLeftHip},
                                                             {"KNEE_LEFT", kLeftKnee},
                                                             {"ANKLE_LEFT", kLeftAnkle},
                                                             {"FOOT_LEFT", kLeftFoot},
                                                             {"HIP_RIGHT", kRightHip},
                                                             {"KNEE_RIGHT", kRightKnee},
                                                             {"ANKLE_RIGHT", kRightAnkle},
                                                             {"FOOT_RIGHT", kRightFoot},
                                                             {"HEAD", kHead},
                                                             {"NOSE", -1},
                                                             {"EYE_LEFT", -1},
                                                             {"EAR_LEFT", -1},
                                                             {"EYE_RIGHT", -1},
                                                             {"EAR_RIGHT", -1}});
  return layout;
}

}  // namespace aura
