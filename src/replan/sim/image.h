// Images a Renderer produces (colour, metric depth, object segmentation) and their PNG forms.
//
// Every image stores rows top-down (row 0 is the top of the picture), pixels row-major.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace replan {

// 8-bit RGB, 3 bytes per pixel.
struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgb;  // width * height * 3 bytes, top-down rows

  // Pointer to the 3 bytes of pixel (x, y); y = 0 is the top row.
  const uint8_t* At(int x, int y) const { return &rgb[(static_cast<size_t>(y) * width + x) * 3]; }
};

// Depth along the camera's optical axis, in metres (the far clip where nothing was hit).
struct DepthImage {
  int width = 0;
  int height = 0;
  std::vector<float> depth_m;  // width * height values, top-down rows
  float far_m = 0;             // the far clip plane: pixels at it (within 0.1 %) hit nothing

  // Depth of pixel (x, y) in metres.
  float At(int x, int y) const { return depth_m[static_cast<size_t>(y) * width + x]; }
};

// Which catalogue object each pixel shows.
struct SegmentationImage {
  // A labelled object and how many pixels of the image it covers.
  struct Object {
    std::string name;
    int pixels = 0;
  };

  int width = 0;
  int height = 0;
  std::vector<int> object;  // per pixel: index into `objects`, or -1 (background, robot, clutter)
  std::vector<Object> objects;  // every object the labelling knows, including those not visible

  // Index into `objects` of pixel (x, y), or -1.
  int At(int x, int y) const { return object[static_cast<size_t>(y) * width + x]; }
  // The objects with at least `min_pixels` pixels, largest first.
  std::vector<Object> Visible(int min_pixels = 1) const;
  // True when `name` covers at least `min_pixels` pixels.
  bool Contains(const std::string& name, int min_pixels = 1) const;
};

// Encodes an RGB image as PNG bytes.
std::vector<uint8_t> EncodePng(const RgbImage& image);
// Writes an RGB image to a PNG file; throws std::runtime_error naming the path on failure.
void WritePng(const std::string& path, const RgbImage& image);
// Reads a PNG (any channel count, converted to RGB); throws InputError naming the path.
RgbImage ReadPng(const std::string& path);

// Depth as grey for viewing: the nearest pixel is white, the farthest hit is dark grey, pixels
// that hit nothing (at the far clip) are black.
RgbImage DepthToGrey(const DepthImage& depth);
// Segmentation as colours: each object a fixed distinct colour, unlabelled pixels black.
RgbImage SegmentationToColour(const SegmentationImage& segmentation);

}  // namespace replan
