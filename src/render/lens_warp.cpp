#include "render/lens_warp.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace zt::render {

PinholeIntrinsics pinholeFor(const Lens& lens, double density) {
  const LensDef& d = lens.def();
  if (d.model == LensModel::Pinhole) {
    const int w = static_cast<int>(std::lround(d.width * density));
    const int h = static_cast<int>(std::lround(d.height * density));
    return {w, h, lens.fx() * density, lens.fy() * density, w / 2.0, h / 2.0};
  }
  if (lens.maxFieldAngle() > kMaxWarpFieldAngle)
    throw std::invalid_argument("lens sees " + std::to_string(lens.maxFieldAngle() * 180 / M_PI) +
                                " deg off axis; the renderer covers at most 75 deg");
  // The extreme tangents lie on the image border (they grow monotonically outwards).
  double tx = 0.0, ty = 0.0;
  const int steps = 64;
  for (int k = 0; k <= steps; ++k) {
    const double fxk = d.width * k / double(steps), fyk = d.height * k / double(steps);
    for (const Vec3& r : {lens.unproject(fxk, 0.0), lens.unproject(fxk, d.height),
                          lens.unproject(0.0, fyk), lens.unproject(d.width, fyk)}) {
      tx = std::max(tx, std::abs(r.x() / r.z()));
      ty = std::max(ty, std::abs(r.y() / r.z()));
    }
  }
  const double f = lens.fx() * density;  // px per rad at the centre = px per unit tan there
  const int w = 2 * (static_cast<int>(std::ceil(tx * f)) + 2);
  const int h = 2 * (static_cast<int>(std::ceil(ty * f)) + 2);
  return {w, h, f, f, w / 2.0, h / 2.0};
}

WarpTable warpTable(const Lens& lens, int sub, const PinholeIntrinsics& p) {
  LensDef fine_def = lens.def();
  fine_def.width *= sub;
  fine_def.height *= sub;
  const Lens fine(fine_def);
  WarpTable t;
  t.width = fine_def.width;
  t.height = fine_def.height;
  const std::size_t n = static_cast<std::size_t>(t.width) * static_cast<std::size_t>(t.height);
  t.index.resize(n);
  t.wx.resize(n);
  t.wy.resize(n);
  for (int y = 0; y < t.height; ++y)
    for (int x = 0; x < t.width; ++x) {
      const Vec3 r = fine.unproject(x + 0.5, y + 0.5);
      // Continuous source position, shifted so that integer values are pixel centres.
      const double u = p.fx * r.x() / r.z() + p.cx - 0.5;
      const double v = p.fy * r.y() / r.z() + p.cy - 0.5;
      const double u0 = std::clamp(std::floor(u), 0.0, p.width - 2.0);
      const double v0 = std::clamp(std::floor(v), 0.0, p.height - 2.0);
      const std::size_t i = static_cast<std::size_t>(y) * t.width + x;
      t.index[i] = static_cast<std::int32_t>(v0) * p.width + static_cast<std::int32_t>(u0);
      t.wx[i] = static_cast<std::uint8_t>(std::clamp(std::lround((u - u0) * 256.0), 0L, 255L));
      t.wy[i] = static_cast<std::uint8_t>(std::clamp(std::lround((v - v0) * 256.0), 0L, 255L));
    }
  return t;
}

ImageRgba8 warpBilinear(const std::vector<std::uint8_t>& src, const PinholeIntrinsics& p,
                        const WarpTable& t) {
  ImageRgba8 out;
  out.width = t.width;
  out.height = t.height;
  out.rgba.resize(t.index.size() * 4);
  const std::size_t row = static_cast<std::size_t>(p.width) * 4;
  for (std::size_t i = 0; i < t.index.size(); ++i) {
    const std::uint8_t* a = &src[static_cast<std::size_t>(t.index[i]) * 4];
    const std::uint8_t* c = a + row;
    const std::uint32_t wx = t.wx[i], wy = t.wy[i];
    for (int k = 0; k < 4; ++k) {
      const std::uint32_t top = a[k] * (256 - wx) + a[k + 4] * wx;
      const std::uint32_t bottom = c[k] * (256 - wx) + c[k + 4] * wx;
      out.rgba[i * 4 + k] =
          static_cast<std::uint8_t>((top * (256 - wy) + bottom * wy + 32768) >> 16);
    }
  }
  return out;
}

std::vector<std::uint32_t> warpNearest(const std::vector<std::uint32_t>& src,
                                       const PinholeIntrinsics& p, const WarpTable& t) {
  std::vector<std::uint32_t> out(t.index.size());
  for (std::size_t i = 0; i < t.index.size(); ++i) {
    const std::size_t right = t.wx[i] >= 128 ? 1 : 0;
    const std::size_t down = t.wy[i] >= 128 ? static_cast<std::size_t>(p.width) : 0;
    out[i] = src[static_cast<std::size_t>(t.index[i]) + right + down];
  }
  return out;
}

ImageRgba8 averageDown(const ImageRgba8& img, int factor) {
  if (factor == 1) return img;
  ImageRgba8 out;
  out.width = img.width / factor;
  out.height = img.height / factor;
  out.rgba.assign(static_cast<std::size_t>(out.width) * out.height * 4, 0);
  const int n = factor * factor;
  if (factor == 2) {  // the 640 x 400 sensor mode: the same sums, row pointers instead of indices
    const std::size_t in_row = static_cast<std::size_t>(img.width) * 4;
    std::uint8_t* o = out.rgba.data();
    for (int y = 0; y < out.height; ++y) {
      const std::uint8_t* r0 = img.rgba.data() + 2 * static_cast<std::size_t>(y) * in_row;
      const std::uint8_t* r1 = r0 + in_row;
      for (int x = 0; x < out.width * 4; x += 4, o += 4) {
        const int i = 2 * x;
        for (int k = 0; k < 4; ++k)
          o[k] = static_cast<std::uint8_t>(
              (r0[i + k] + r0[i + 4 + k] + r1[i + k] + r1[i + 4 + k] + 2) / 4);
      }
    }
    return out;
  }
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x)
      for (int k = 0; k < 4; ++k) {
        int sum = 0;
        for (int dy = 0; dy < factor; ++dy)
          for (int dx = 0; dx < factor; ++dx)
            sum += img.rgba[((static_cast<std::size_t>(y) * factor + dy) * img.width +
                             static_cast<std::size_t>(x) * factor + dx) *
                                4 +
                            k];
        out.rgba[(static_cast<std::size_t>(y) * out.width + x) * 4 + k] =
            static_cast<std::uint8_t>((sum + n / 2) / n);
      }
  return out;
}

}  // namespace zt::render
