#pragma once
// Distances and elevation angle between a UAV and a ground point (docs/model.md §2).
#include "engine/model/params.hpp"

namespace isac::model {

struct LinkGeometry {
  double horizontal = 0;  // r (m)
  double distance = 0;    // d = sqrt(r^2 + H^2) (m)
  double elevation = 0;   // theta = atan2(H, r) (rad), well conditioned up to pi/2
};

LinkGeometry link_geometry(const Vec3& uav, const Point2& ground);

double distance(const Vec3& a, const Vec3& b);
double horizontal_distance(const Vec3& a, const Vec3& b);

}  // namespace isac::model
