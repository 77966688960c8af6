#include "engine/model/geometry.hpp"

#include <cmath>

namespace isac::model {

LinkGeometry link_geometry(const Vec3& uav, const Point2& ground) {
  LinkGeometry g;
  g.horizontal = std::hypot(uav.x - ground.x, uav.y - ground.y);
  g.distance = std::hypot(g.horizontal, uav.z);
  g.elevation = std::atan2(uav.z, g.horizontal);
  return g;
}

double distance(const Vec3& a, const Vec3& b) {
  return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) +
                   (a.z - b.z) * (a.z - b.z));
}

double horizontal_distance(const Vec3& a, const Vec3& b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

}  // namespace isac::model
