// aura-preview: pictures of the built-in body model, to look at what it makes. Builds the
// template, makes every cast member (BuiltInCast) and writes, into --out-dir:
//   <name>.png         the requested views side by side (default front and side)
//   <name>_hand.png, <name>_head.png, <name>_foot.png  close-ups of the left hand (from
//                      above), head and left foot (--detail)
//   cast_front.png     every cast member in a row at one scale, so heights compare (--lineup)
// Usage: aura-preview --out-dir preview [--views front,side,back,top,three_quarter]
//        [--only average_woman --only heavy] [--wireframe] [--flat] [--detail] [--no-lineup]
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/body/body_model.h"
#include "core/render/render.h"

namespace {

using aura::render::RenderMesh;
using aura::render::RenderOptions;
using aura::render::View;

const Eigen::Vector3f kSkin(0.80f, 0.58f, 0.45f);

Eigen::AlignedBox3d Around(const aura::Body& body, int joint, double half) {
  const Eigen::Vector3d c = body.skeleton.rest_positions.row(joint).transpose();
  return {c - Eigen::Vector3d::Constant(half), c + Eigen::Vector3d::Constant(half)};
}

bool Write(const std::vector<RenderMesh>& meshes, const RenderOptions& o, const std::string& path) {
  const absl::Status s = aura::render::RenderPng(meshes, o, path);
  if (!s.ok()) {
    std::fprintf(stderr, "aura-preview: %s\n", std::string(s.message()).c_str());
    return false;
  }
  std::printf("wrote %s\n", path.c_str());
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Renders the built-in body cast of the parametric body model to PNG pictures."};
  std::string out_dir = "preview";
  std::vector<std::string> view_names = {"front", "side"};
  std::vector<std::string> only;
  int panel_width = 480, panel_height = 640;
  bool wireframe = false, flat = false, detail = false, lineup = true;
  app.add_option("-o,--out-dir", out_dir, "Directory for the PNG files (created if missing)");
  app.add_option("--views", view_names, "Views side by side: front, side, back, top, three_quarter")
      ->delimiter(',');
  app.add_option("--only", only, "Render only these cast members (repeatable), e.g. heavy");
  app.add_option("--panel-width", panel_width, "Width of one view, pixels")->check(CLI::Range(16, 4096));
  app.add_option("--panel-height", panel_height, "Height of one view, pixels")->check(CLI::Range(16, 4096));
  app.add_flag("--wireframe", wireframe, "Draw the triangle edges over the skin");
  app.add_flag("--flat", flat, "Flat shading per triangle instead of smooth (Gouraud)");
  app.add_flag("--detail", detail, "Also write close-ups of the left hand, head and left foot");
  app.add_flag("--lineup,!--no-lineup", lineup, "Also write cast_front.png with everyone in a row");
  CLI11_PARSE(app, argc, argv);

  RenderOptions options;
  options.views.clear();
  for (const std::string& n : view_names) {
    const auto v = aura::render::ParseView(n);
    if (!v) {
      std::fprintf(stderr, "aura-preview: unknown view \"%s\" (front, side, back, top, three_quarter)\n", n.c_str());
      return 2;
    }
    options.views.push_back(*v);
  }
  options.panel_width = panel_width;
  options.panel_height = panel_height;
  options.wireframe = wireframe;
  options.smooth = !flat;
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) {
    std::fprintf(stderr, "aura-preview: cannot create %s: %s\n", out_dir.c_str(), ec.message().c_str());
    return 1;
  }

  const aura::BodyModel model = aura::BodyModel::Build([](std::string_view s) {
    std::printf("[body model] %.*s\n", static_cast<int>(s.size()), s.data());
  });
  std::vector<aura::Body> bodies;
  for (const aura::BodyShape& shape : aura::BuiltInCast()) {
    if (!only.empty() && std::find(only.begin(), only.end(), shape.name) == only.end()) continue;
    bodies.push_back(model.MakeBody(shape));
  }
  if (bodies.empty()) {
    std::fprintf(stderr, "aura-preview: --only matched no cast member\n");
    return 2;
  }
  bool ok = true;
  for (const aura::Body& b : bodies) {
    ok &= Write({{&b.skin, kSkin}}, options, out_dir + "/" + b.name + ".png");
    if (!detail) continue;
    // Close-ups share one panel size; each is framed on a box around its joint.
    RenderOptions close = options;
    close.panel_width = close.panel_height = panel_width;
    close.views = {View::kTop};
    close.frame = Around(b, aura::kLeftWrist, 0.05);
    close.frame->extend(Around(b, aura::kLeftMiddle3, 0.05));
    ok &= Write({{&b.skin, kSkin}}, close, out_dir + "/" + b.name + "_hand.png");
    close.views = {View::kFront, View::kSide};
    close.frame = Around(b, aura::kHead, 0.14);
    ok &= Write({{&b.skin, kSkin}}, close, out_dir + "/" + b.name + "_head.png");
    close.views = {View::kSide, View::kFront};  // from above the body hides the foot
    close.frame = Around(b, aura::kLeftAnkle, 0.06);
    close.frame->extend(Around(b, aura::kLeftFoot, 0.06));
    ok &= Write({{&b.skin, kSkin}}, close, out_dir + "/" + b.name + "_foot.png");
  }
  if (lineup && bodies.size() > 1) {
    // Everyone shifted along x by a fixed pitch, front view, one scale.
    std::vector<aura::TriMesh> shifted(bodies.size());
    std::vector<RenderMesh> row;
    for (size_t i = 0; i < bodies.size(); ++i) {
      shifted[i] = bodies[i].skin;
      shifted[i].V.col(0).array() += 1.25 * static_cast<double>(i);
      row.push_back({&shifted[i], kSkin});
    }
    RenderOptions o = options;
    o.views = {View::kFront};
    o.panel_width = static_cast<int>(bodies.size()) * panel_width * 2 / 3;
    ok &= Write(row, o, out_dir + "/cast_front.png");
  }
  return ok ? 0 : 1;
}
