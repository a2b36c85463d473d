#include "replan/sim/image.h"

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "replan/common/error.h"

namespace replan {

std::vector<SegmentationImage::Object> SegmentationImage::Visible(int min_pixels) const {
  std::vector<Object> visible;
  for (const Object& o : objects) {
    if (o.pixels >= std::max(min_pixels, 1)) visible.push_back(o);
  }
  std::stable_sort(visible.begin(), visible.end(),
                   [](const Object& a, const Object& b) { return a.pixels > b.pixels; });
  return visible;
}

bool SegmentationImage::Contains(const std::string& name, int min_pixels) const {
  for (const Object& o : objects) {
    if (o.name == name) return o.pixels >= std::max(min_pixels, 1);
  }
  return false;
}

namespace {

void AppendBytes(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<uint8_t>*>(context);
  const auto* bytes = static_cast<const uint8_t*>(data);
  out->insert(out->end(), bytes, bytes + size);
}

void CheckImage(const RgbImage& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != static_cast<size_t>(image.width) * image.height * 3) {
    throw std::invalid_argument("RgbImage: " + std::to_string(image.width) + "x" +
                                std::to_string(image.height) + " with " +
                                std::to_string(image.rgb.size()) + " bytes is not a valid image");
  }
}

}  // namespace

std::vector<uint8_t> EncodePng(const RgbImage& image) {
  CheckImage(image);
  std::vector<uint8_t> png;
  if (!stbi_write_png_to_func(&AppendBytes, &png, image.width, image.height, 3, image.rgb.data(),
                              image.width * 3)) {
    throw std::runtime_error("PNG encoding failed");
  }
  return png;
}

void WritePng(const std::string& path, const RgbImage& image) {
  std::vector<uint8_t> png = EncodePng(image);
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
  out.close();
  if (!out) throw std::runtime_error("cannot write PNG file " + path);
}

RgbImage ReadPng(const std::string& path) {
  int width = 0, height = 0, channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &width, &height, &channels, 3);
  if (data == nullptr) {
    const char* reason = stbi_failure_reason();
    throw InputError(path + ": cannot read image (" + (reason ? reason : "unknown error") + ")");
  }
  RgbImage image;
  image.width = width;
  image.height = height;
  image.rgb.assign(data, data + static_cast<size_t>(width) * height * 3);
  stbi_image_free(data);
  return image;
}

RgbImage DepthToGrey(const DepthImage& depth) {
  const size_t n = static_cast<size_t>(depth.width) * depth.height;
  // Hits are pixels short of the far clip; with no far clip known every finite pixel is a hit.
  auto is_hit = [&](float z) {
    return std::isfinite(z) && (depth.far_m <= 0 || z < depth.far_m * 0.999f);
  };
  float near = INFINITY, far = -INFINITY;
  for (size_t i = 0; i < n; ++i) {
    if (!is_hit(depth.depth_m[i])) continue;
    near = std::min(near, depth.depth_m[i]);
    far = std::max(far, depth.depth_m[i]);
  }
  RgbImage grey{depth.width, depth.height, std::vector<uint8_t>(n * 3, 0)};
  const float span = far > near ? far - near : 1.0f;
  for (size_t i = 0; i < n; ++i) {
    if (!is_hit(depth.depth_m[i])) continue;
    // 255 at the nearest hit down to 40 at the farthest, so far hits stay distinct from misses.
    float t = (depth.depth_m[i] - near) / span;
    auto v = static_cast<uint8_t>(std::lround(255.0f - t * 215.0f));
    grey.rgb[i * 3] = grey.rgb[i * 3 + 1] = grey.rgb[i * 3 + 2] = v;
  }
  return grey;
}

RgbImage SegmentationToColour(const SegmentationImage& segmentation) {
  const size_t n = static_cast<size_t>(segmentation.width) * segmentation.height;
  RgbImage colour{segmentation.width, segmentation.height, std::vector<uint8_t>(n * 3, 0)};
  for (size_t i = 0; i < n; ++i) {
    int k = segmentation.object[i];
    if (k < 0) continue;
    // Hues spaced by the golden angle stay distinct for any number of objects.
    float hue = std::fmod(static_cast<float>(k) * 0.618034f + 0.1f, 1.0f) * 6.0f;
    float f = hue - std::floor(hue);
    float r = 0, g = 0, b = 0;
    switch (static_cast<int>(hue)) {
      case 0:
        r = 1, g = f;
        break;
      case 1:
        r = 1 - f, g = 1;
        break;
      case 2:
        g = 1, b = f;
        break;
      case 3:
        g = 1 - f, b = 1;
        break;
      case 4:
        r = f, b = 1;
        break;
      default:
        r = 1, b = 1 - f;
        break;
    }
    colour.rgb[i * 3] = static_cast<uint8_t>(55 + 200 * r);
    colour.rgb[i * 3 + 1] = static_cast<uint8_t>(55 + 200 * g);
    colour.rgb[i * 3 + 2] = static_cast<uint8_t>(55 + 200 * b);
  }
  return colour;
}

}  // namespace replan
