#include "core/render/png_io.h"

#include <cstdio>
#include <cstring>

#include <png.h>

namespace aura::render {

absl::Status WritePng(const Image& image, const std::string& path) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != 3 * static_cast<size_t>(image.width) * image.height) {
    return absl::InvalidArgumentError("WritePng: image is empty or its buffer does not match " +
                                      std::to_string(image.width) + "x" + std::to_string(image.height));
  }
  png_image png;
  std::memset(&png, 0, sizeof(png));
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGB;
  if (!png_image_write_to_file(&png, path.c_str(), 0, image.rgb.data(), 3 * image.width, nullptr)) {
    const std::string msg = png.message;
    png_image_free(&png);
    return absl::UnavailableError("cannot write PNG " + path + ": " + msg);
  }
  return absl::OkStatus();
}

absl::StatusOr<Image> ReadPng(const std::string& path) {
  if (std::FILE* f = std::fopen(path.c_str(), "rb")) {
    std::fclose(f);
  } else {
    return absl::NotFoundError("cannot open " + path);
  }
  png_image png;
  std::memset(&png, 0, sizeof(png));
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str())) {
    return absl::DataLossError("not a readable PNG " + path + ": " + png.message);
  }
  png.format = PNG_FORMAT_RGB;
  Image image;
  image.width = static_cast<int>(png.width);
  image.height = static_cast<int>(png.height);
  image.rgb.resize(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, image.rgb.data(), 0, nullptr)) {
    const std::string msg = png.message;
    png_image_free(&png);
    return absl::DataLossError("corrupt PNG " + path + ": " + msg);
  }
  return image;
}

}  // namespace aura::render
