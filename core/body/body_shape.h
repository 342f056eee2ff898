// The parameters of a built-in body: what a user picks to make a character of the parametric
// body model (body_model.h). Lengths in metres, mass in kilograms.
#pragma once

#include <string>
#include <vector>

namespace aura {

struct BodyShape {
  std::string name;        // lower_snake_case identifier
  double height_m = 1.78;  // sole to crown at rest, [1.2, 2.3]
  double mass_kg = 75;     // body mass, [30, 200]; BMI = mass / height^2 must be in [14, 50]
  // Breadth scales, 1 = average for the sex blend: biacromial (shoulder joints) and bi-iliac
  // (hip joints and pelvis) breadth. [0.7, 1.3].
  double shoulder_width = 1;
  double hip_width = 1;
  // Limb length ratios to the average proportion of stature (arm: shoulder to fingertip; leg:
  // hip to sole). The trunk and head absorb the difference so the height stays. [0.8, 1.2].
  double arm_length = 1;
  double leg_length = 1;
  // Sex blend: 0 male .. 1 female proportions and soft-tissue shaping. [0, 1].
  double female = 0;
};

// "" if every field is in range, else a message naming the first offending field, its value
// and the accepted range (for a boundary layer to return as INVALID_ARGUMENT).
std::string ValidateBodyShape(const BodyShape& shape);

// Body mass index, kg / m^2.
inline double BodyMassIndex(const BodyShape& shape) {
  return shape.mass_kg / (shape.height_m * shape.height_m);
}

// The built-in cast: average_man (1.78 m, 75 kg), average_woman (1.65 m, 60 kg), tall
// (1.95 m, BMI 23.5), short (1.50 m), heavy (BMI 34), thin (BMI 18.5), child-free adults only.
std::vector<BodyShape> BuiltInCast();

}  // namespace aura
