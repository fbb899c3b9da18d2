#include "sensors/phototransistor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "core/error.hpp"
#include "description/world_loader.hpp"
#include "sensors/png_writer.hpp"

namespace zt::sensors {
namespace {

namespace fs = std::filesystem;
using zt::testing::writePng;

// The description fixtures' minimal world with the shipped TV, Zumo (sensor frames z down) and
// puck.
desc::WorldDescription world(std::vector<desc::Override> extra = {}) {
  const fs::path root = ZT_SOURCE_ROOT;
  std::vector<desc::Override> o{{"arena.tv", (root / "urdf/lg_75uk6190.urdf").string()},
                                {"robots.urdf", (root / "urdf/zumo32u4.urdf").string()},
                                {"pucks.urdf", (root / "urdf/lego_4x4_brick.urdf").string()}};
  o.insert(o.end(), extra.begin(), extra.end());
  return desc::loadWorld(fs::path(ZT_TEST_DATA) / "description/worlds/minimal.yaml", o);
}

desc::Override field(const fs::path& png) {
  return {"arena.field", png.string()};
}

// A sensor frame at (x, y, z) in the arena, looking straight down at the screen.
Iso3 downAt(double x, double y, double z = 0.0035) {
  Iso3 p = Iso3::Identity();
  p.translation() = Vec3(x, y, z);
  p.linear() = Eigen::AngleAxisd(std::numbers::pi, Vec3::UnitX()).toRotationMatrix();
  return p;
}

// Noise-free raw reading (us) of a sensor at `pose` on an empty screen.
std::uint16_t rawAt(const desc::WorldDescription& w, const phys::PhysicsWorld& physics,
                    const Iso3& pose) {
  const TvScreen screen(w.arena);
  const auto& def = w.robots.phototransistors;
  const double e =
      illuminance(physics, screen, pose, coneDirections(def.half_angle, def.rays), def.half_angle);
  return toMicros(dischargeTime(e, def));
}

TEST(Phototransistor, TheRayPatternIsFixedCosineWeightedAndInsideTheCone) {
  const auto a = coneDirections(1.0, 16);
  const auto b = coneDirections(1.0, 16);
  ASSERT_EQ(a.size(), 16u);
  double mean_sin2 = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k], b[k]);
    EXPECT_NEAR(a[k].norm(), 1.0, 1e-12);
    EXPECT_GE(a[k].z(), std::cos(1.0) - 1e-12);
    mean_sin2 += 1.0 - a[k].z() * a[k].z();
  }
  // Uniform in sin^2 over [0, sin^2(half angle)]: the mean is half the top.
  EXPECT_NEAR(mean_sin2 / 16, 0.5 * std::sin(1.0) * std::sin(1.0), 1e-12);
}

TEST(Phototransistor, AWhiteScreenReadsTheCalibratedMinimumAndAFieldValueOfOne) {
  const auto w = world();  // no field image: uniformly white
  phys::PhysicsWorld physics(w.physics, w.arena.body);
  const LineCalibration cal = calibrationFor(TvScreen(w.arena), w.robots.phototransistors);
  // E = pi * 300 * sin^2(60 deg) = 707 lx; I = 0.2 uA/lx * E = 141 uA; t = 7.7 nC / I = 54 us.
  EXPECT_EQ(cal.min, 54);
  EXPECT_EQ(cal.max, 2000);  // black (0.3 cd/m^2) times out
  const std::uint16_t raw = rawAt(w, physics, downAt(0.8, 0.4));
  EXPECT_EQ(raw, cal.min);
  EXPECT_DOUBLE_EQ(fieldValue(raw, cal), 1.0);
}

TEST(Phototransistor, OverBlackTheRawReadingIsTheTimeoutAndTheFieldValueZero) {
  // Left half black, right half white.
  const auto png = writePng("half.png", 16, 4, [](int c, int) { return c < 8 ? 0 : 255; });
  const auto w = world({field(png)});
  phys::PhysicsWorld physics(w.physics, w.arena.body);
  const LineCalibration cal = calibrationFor(TvScreen(w.arena), w.robots.phototransistors);
  const std::uint16_t black = rawAt(w, physics, downAt(0.3, 0.4));
  EXPECT_EQ(black, 2000);
  EXPECT_DOUBLE_EQ(fieldValue(black, cal), 0.0);
  EXPECT_GT(fieldValue(rawAt(w, physics, downAt(1.3, 0.4)), cal), 0.99);
}

TEST(Phototransistor, OverALeftToRightGreyGradientTheFieldValueGrowsWithX) {
  const auto png = writePng(
      "gradient.png", 256, 4, [](int c, int) { return c; }, true);
  const auto w = world({field(png)});
  ASSERT_EQ(w.arena.field_image.width, 256);
  EXPECT_EQ(w.arena.field_image.at(200, 3).r, 200);  // 8-bit grey read back unchanged
  phys::PhysicsWorld physics(w.physics, w.arena.body);
  const LineCalibration cal = calibrationFor(TvScreen(w.arena), w.robots.phototransistors);
  double previous = -1.0;
  for (int i = 1; i <= 9; ++i) {
    const double v = fieldValue(rawAt(w, physics, downAt(w.arena.width * i / 10.0, 0.4)), cal);
    EXPECT_GE(v, previous) << "x = " << i << "/10";
    if (i >= 5) {  // below ~40 % grey the read times out
      EXPECT_GT(v, previous) << "x = " << i << "/10";
    }
    previous = v;
  }
  EXPECT_GT(previous, 0.95);
}

TEST(Phototransistor, TheImageIsShownWithItsBottomRowAtTheArenaOrigin) {
  // Top half of the image black, bottom half white: low y is white.
  const auto png = writePng("rows.png", 4, 16, [](int, int r) { return r < 8 ? 0 : 255; });
  const auto w = world({field(png)});
  const TvScreen screen(w.arena);
  EXPECT_DOUBLE_EQ(screen.luminance(0.5, 0.1), w.arena.peak_luminance);
  EXPECT_DOUBLE_EQ(screen.luminance(0.5, w.arena.height - 0.1), w.arena.black_luminance);
}

TEST(Phototransistor, APuckUnderTheSensorChangesItsRawReading) {
  const auto w = world();
  phys::PhysicsWorld empty(w.physics, w.arena.body);
  phys::PhysicsWorld with_puck(w.physics, w.arena.body);
  with_puck.addPuck(w.pucks.body, Pose2{0.8, 0.4, 0.0});
  const Iso3 above = downAt(0.8, 0.4, 0.012);  // above the brick's studs
  const std::uint16_t clear = rawAt(w, empty, above);
  const std::uint16_t covered = rawAt(w, with_puck, above);
  EXPECT_EQ(clear, 54);
  EXPECT_EQ(covered, 2000);  // every ray in the cone ends on the brick
}

std::vector<FieldReading> readings(const desc::WorldDescription& w, int robot,
                                   const std::vector<Pose2>& poses) {
  phys::PhysicsWorld physics(w.physics, w.arena.body);
  for (int i = 0; i <= robot; ++i)
    physics.addRobot(w.robots.body, w.robots.drive, Pose2{0.2 + 0.2 * i, 0.2, 0});
  const TvScreen screen(w.arena);
  Phototransistors sensors(w, robot);
  std::vector<FieldReading> out;
  for (const Pose2& p : poses) {
    Iso3 pose = Iso3::Identity();
    pose.translation() = Vec3(p.x, p.y, 0.0);
    pose.linear() = Eigen::AngleAxisd(p.yaw, Vec3::UnitZ()).toRotationMatrix();
    out.push_back(sensors.read(physics, screen, pose));
  }
  return out;
}

TEST(Phototransistor, TheOuterSensorsLagByExactlyTheQueueLength) {
  const auto png = writePng("half2.png", 16, 4, [](int c, int) { return c < 8 ? 0 : 255; });
  const int n = 4;
  const auto w = world({field(png),
                        {"robots.phototransistors.noise", "0"},
                        {"robots.phototransistors.queue_length", std::to_string(n)}});
  std::vector<Pose2> poses(3, Pose2{1.2, 0.5, 0.0});  // over white
  poses.resize(12, Pose2{0.4, 0.5, 0.0});             // then over black from tick 3
  const auto r = readings(w, 0, poses);
  for (std::size_t k = 0; k < r.size(); ++k) {
    const bool black_now = k >= 3;
    const bool black_queued = k >= 3 + n;
    EXPECT_FLOAT_EQ(r[k].centre, black_now ? 0.0f : 1.0f) << k;
    EXPECT_FLOAT_EQ(r[k].left, black_queued ? 0.0f : 1.0f) << k;
    EXPECT_FLOAT_EQ(r[k].right, black_queued ? 0.0f : 1.0f) << k;
    EXPECT_FLOAT_EQ(r[k].right_now, black_now ? 0.0f : 1.0f) << k;  // the same sensor, unqueued
    EXPECT_EQ(r[k].raw[0], black_now ? 2000 : 54) << k;
  }
}

TEST(Phototransistor, NoiseStreamsAreReproducibleBySeedAndDifferAcrossRobots) {
  const std::vector<Pose2> poses(8, Pose2{0.8, 0.5, 0.3});
  const auto raws = [&](const desc::WorldDescription& w, int robot) {
    std::vector<std::array<std::uint16_t, 4>> out;
    for (const FieldReading& f : readings(w, robot, poses)) out.push_back(f.raw);
    return out;
  };
  const auto w = world();
  const auto a = raws(w, 0);
  EXPECT_EQ(a, raws(world(), 0));
  EXPECT_NE(a, raws(w, 1));
  EXPECT_NE(a, raws(world({{"trial.seed", "2"}}), 0));
  bool varies = false;
  for (const auto& raw : a) varies = varies || raw != a.front();
  EXPECT_TRUE(varies);  // 5 us of noise on a 54 us reading
  EXPECT_NE(a.front()[0], a.front()[1]);
}

template <class F>
InputError inputError(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "expected a zt::InputError";
  return InputError("", "", "");
}

TEST(Phototransistor, AnUnreadableFieldImageIsBadInputNamingArenaField) {
  const auto missing = zt::testing::tempDir() / "no_such.png";
  const InputError e = inputError([&] { world({field(missing)}); });
  EXPECT_EQ(e.field(), "arena.field");
  EXPECT_EQ(e.file(), missing.string());
  EXPECT_TRUE(e.expected().starts_with("a readable PNG image (")) << e.expected();
  const auto text = zt::testing::tempDir() / "not_a.png";
  { std::ofstream(text) << "not a png\n"; }
  const InputError f = inputError([&] { world({field(text)}); });
  EXPECT_EQ(f.field(), "arena.field");
  EXPECT_EQ(f.file(), text.string());
}

TEST(Phototransistor, ASensorFrameTheRobotUrdfLacksIsRejected) {
  const InputError e = inputError([] {
    world({{"robots.phototransistors.sensors",
            "[line_sensor_dn1, line_sensor_dn2, no_such_frame, line_sensor_dn5]"}});
  });
  EXPECT_EQ(e.field(), "robots.phototransistors.sensors");
  EXPECT_NE(e.expected().find("no_such_frame"), std::string::npos) << e.expected();
  const InputError three = inputError([] {
    world({{"robots.phototransistors.sensors",
            "[line_sensor_dn1, line_sensor_dn2, line_sensor_dn5]"}});
  });
  EXPECT_EQ(three.field(), "robots.phototransistors.sensors");
}

}  // namespace
}  // namespace zt::sensors
