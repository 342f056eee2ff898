// Known-answer pictures of cubes: exact pixel coverage, depth order, transparency, wireframe
// and the PNG round trip through libpng.
#include "core/render/render.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

namespace aura::render {
namespace {

// Axis-aligned box [lo, hi], 12 outward counter-clockwise triangles.
TriMesh Box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  TriMesh m;
  m.V.resize(8, 3);
  for (int c = 0; c < 8; ++c)
    m.V.row(c) << (c & 1 ? hi.x() : lo.x()), (c & 2 ? hi.y() : lo.y()), (c & 4 ? hi.z() : lo.z());
  m.F.resize(12, 3);
  m.F << 0, 2, 1, 1, 2, 3,  // -z
      4, 5, 6, 5, 7, 6,     // +z
      0, 1, 4, 1, 5, 4,     // -y
      2, 6, 3, 3, 6, 7,     // +y
      0, 4, 2, 2, 4, 6,     // -x
      1, 3, 5, 3, 7, 5;     // +x
  return m;
}

RenderOptions Square(int size) {
  RenderOptions o;
  o.panel_width = o.panel_height = size;
  o.margin = 0.1;
  o.supersample = 1;
  o.background = Eigen::Vector3f(1, 1, 1);
  return o;
}

bool IsBackground(const Image& im, int x, int y) {
  const std::uint8_t* p = im.Pixel(x, y);
  return p[0] == 255 && p[1] == 255 && p[2] == 255;
}

TEST(Render, UnitCubeFromTheFrontFillsTheExpectedSquare) {
  const TriMesh cube = Box(Eigen::Vector3d::Constant(-0.5), Eigen::Vector3d::Constant(0.5));
  // 100 px panel, 10% margin: the 1 m face spans pixels [10, 90) on both axes.
  const absl::StatusOr<Image> im = RenderImage({{&cube}}, Square(100));
  ASSERT_TRUE(im.ok()) << im.status();
  int wrong = 0;
  for (int y = 0; y < 100; ++y)
    for (int x = 0; x < 100; ++x) {
      const bool inside = x >= 10 && x < 90 && y >= 10 && y < 90;
      wrong += inside == IsBackground(*im, x, y);
    }
  EXPECT_EQ(wrong, 0);
  // Flat shading lights the face uniformly (Gouraud would not: a cube's corner normals are
  // averaged over three faces).
  RenderOptions flat = Square(100);
  flat.smooth = false;
  const Image f = *RenderImage({{&cube}}, flat);
  EXPECT_EQ(f.Pixel(20, 20)[0], f.Pixel(80, 70)[0]);
  EXPECT_NE(f.Pixel(20, 20)[0], 255);
}

TEST(Render, NearerMeshHidesFartherOneWhateverTheDrawOrder) {
  const TriMesh back = Box(Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(1, 1, 0));
  const TriMesh front = Box(Eigen::Vector3d(-0.3, -0.3, 0.5), Eigen::Vector3d(0.3, 0.3, 1));
  const Eigen::Vector3f red(1, 0, 0), blue(0, 0, 1);
  for (bool swap : {false, true}) {
    std::vector<RenderMesh> meshes = {{&back, red}, {&front, blue}};
    if (swap) std::swap(meshes[0], meshes[1]);
    const Image from_front = *RenderImage(meshes, Square(64));
    EXPECT_GT(from_front.Pixel(32, 32)[2], 100);  // blue box in front
    EXPECT_EQ(from_front.Pixel(32, 32)[0], 0);
    EXPECT_GT(from_front.Pixel(10, 10)[0], 100);  // red around it
    RenderOptions behind = Square(64);
    behind.views = {View::kBack};
    const Image from_back = *RenderImage(meshes, behind);
    EXPECT_GT(from_back.Pixel(32, 32)[0], 100);  // red box hides the blue one
    EXPECT_EQ(from_back.Pixel(32, 32)[2], 0);
  }
}

TEST(Render, TransparentShellShowsTheMeshInside) {
  const TriMesh inner = Box(Eigen::Vector3d::Constant(-0.3), Eigen::Vector3d::Constant(0.3));
  const TriMesh shell = Box(Eigen::Vector3d::Constant(-1), Eigen::Vector3d::Constant(1));
  const Image im = *RenderImage({{&inner, {1, 0, 0}}, {&shell, {0, 0, 1}, 0.4f}}, Square(64));
  const std::uint8_t* centre = im.Pixel(32, 32);  // red seen through blue glass
  EXPECT_GT(centre[0], 100);
  EXPECT_GT(centre[2], 100);
  const std::uint8_t* rim = im.Pixel(10, 10);  // glass over the background
  EXPECT_GT(rim[0], 100);
  EXPECT_GT(rim[2], rim[1] - 1);
  EXPECT_LT(rim[1], 255);
}

TEST(Render, WireframeDrawsTheFaceDiagonal) {
  const TriMesh cube = Box(Eigen::Vector3d::Constant(-0.5), Eigen::Vector3d::Constant(0.5));
  RenderOptions o = Square(100);
  o.wireframe = true;
  const Image im = *RenderImage({{&cube, {1, 1, 1}}}, o);
  // The +z face is split along (lo.x, lo.y)-(hi.x, hi.y): the wire crosses the centre.
  EXPECT_LT(im.Pixel(50, 50)[0], 128);
  EXPECT_GT(im.Pixel(30, 50)[0], 200);
}

TEST(Render, PngDecodesBackToTheSameImage) {
  const TriMesh cube = Box(Eigen::Vector3d::Constant(-0.5), Eigen::Vector3d::Constant(0.5));
  RenderOptions o = Square(48);
  o.panel_width = 40;
  o.views = {View::kFront, View::kThreeQuarter};
  o.supersample = 2;
  const std::string path = (std::filesystem::temp_directory_path() / "aura_render_test.png").string();
  ASSERT_TRUE(RenderPng({{&cube}}, o, path).ok());
  const absl::StatusOr<Image> read = ReadPng(path);
  ASSERT_TRUE(read.ok()) << read.status();
  EXPECT_EQ(read->width, 80);
  EXPECT_EQ(read->height, 48);
  EXPECT_TRUE(read->rgb == RenderImage({{&cube}}, o)->rgb);
  std::remove(path.c_str());
  EXPECT_EQ(ReadPng(path).status().code(), absl::StatusCode::kNotFound);
}

TEST(Render, RejectsBadOptions) {
  const TriMesh cube = Box(Eigen::Vector3d::Constant(-0.5), Eigen::Vector3d::Constant(0.5));
  RenderOptions o;
  o.views.clear();
  EXPECT_EQ(RenderImage({{&cube}}, o).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(RenderImage({{nullptr}}, RenderOptions{}).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(RenderImage({{&cube, {1, 1, 1}, 0.0f}}, RenderOptions{}).status().code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(RenderPng({{&cube}}, Square(8), "/nonexistent_dir/x.png").code(), absl::StatusCode::kUnavailable);
}

}  // namespace
}  // namespace aura::render
