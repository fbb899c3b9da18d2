#pragma once
// The Pixy's lens: camera-frame directions <-> image pixels. One model serves the renderer (which
// warps a pinhole render through it), the geometric Pixy (which projects puck and marker geometry)
// and the range estimate a robot makes from a block's image position.
// Camera frame = the URDF's `pixy_optical` frame: z along the viewing direction, x image right,
// y image down (OpenCV). Pixels as core/image.hpp: (0, 0) is the top-left corner of the image, a
// pixel (i, j) covers [i, i + 1) x [j, j + 1), the principal point is the image centre.
#include <optional>
#include <string>

#include "core/pose.hpp"

namespace zt {

enum class LensModel {
  Pinhole,      // stock lens: rectilinear, fx from h_fov, fy from v_fov (75 x 47 deg, Pixy spec)
  Equidistant,  // wide-angle lens: r = f * theta, square pixels, f from h_fov (fisheye)
};

struct LensDef {
  LensModel model = LensModel::Equidistant;
  // rad, full horizontal field of view across the image width. Default 110 deg: the robots'
  // wide-angle lens, equidistant fisheye (docs/hardware.md §8, §15, EST).
  double h_fov = 1.9198621771937625;
  // rad, full vertical field of view (Pinhole only; Equidistant derives it from square pixels:
  // 200 / 320 x 110 deg = 68.75 deg). Stock lens 47 deg (docs/hardware.md §8).
  double v_fov = 0.8203047484373349;
  int width = 320;   // px, Pixy block space
  int height = 200;  // px

  // The stock lens: Pinhole 75 deg x 47 deg.
  static LensDef stock();
};

struct LensPixel {
  double x = 0.0;  // px, continuous, 0 = left edge
  double y = 0.0;  // px, continuous, 0 = top edge
};

// Largest angle off the optical axis (rad, 75 deg) that the OSMesa renderer covers with its single
// pinhole render and warp (render/lens_warp.hpp): the 110 deg default fisheye sees 64.9 deg in its
// corners.
inline constexpr double kMaxRenderedFieldAngle = 1.3089969389957472;

class Lens {
 public:
  explicit Lens(const LensDef& def);  // def must be valid (see validate)

  // "" when the definition is usable, else what is wrong with it (for InputError's expected text).
  static std::string validate(const LensDef& def);
  // "" when the renderer can draw this (valid) lens, else the one-line reason: an equidistant lens
  // seeing more than kMaxRenderedFieldAngle off axis.
  static std::string renderable(const LensDef& def);

  // Where a camera-frame direction lands (any length > 0). nullopt when it is behind the lens
  // (pinhole: z <= 0; equidistant: more than 90 deg off the optical axis) or
  // outside the image.
  std::optional<LensPixel> project(const Vec3& dir_camera) const;
  // As project, but without clipping to the image (still nullopt behind the lens).
  std::optional<LensPixel> projectUnclipped(const Vec3& dir_camera) const;
  // Unit camera-frame direction of the ray through a (continuous) pixel position.
  Vec3 unproject(double px, double py) const;

  const LensDef& def() const { return def_; }
  double fx() const { return fx_; }  // px per unit tan (pinhole) or px per rad (equidistant)
  double fy() const { return fy_; }
  // Largest angle off the optical axis any pixel of the image sees (rad): the image corners.
  double maxFieldAngle() const;

 private:
  LensDef def_;
  double fx_ = 0.0;
  double fy_ = 0.0;
  double cx_ = 0.0;
  double cy_ = 0.0;
};

}  // namespace zt
