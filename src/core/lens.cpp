#include "core/lens.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace zt {

LensDef LensDef::stock() {
  LensDef d;
  d.model = LensModel::Pinhole;
  d.h_fov = 75.0 * std::numbers::pi / 180.0;
  d.v_fov = 47.0 * std::numbers::pi / 180.0;
  return d;
}

std::string Lens::validate(const LensDef& def) {
  if (def.width <= 0 || def.height <= 0) return "a positive image width and height in pixels";
  if (def.model == LensModel::Pinhole) {
    if (!(def.h_fov > 0 && def.h_fov < std::numbers::pi) ||
        !(def.v_fov > 0 && def.v_fov < std::numbers::pi))
      return "pinhole fields of view between 0 and 180 degrees (exclusive), in radians";
    return "";
  }
  if (!(def.h_fov > 0 && def.h_fov < std::numbers::pi))
    return "an equidistant horizontal field of view between 0 and 180 degrees (exclusive), in "
           "radians";
  // The image corners must stay in front of the lens (theta < 90 deg).
  const double f = def.width / def.h_fov;
  const double corner = std::hypot(def.width / 2.0, def.height / 2.0) / f;
  if (corner >= std::numbers::pi / 2)
    return "an equidistant field of view whose image corners lie less than 90 degrees off axis";
  return "";
}

Lens::Lens(const LensDef& def) : def_(def) {
  cx_ = def.width / 2.0;
  cy_ = def.height / 2.0;
  if (def.model == LensModel::Pinhole) {
    fx_ = cx_ / std::tan(def.h_fov / 2);
    fy_ = cy_ / std::tan(def.v_fov / 2);
  } else {
    fx_ = def.width / def.h_fov;
    fy_ = fx_;
  }
}

std::optional<LensPixel> Lens::projectUnclipped(const Vec3& d) const {
  if (def_.model == LensModel::Pinhole) {
    if (d.z() <= 0) return std::nullopt;
    return LensPixel{cx_ + fx_ * d.x() / d.z(), cy_ + fy_ * d.y() / d.z()};
  }
  const double rxy = std::hypot(d.x(), d.y());
  const double theta = std::atan2(rxy, d.z());
  if (theta >= std::numbers::pi / 2) return std::nullopt;
  if (rxy == 0.0) return LensPixel{cx_, cy_};
  const double r = fx_ * theta;
  return LensPixel{cx_ + r * d.x() / rxy, cy_ + r * d.y() / rxy};
}

std::optional<LensPixel> Lens::project(const Vec3& d) const {
  const auto p = projectUnclipped(d);
  if (!p || p->x < 0 || p->y < 0 || p->x >= def_.width || p->y >= def_.height) return std::nullopt;
  return p;
}

Vec3 Lens::unproject(double px, double py) const {
  const double u = (px - cx_) / fx_;
  const double v = (py - cy_) / fy_;
  if (def_.model == LensModel::Pinhole) return Vec3(u, v, 1.0).normalized();
  const double theta = std::hypot(u, v);
  if (theta == 0.0) return Vec3(0, 0, 1);
  const double s = std::sin(theta) / theta;
  return Vec3(u * s, v * s, std::cos(theta));
}

double Lens::maxFieldAngle() const {
  const Vec3 corner = unproject(0.0, 0.0);
  return std::acos(std::clamp(corner.z(), -1.0, 1.0));
}

std::string Lens::renderable(const LensDef& def) {
  if (def.model != LensModel::Equidistant) return "";
  const double angle = Lens(def).maxFieldAngle();
  if (angle <= kMaxRenderedFieldAngle) return "";
  char text[160];
  std::snprintf(
      text, sizeof text,
      "a lens the renderer covers: at most 75 deg off axis in the image corners (this one "
      "sees %.1f deg; narrow h_fov)",
      angle * 180.0 / std::numbers::pi);
  return text;
}

}  // namespace zt
