#include "core/body/body_shape.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace aura {
namespace {

TEST(BodyShape, BuiltInCastIsValidAndCoversTheRequestedShapes) {
  const std::vector<BodyShape> cast = BuiltInCast();
  std::set<std::string> names;
  for (const BodyShape& s : cast) {
    EXPECT_EQ(ValidateBodyShape(s), "") << s.name;
    names.insert(s.name);
  }
  EXPECT_EQ(names.size(), cast.size()) << "duplicate names";
  auto find = [&](const std::string& name) {
    for (const BodyShape& s : cast)
      if (s.name == name) return s;
    ADD_FAILURE() << "missing " << name;
    return BodyShape{};
  };
  EXPECT_EQ(find("average_man").height_m, 1.78);
  EXPECT_EQ(find("average_man").mass_kg, 75);
  EXPECT_EQ(find("average_woman").height_m, 1.65);
  EXPECT_EQ(find("average_woman").mass_kg, 60);
  EXPECT_EQ(find("average_woman").female, 1);
  EXPECT_EQ(find("tall").height_m, 1.95);
  EXPECT_GT(BodyMassIndex(find("tall")), 18.5);
  EXPECT_LT(BodyMassIndex(find("tall")), 25);
  EXPECT_EQ(find("short").height_m, 1.50);
  EXPECT_GE(BodyMassIndex(find("heavy")), 33);
  EXPECT_LE(BodyMassIndex(find("thin")), 19);
}

TEST(BodyShape, ValidationNamesTheOffendingField) {
  BodyShape s{.name = "x", .height_m = 1.7, .mass_kg = 70};
  EXPECT_EQ(ValidateBodyShape(s), "");
  BodyShape bad = s;
  bad.height_m = 3.1;
  EXPECT_NE(ValidateBodyShape(bad).find("height_m = 3.1"), std::string::npos) << ValidateBodyShape(bad);
  bad = s;
  bad.female = 1.5;
  EXPECT_NE(ValidateBodyShape(bad).find("female"), std::string::npos);
  bad = s;
  bad.arm_length = 0.5;
  EXPECT_NE(ValidateBodyShape(bad).find("arm_length"), std::string::npos);
  bad = s;
  bad.mass_kg = 160;  // 55 kg/m^2: in the mass range, but not a plausible body
  EXPECT_NE(ValidateBodyShape(bad).find("body mass index"), std::string::npos);
  bad = s;
  bad.name = "Average Man";
  EXPECT_NE(ValidateBodyShape(bad).find("lower_snake_case"), std::string::npos);
  bad = s;
  bad.hip_width = std::nan("");
  EXPECT_NE(ValidateBodyShape(bad).find("hip_width"), std::string::npos);
}

}  // namespace
}  // namespace aura
