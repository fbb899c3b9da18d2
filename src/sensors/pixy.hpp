#pragma once
// The Pixy CMUcam5 on each robot: a frame's block list (PixyCamera), what the robot reads of it
// (the first camera.max_blocks_sent blocks over I2C), the range limit a robot can apply from a
// block's image position, and the frame clock with its latency (PixyFeed). Everything a robot
// knows is in the camera frame `pixy_optical` of its URDF: pose in the body frame, lens, the
// marker's height.
//
// Geometric frames (GeometricPixy, ARGoS's blob camera made image-exact enough for the Pixy's
// box rules), per frame and robot:
//   1. cull: pucks whose centre lies farther than camera.puck_range + kCullMargin from the robot
//      centre, other robots' markers farther than camera.robot_range + kCullMargin, and anything
//      wholly outside the lens's field angle are not drawn (their blocks would be dropped by the
//      range limit; what is lost is such a block merging with a nearer one);
//   2. draw: each object's support points (the extreme vertices of its URDF visual mesh in 54
//      directions, computed once) are projected with Lens::projectUnclipped and the 2-D convex
//      hull is filled (pixel centres inside) into a 320 x 200 object buffer, far objects first
//      (painter's order by centre distance), so pucks and markers hide each other. The parts of
//      a robot that reach above its marker's bottom (the Pixy and its post) are drawn too, as
//      blank occluders, so they hide the marker's top seen from the front, as on the robot;
//   3. own body: pixels where the robot sees its own skirt are never drawn into. They are found
//      once per world by ray casts against a lone copy of the robot (a bisection per image
//      column: the own body is one run of rows up from the bottom edge). The own clear acrylic
//      plate (any translucent visual) masks too: the renderer blends it over what lies behind,
//      which tints a puck seen through it out of its signature;
//   4. occlusion: a marker's top may be hidden by its own robot's Pixy and post: exact
//      ray-triangle tests against those visual meshes. Other robots' bodies (skirt, chassis,
//      Pixy): only for an object whose line of sight crosses a vertical column bounding some
//      robot's low body or upper parts, exact rays against those robots' collision shapes
//      (robot_solid.hpp, in closed form: a Bullet ray query cost half a 16-robot trial, and
//      stopped at a puck in front of the robot). Both sample up to kRayGrid x kRayGrid cells of the
//      drawn footprint; the four corner cells and the centre one are probed first and, when they
//      agree, decide for all; a hidden cell is cleared;
//   5. the buffer's pixels are signature hits, and vision::detectBlocksInHits applies the
//      firmware's runs, blobs, min area, merging, enclosed-box removal and block order (told
//      which rows the drawn objects span, it scans only those).
// Not modelled geometrically: shading (every drawn pixel is a hit; the rendered path decides by
// chroma and brightness) and the lens's curvature of straight edges inside one object's hull.
#include <cstdint>
#include <deque>
#include <memory>
#include <vector>

#include "core/lens.hpp"
#include "core/pose.hpp"
#include "description/world_description.hpp"
#include "physics/physics_world.hpp"
#include "vision/ccc.hpp"
#include "vision/view_flags.hpp"

namespace zt::sensors {

// What a camera may read: physics state through queries, and the (unchanging) description.
struct WorldView {
  const phys::PhysicsWorld& physics;
  const desc::WorldDescription& world;
};

class PixyCamera {
 public:
  virtual ~PixyCamera() = default;
  // Every block robot `robot`'s Pixy finds in a frame of the current state, in the firmware's
  // order (signature 1 by area, then 2, ...), before the I2C transfer limit.
  virtual std::vector<vision::Block> frame(const WorldView& view, int robot) = 0;
};

// m, objects this much farther than the range limit are still drawn (see step 1 above): covers
// the gap between an object's centre and the point the robot's range estimate reaches.
inline constexpr double kCullMargin = 0.15;
// Occlusion rays per object: at most this many sample cells along each image axis.
inline constexpr int kRayGrid = 5;

class GeometricPixy final : public PixyCamera {
 public:
  explicit GeometricPixy(const desc::WorldDescription& world);
  ~GeometricPixy() override;
  std::vector<vision::Block> frame(const WorldView& view, int robot) override;

  // The object buffer of the last frame: 0 = nothing, 1 + i = puck i, 1 + pucks + j = robot j's
  // marker (row-major, 320 x 200). For tests and the camera-check report.
  const std::vector<std::uint16_t>& lastLabels() const;
  // 1 where the robot sees its own body (row-major, 320 x 200), the same for every frame.
  const std::vector<std::uint8_t>& ownBodyMask() const;
  // Occlusion rays cast by the last frame (for the benchmark's cost figures).
  int lastRayCount() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Ground range a robot estimates for a block, from its image position only (camera pose in the
// body frame, lens, and for robots the marker's known height), assuming it stands level.
class PixyRange {
 public:
  explicit PixyRange(const desc::WorldDescription& world);
  // m from the robot centre to where the ray through the block's bottom-centre pixel meets the
  // ground; +infinity when that ray does not point down.
  double puck(const vision::Block& b) const;
  // m from the robot centre to where the ray through the block's centre meets the plane at the
  // marker's centre height; +infinity when it does not reach it.
  double robot(const vision::Block& b) const;

 private:
  double rangeAt(double px, double py, double height) const;
  Lens lens_;
  Iso3 camera_in_body_;
  double marker_height_ = 0.0;  // m, centre of the marker link above the body origin
};

// What the robot keeps of one frame: the transferred blocks within range, and their flags.
struct PixyFrame {
  double capture_time = 0.0;          // s
  std::vector<vision::Block> blocks;  // transferred (max_blocks_sent) and within range
  vision::ViewFlags flags;
};

// The first max_blocks_sent blocks (the I2C budget), then the range limit per signature; blocks
// of other signatures pass through.
PixyFrame receive(const std::vector<vision::Block>& all, double capture_time,
                  const desc::CameraDef& def, const PixyRange& range);

// One robot's frame clock and latency queue. At each control tick at time t: frameDue(t) says
// whether the Pixy finishes a frame now (frames every 1 / frame_rate s from t = 0, taken at the
// first tick at or after their time); push() stores it; current(t) is the newest frame captured
// at or before t - latency (none before the first: no blocks, all flags false).
class PixyFeed {
 public:
  explicit PixyFeed(const desc::CameraDef& def);
  bool frameDue(double t) const;
  void push(PixyFrame frame);
  const PixyFrame& current(double t);

 private:
  double period_ = 0.02;
  double latency_ = 0.0;
  std::int64_t frames_ = 0;  // frames due so far: the next is due at frames_ * period_
  std::deque<PixyFrame> queue_;
  PixyFrame none_;
};

}  // namespace zt::sensors
