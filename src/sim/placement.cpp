#include "sim/placement.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "core/error.hpp"
#include "core/geometry.hpp"

namespace zt::sim {
namespace {

constexpr double kGap = 0.005;   // m, free space kept between placed bodies
constexpr int kAttempts = 5000;  // random tries per body before giving up

void addShapeOutline(const desc::CollisionShape& s, std::vector<Eigen::Vector2d>& out) {
  const auto add = [&](const Vec3& local) {
    const Vec3 p = s.pose * local;
    out.emplace_back(p.x(), p.y());
  };
  switch (s.kind) {
    case desc::ShapeKind::Box:
      for (int i = 0; i < 8; ++i) {
        add(Vec3((i & 1 ? 0.5 : -0.5) * s.box_size.x(), (i & 2 ? 0.5 : -0.5) * s.box_size.y(),
                 (i & 4 ? 0.5 : -0.5) * s.box_size.z()));
      }
      break;
    case desc::ShapeKind::Sphere:
    case desc::ShapeKind::Cylinder:
      for (int i = 0; i < 16; ++i) {
        const double a = 2 * std::numbers::pi * i / 16.0;
        const double r = s.radius / std::cos(std::numbers::pi / 16.0);  // circumscribed
        for (double z : {-0.5 * s.length, 0.5 * s.length})
          add(Vec3(r * std::cos(a), r * std::sin(a), z));
      }
      break;
    case desc::ShapeKind::ConvexHull:
      for (const Vec3& p : s.hull_points) add(p);
      break;
  }
}

bool insideScreen(const Polygon& poly, double w, double h, double margin) {
  return std::all_of(poly.begin(), poly.end(), [&](const Eigen::Vector2d& p) {
    return p.x() >= margin && p.x() <= w - margin && p.y() >= margin && p.y() <= h - margin;
  });
}

// A placed footprint with its bounding circle, so most pairs are rejected without the SAT test.
struct Occupied {
  Polygon poly;
  Eigen::Vector2d centre;
  double radius;
};

Occupied occupiedBy(Polygon poly) {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (const auto& v : poly) centre += v;
  centre /= static_cast<double>(poly.size());
  double radius = 0;
  for (const auto& v : poly) radius = std::max(radius, (v - centre).norm());
  return {std::move(poly), centre, radius};
}

struct Placer {
  const desc::WorldDescription& world;
  std::vector<Occupied> occupied;

  bool fits(const Polygon& poly) const {
    const Occupied o = occupiedBy(poly);
    return std::none_of(occupied.begin(), occupied.end(), [&](const Occupied& other) {
      return (o.centre - other.centre).norm() < o.radius + other.radius + kGap &&
             overlap(poly, other.poly, kGap);
    });
  }

  void given(const std::vector<Pose2>& poses, const Polygon& shape, const std::string& key) {
    for (std::size_t i = 0; i < poses.size(); ++i) {
      const Polygon poly = placed(shape, poses[i]);
      const std::string field = key + "[" + std::to_string(i) + "]";
      if (!insideScreen(poly, world.arena.width, world.arena.height, 0.0)) {
        throw InputError(world.file, field, "a pose whose footprint lies on the screen");
      }
      if (!fits(poly)) throw InputError(world.file, field, "a pose that overlaps no other body");
      occupied.push_back(occupiedBy(poly));
    }
  }

  std::vector<Pose2> random(int count, const Polygon& shape, double margin, Rng& rng,
                            const std::string& key) {
    std::vector<Pose2> poses;
    for (int i = 0; i < count; ++i) {
      bool done = false;
      for (int attempt = 0; attempt < kAttempts && !done; ++attempt) {
        const Pose2 pose{rng.uniform(margin, world.arena.width - margin),
                         rng.uniform(margin, world.arena.height - margin),
                         rng.uniform(-std::numbers::pi, std::numbers::pi)};
        const Polygon poly = placed(shape, pose);
        if (!insideScreen(poly, world.arena.width, world.arena.height, margin) || !fits(poly))
          continue;
        occupied.push_back(occupiedBy(poly));
        poses.push_back(pose);
        done = true;
      }
      if (!done) {
        throw InputError(world.file, key,
                         "a count that fits on the screen (placed " + std::to_string(i) + " of " +
                             std::to_string(count) + " without overlap)");
      }
    }
    return poses;
  }
};

}  // namespace

Polygon footprint(const desc::BodyDescription& body) {
  std::vector<Eigen::Vector2d> pts;
  for (const auto& s : body.shapes) addShapeOutline(s, pts);
  return convexHull(std::move(pts));
}

Polygon placed(const Polygon& fp, const Pose2& pose) {
  const Eigen::Rotation2Dd rot(pose.yaw);
  Polygon out;
  out.reserve(fp.size());
  for (const auto& p : fp) out.push_back(rot * p + Eigen::Vector2d(pose.x, pose.y));
  return out;
}

bool overlap(const Polygon& a, const Polygon& b, double gap) {
  // Separating-axis test over both polygons' edge normals.
  for (const Polygon* poly : {&a, &b}) {
    for (std::size_t i = 0; i < poly->size(); ++i) {
      const Eigen::Vector2d e = (*poly)[(i + 1) % poly->size()] - (*poly)[i];
      const Eigen::Vector2d n = Eigen::Vector2d(e.y(), -e.x()).normalized();
      double a_min = INFINITY, a_max = -INFINITY, b_min = INFINITY, b_max = -INFINITY;
      for (const auto& p : a) a_min = std::min(a_min, n.dot(p)), a_max = std::max(a_max, n.dot(p));
      for (const auto& p : b) b_min = std::min(b_min, n.dot(p)), b_max = std::max(b_max, n.dot(p));
      if (a_max + gap <= b_min || b_max + gap <= a_min) return false;
    }
  }
  return true;
}

Placement placeBodies(const desc::WorldDescription& world) {
  Placer placer{world, {}};
  Rng rng(deriveSeed(world.trial.seed, world.trial.index, kNoRobot, "placement"));
  const Polygon robot = footprint(world.robots.body);
  const Polygon puck = footprint(world.pucks.body);
  Placement out;
  // Given poses first, so random bodies avoid them.
  placer.given(world.robots.poses, robot, "robots.poses");
  placer.given(world.pucks.poses, puck, "pucks.poses");
  out.robots = world.robots.poses.empty()
                   ? placer.random(world.robots.count, robot, world.robots.min_wall_distance, rng,
                                   "robots.count")
                   : world.robots.poses;
  out.pucks = world.pucks.poses.empty()
                  ? placer.random(world.pucks.count, puck, world.pucks.min_wall_distance, rng,
                                  "pucks.count")
                  : world.pucks.poses;
  return out;
}

std::vector<Pose2> placePucksAmongRobots(const desc::WorldDescription& world,
                                         const std::vector<Pose2>& robots, int count) {
  Placer placer{world, {}};
  // Robots mid-trial may touch each other or a wall: they are obstacles, not checked poses.
  const Polygon robot = footprint(world.robots.body);
  for (const Pose2& r : robots) placer.occupied.push_back(occupiedBy(placed(robot, r)));
  Rng rng(deriveSeed(world.trial.seed, world.trial.index, kNoRobot, "reposition"));
  return placer.random(count, footprint(world.pucks.body), world.pucks.min_wall_distance, rng,
                       "trial.reposition_pucks_at");
}

}  // namespace zt::sim
