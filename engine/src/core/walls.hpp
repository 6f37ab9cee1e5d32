#pragma once
// Four rigid axis-aligned walls (left, right, bottom, top), each driven by a prescribed velocity.

#include <array>

#include "mhdem/scene.hpp"

namespace mhdem {

struct Walls {
  std::array<double, kWallCount> position{}; // x of left/right, y of bottom/top [m]
  std::array<double, kWallCount> velocity{}; // [m/s]
  std::array<double, kWallCount> force{};    // normal force disks exert on each wall, + outward [N]

  static Walls from_box(const Box& box) {
    Walls w;
    w.position = {box.x_min, box.x_max, box.y_min, box.y_max};
    return w;
  }
  double width() const { return position[kRight] - position[kLeft]; }
  double height() const { return position[kTop] - position[kBottom]; }
  double area() const { return width() * height(); }
};

// Outward normal sign of each wall along its axis: left/bottom face +, right/top face -.
inline constexpr std::array<double, kWallCount> kWallInwardSign = {+1.0, -1.0, +1.0, -1.0};
inline constexpr std::array<bool, kWallCount> kWallIsVertical = {true, true, false, false};

} // namespace mhdem
