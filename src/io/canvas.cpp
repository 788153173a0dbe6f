// SPDX-License-Identifier: MIT
#include "io/canvas.h"

#include <algorithm>

#include "platform/image_module.h"

namespace brdfbake {

namespace {
const char* const needed_for_text = "drawing text on a sheet or heatmap";
}

std::string box_text(const Box& b) {
  return std::to_string(b.x0) + " " + std::to_string(b.y0) + " " + std::to_string(b.x1) + " " + std::to_string(b.y1);
}

std::vector<Rgb> colour_map(const std::string& name, const std::vector<float>& positions, const std::string& needed_for) {
  std::vector<float> rgb(positions.size() * 3);
  call_module("colour map " + name, image_module(needed_for).colour_map, name.c_str(), positions.data(), positions.size(),
              rgb.data());
  std::vector<Rgb> colours;
  for (size_t i = 0; i < positions.size(); ++i) colours.push_back({rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2]});
  return colours;
}

Box text_box(const std::string& text, int pixel_size) {
  int b[4] = {0, 0, 0, 0};
  call_module("measuring text", image_module(needed_for_text).text_box, text.c_str(), pixel_size, b);
  return {b[0], b[1], b[2], b[3]};
}

Canvas::Canvas(int width, int height, Rgb background) : width_(width), height_(height) {
  rgba_.resize(size_t(width) * height * 4);
  for (size_t i = 0; i < rgba_.size(); i += 4) {
    rgba_[i] = background.r, rgba_[i + 1] = background.g, rgba_[i + 2] = background.b, rgba_[i + 3] = 1;
  }
}

void Canvas::fill(const Box& b, Rgb c) {
  for (int y = std::max(0, b.y0); y < std::min(height_, b.y1); ++y) {
    for (int x = std::max(0, b.x0); x < std::min(width_, b.x1); ++x) {
      float* p = &rgba_[(size_t(y) * width_ + x) * 4];
      p[0] = c.r, p[1] = c.g, p[2] = c.b, p[3] = 1;
    }
  }
}

void Canvas::frame(const Box& b, Rgb c, int t) {
  fill({b.x0, b.y0, b.x1, b.y0 + t}, c);
  fill({b.x0, b.y1 - t, b.x1, b.y1}, c);
  fill({b.x0, b.y0, b.x0 + t, b.y1}, c);
  fill({b.x1 - t, b.y0, b.x1, b.y1}, c);
}

void Canvas::text(int x, int y, const std::string& text, int pixel_size, Rgb c, bool vertical) {
  brdfbake_canvas target{rgba_.data(), width_, height_};
  const float colour[4] = {c.r, c.g, c.b, 1};
  call_module("drawing text", image_module(needed_for_text).draw_text, &target, x, y, text.c_str(), pixel_size, colour,
              vertical ? 1 : 0);
}

RgbImage Canvas::rgb() const {
  RgbImage image{width_, height_, std::vector<float>(size_t(width_) * height_ * 3)};
  for (size_t i = 0, j = 0; i < rgba_.size(); i += 4, j += 3) {
    image.rgb[j] = rgba_[i], image.rgb[j + 1] = rgba_[i + 1], image.rgb[j + 2] = rgba_[i + 2];
  }
  return image;
}

}  // namespace brdfbake
