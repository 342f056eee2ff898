#include "core/body/body_shape.h"

#include <cctype>
#include <sstream>

namespace aura {
namespace {

std::string OutOfRange(const char* field, double value, double lo, double hi) {
  if (value >= lo && value <= hi) return "";  // also rejects NaN
  std::ostringstream s;
  s << "BodyShape." << field << " = " << value << " is outside [" << lo << ", " << hi << "]";
  return s.str();
}

}  // namespace

std::string ValidateBodyShape(const BodyShape& shape) {
  if (shape.name.empty()) return "BodyShape.name is empty";
  for (char c : shape.name) {
    if (!(std::islower(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c)) ||
          c == '_')) {
      return "BodyShape.name \"" + shape.name + "\" is not lower_snake_case";
    }
  }
  const struct {
    const char* field;
    double value, lo, hi;
  } checks[] = {
      {"height_m", shape.height_m, 1.2, 2.3},
      {"mass_kg", shape.mass_kg, 30, 200},
      {"shoulder_width", shape.shoulder_width, 0.7, 1.3},
      {"hip_width", shape.hip_width, 0.7, 1.3},
      {"arm_length", shape.arm_length, 0.8, 1.2},
      {"leg_length", shape.leg_length, 0.8, 1.2},
      {"female", shape.female, 0, 1},
  };
  for (const auto& c : checks) {
    std::string err = OutOfRange(c.field, c.value, c.lo, c.hi);
    if (!err.empty()) return err;
  }
  const double bmi = BodyMassIndex(shape);
  if (!(bmi >= 14 && bmi <= 50)) {
    std::ostringstream s;
    s << "BodyShape body mass index mass_kg / height_m^2 = " << bmi
      << " is outside [14, 50] (mass " << shape.mass_kg << " kg, height " << shape.height_m
      << " m)";
    return s.str();
  }
  return "";
}

std::vector<BodyShape> BuiltInCast() {
  auto with_bmi = [](double height, double bmi) { return bmi * height * height; };
  std::vector<BodyShape> cast;
  cast.push_back({.name = "average_man", .height_m = 1.78, .mass_kg = 75});
  cast.push_back({.name = "average_woman", .height_m = 1.65, .mass_kg = 60, .female = 1});
  cast.push_back({.name = "tall", .height_m = 1.95, .mass_kg = with_bmi(1.95, 23.5)});
  cast.push_back({.name = "short", .height_m = 1.50, .mass_kg = with_bmi(1.50, 22.5),
                  .female = 0.5});
  cast.push_back({.name = "heavy", .height_m = 1.76, .mass_kg = with_bmi(1.76, 33.5),
                  .shoulder_width = 1.2, .hip_width = 1.1});
  cast.push_back({.name = "thin", .height_m = 1.80, .mass_kg = with_bmi(1.80, 18.5),
                  .shoulder_width = 0.95, .hip_width = 0.95, .arm_length = 1.03,
                  .leg_length = 1.03});
  return cast;
}

}  // namespace aura
