#pragma once
// Initial poses: the world file's poses when given, else seeded random placement without overlap.
// Footprints are the convex hull of a body's collision shapes seen from above, so a robot's wedge
// counts, and a puck's corners do.
#include <vector>

#include "core/pose.hpp"
#include "core/rng.hpp"
#include "description/world_description.hpp"

namespace zt::sim {

using Polygon = std::vector<Eigen::Vector2d>;  // convex, counter-clockwise, m

Polygon footprint(const desc::BodyDescription& body);
Polygon placed(const Polygon& footprint, const Pose2& pose);
bool overlap(const Polygon& a, const Polygon& b, double gap);  // gap in m

struct Placement {
  std::vector<Pose2> robots;
  std::vector<Pose2> pucks;
};

// Throws InputError(world file, "robots.poses" / "pucks.count" ...) when bodies overlap, leave
// the screen, or do not fit.
Placement placeBodies(const desc::WorldDescription& world);

// `count` fresh random puck poses that overlap neither each other nor the robots where they are now
// (trial.reposition_pucks_at), from the world's "reposition" stream.
std::vector<Pose2> placePucksAmongRobots(const desc::WorldDescription& world,
                                         const std::vector<Pose2>& robots, int count);

}  // namespace zt::sim
