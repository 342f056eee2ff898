// 8-bit RGB images and their PNG files (libpng's simplified API).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/statusor.h"

namespace aura::render {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3 bytes, row-major, row 0 at the top
  std::uint8_t* Pixel(int x, int y) { return &rgb[3 * (static_cast<size_t>(y) * width + x)]; }
  const std::uint8_t* Pixel(int x, int y) const { return &rgb[3 * (static_cast<size_t>(y) * width + x)]; }
};

// Writes `image` as an 8-bit RGB PNG. INVALID_ARGUMENT for an empty or inconsistent image,
// PERMISSION_DENIED / NOT_FOUND style failures from the file system as UNAVAILABLE with
// libpng's message and the path.
absl::Status WritePng(const Image& image, const std::string& path);

// Reads any PNG as 8-bit RGB (alpha dropped, palettes expanded). NOT_FOUND if it cannot be
// opened, DATA_LOSS if it is not a readable PNG.
absl::StatusOr<Image> ReadPng(const std::string& path);

}  // namespace aura::render
