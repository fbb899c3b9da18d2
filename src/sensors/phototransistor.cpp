#include "sensors/phototransistor.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/arena_image.hpp"

namespace zt::sensors {
namespace {

// m: a ray's obstruction test stops this far above the screen plane, so the screen is never the
// hit.
constexpr double kScreenClearance = 2e-4;

std::array<Iso3, 4> sensorFrames(const desc::WorldDescription& world) {
  std::array<Iso3, 4> frames;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const desc::Frame* f = world.robots.body.findFrame(world.robots.phototransistors.sensors.at(k));
    frames[k] = f != nullptr ? f->pose : Iso3::Identity();  // the loader checked the names
  }
  return frames;
}

std::array<Rng, 4> noiseStreams(const desc::WorldDescription& world, int robot) {
  const auto seed = [&](std::size_t k) {
    return deriveSeed(world.trial.seed, world.trial.index, robot,
                      "phototransistor_" + world.robots.phototransistors.sensors.at(k));
  };
  return {Rng(seed(0)), Rng(seed(1)), Rng(seed(2)), Rng(seed(3))};
}

// The value queue_length pushes ago, or the oldest kept until then.
float delayed(std::deque<float>& queue, float value, int length) {
  queue.push_back(value);
  while (static_cast<int>(queue.size()) > length + 1) queue.pop_front();
  return queue.front();
}

// Where the ray (o, d), headed down, stops its obstruction test: kScreenClearance above the screen.
Vec3 stopAboveScreen(const Vec3& o, const Vec3& d) {
  return o + d * ((o.z() - kScreenClearance) / -d.z());
}

}  // namespace

TvScreen::TvScreen(const desc::ArenaDef& arena)
    : image_(arena.field_image.width > 0 && arena.field_image.height > 0 ? &arena.field_image
                                                                         : nullptr),
      width_(arena.width),
      height_(arena.height),
      peak_(arena.peak_luminance),
      black_(arena.black_luminance),
      blemish_(arena.blemish) {
  for (std::size_t sum = 0; sum < by_rgb_sum_.size(); ++sum) {
    const double grey = static_cast<double>(sum) / 3.0 / 255.0;
    by_rgb_sum_[sum] = black_ + (peak_ - black_) * std::pow(grey, arena.gamma);
  }
}

double TvScreen::luminance(double x, double y) const {
  if (!(x >= 0.0 && x <= width_ && y >= 0.0 && y <= height_)) return 0.0;
  if (blemish_.radius > 0.0 && std::hypot(x - blemish_.x, y - blemish_.y) < blemish_.radius)
    return by_rgb_sum_[3 * static_cast<std::size_t>(blemish_.grey)];
  if (image_ == nullptr) return peak_;
  const PixelPos p = arenaToPixel(x, y, width_, height_, image_->width, image_->height);
  const int i = std::clamp(static_cast<int>(std::floor(p.x)), 0, image_->width - 1);
  const int j = std::clamp(static_cast<int>(std::floor(p.y)), 0, image_->height - 1);
  const Rgba8 c = image_->at(i, j);
  return by_rgb_sum_[static_cast<std::size_t>(c.r) + c.g + c.b];
}

std::vector<Vec3> coneDirections(double half_angle, int rays) {
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  const double s_max = std::sin(half_angle);
  std::vector<Vec3> dirs;
  dirs.reserve(static_cast<std::size_t>(std::max(rays, 0)));
  for (int k = 0; k < rays; ++k) {
    const double s = s_max * std::sqrt((k + 0.5) / rays);  // uniform in sin^2: cosine-weighted
    const double phi = golden * k;
    dirs.emplace_back(s * std::cos(phi), s * std::sin(phi), std::sqrt(1.0 - s * s));
  }
  return dirs;
}

double illuminance(const phys::PhysicsWorld& world, const TvScreen& screen, const Iso3& sensor,
                   const std::vector<Vec3>& directions, double half_angle,
                   std::optional<int> skip_robot) {
  if (directions.empty()) return 0.0;
  const Vec3 o = sensor.translation();
  // Rays are cast only against the bodies whose boxes reach into the cone's footprint. The skirt
  // keeps pucks out from under a robot, so most reads find none and cast no ray; about one in
  // four in the OC2 trial finds one (mostly the bounding square of a touching robot's skirt).
  const double reach = o.z() * std::tan(half_angle);
  const std::vector<int> near = world.bodiesNear(
      Vec3(o.x() - reach, o.y() - reach, kScreenClearance),
      Vec3(o.x() + reach, o.y() + reach, std::max(o.z(), kScreenClearance)), skip_robot);
  double sum = 0.0;
  for (const Vec3& local : directions) {
    const Vec3 d = sensor.linear() * local;
    if (o.z() <= kScreenClearance || d.z() >= 0.0) continue;  // looks away from the screen
    const Vec3 on_screen = o + d * (o.z() / -d.z());
    const double luminance = screen.luminance(on_screen.x(), on_screen.y());
    // A ray that meets the screen where it gives no light (the bezel) adds nothing whether it is
    // blocked or not (the sum is never -0), so its obstruction test, the costly part, is skipped.
    if (luminance == 0.0) continue;
    if (!near.empty() && world.rayHitsAny(near, o, stopAboveScreen(o, d))) continue;
    sum += luminance;
  }
  const double s = std::sin(half_angle);
  return std::numbers::pi * (sum / static_cast<double>(directions.size())) * s * s;
}

double dischargeTime(double illuminance, const desc::PhototransistorDef& def) {
  const double current = def.responsivity * illuminance;
  if (!(current > 0.0)) return def.timeout;
  return std::min(def.timeout, def.capacitance * def.voltage_swing / current);
}

std::uint16_t toMicros(double seconds) {
  return static_cast<std::uint16_t>(std::clamp(std::lround(seconds * 1e6), 0L, 65535L));
}

LineCalibration calibrationFor(const TvScreen& screen, const desc::PhototransistorDef& def) {
  const double s = std::sin(def.half_angle);
  const double cone = std::numbers::pi * s * s;
  return LineCalibration{toMicros(dischargeTime(cone * screen.white(), def)),
                         toMicros(dischargeTime(cone * screen.black(), def))};
}

std::uint16_t readCalibrated(std::uint16_t raw, const LineCalibration& cal) {
  // QTRSensors::readCalibrated: integer arithmetic, a sensor with max <= min reads 0.
  const long denominator = static_cast<long>(cal.max) - static_cast<long>(cal.min);
  if (denominator <= 0) return 0;
  const long value = (static_cast<long>(raw) - static_cast<long>(cal.min)) * 1000 / denominator;
  return static_cast<std::uint16_t>(std::clamp(value, 0L, 1000L));
}

double fieldValue(std::uint16_t raw, const LineCalibration& cal) {
  return 1.0 - readCalibrated(raw, cal) / 1000.0;
}

Phototransistors::Phototransistors(const desc::WorldDescription& world, int robot)
    : def_(world.robots.phototransistors),
      robot_(robot),
      in_body_(sensorFrames(world)),
      noise_(noiseStreams(world, robot)),
      directions_(coneDirections(def_.half_angle, def_.rays)),
      cal_(calibrationFor(TvScreen(world.arena), def_)) {}

FieldReading Phototransistors::read(const phys::PhysicsWorld& world, const TvScreen& screen,
                                    const Iso3& robot_pose) {
  FieldReading r;
  std::array<double, 4> value{};
  for (std::size_t k = 0; k < 4; ++k) {
    const double e =
        illuminance(world, screen, robot_pose * in_body_[k], directions_, def_.half_angle, robot_);
    const double t =
        std::clamp(dischargeTime(e, def_) + def_.noise * noise_[k].normal(), 0.0, def_.timeout);
    r.raw[k] = toMicros(t);
    value[k] = fieldValue(r.raw[k], cal_);
  }
  r.centre = static_cast<float>(0.5 * (value[1] + value[2]));
  r.left = delayed(left_queue_, static_cast<float>(value[0]), def_.queue_length);
  r.right = delayed(right_queue_, static_cast<float>(value[3]), def_.queue_length);
  r.right_now = static_cast<float>(value[3]);
  return r;
}

}  // namespace zt::sensors
