#pragma once
// Off-screen renderer of the arena (OSMesa, Mesa's llvmpipe software GL): what a robot's Pixy sees
// through its lens, with an exact label image (object id per pixel), and an overhead view for
// people. The scene comes from the descriptions (URDF visuals, already tessellated); what changes
// between frames is a SceneState. Each Renderer owns one OSMesa context, made current at the
// start of every call, so several Renderers may live in one thread and each thread may own its
// own Renderers (a Renderer itself is not to be shared between threads).
//
// Image formation (what the numbers mean; README.md has the reasons):
//  - The TV screen is emissive: a field pixel of value c (0..1, per channel, sRGB-encoded as in
//    the PNG) is shown as black + (1 - black) * c, with black = (black_luminance /
//    peak_luminance)^(1 / gamma) from ArenaDef (0.043 = 11/255 with the defaults): the camera's
//    exposure puts the panel's full white at 255, and the panel's own gamma cancels the
//    camera's sRGB encoding, so the grey reaches the image unchanged apart from the black lift.
//  - Everything else is lit by the room (Lighting): linear albedo (URDF rgba) x (ambient +
//    directional x cos), then encoded with 1 / encoding_gamma.
//  - The clear acrylic plate (any visual with alpha < 1) is alpha-blended over what is behind
//    it, drawn after all opaque parts; it never appears in the label image (the camera sees
//    through it, so the object behind keeps its id).
#include <cstdint>
#include <memory>
#include <vector>

#include "core/image.hpp"
#include "core/lens.hpp"
#include "core/pose.hpp"
#include "description/world_description.hpp"

namespace zt::render {

struct SceneState {                   // what changes between frames
  std::vector<Iso3> robots;           // body frame in the arena frame, per robot
  std::vector<Iso3> pucks;            // per puck
  const ImageRgba8* field = nullptr;  // the image the TV shows now (nullptr = description's)
  std::uint64_t field_version = 0;    // bump when the field image changes
};

// Object ids in a LabelImage.
inline constexpr std::uint32_t kLabelNothing = 0;
inline constexpr std::uint32_t kLabelArena = 1;
inline constexpr std::uint32_t kLabelRobot = 0x10000;   // + robot index
inline constexpr std::uint32_t kLabelPuck = 0x20000;    // + puck index
inline constexpr std::uint32_t kLabelMarker = 0x30000;  // + robot index (its "marker" link)

// Object id per pixel: 0 = nothing/background, arena = 1, robot i = 0x10000 + i,
// puck i = 0x20000 + i; the robot marker link gets its own id 0x30000 + i (the Pixy's robot
// blocks). Row 0 = top, as ImageRgba8.
struct LabelImage {
  int width = 0, height = 0;
  std::vector<std::uint32_t> ids;
  std::uint32_t at(int x, int y) const {
    return ids[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
               static_cast<std::size_t>(x)];
  }
};

// Room light for every non-emissive part, as fractions of the camera's full scale (the TV's
// white). Defaults: an office room (~300 lx) makes a white sheet about 1/3 as bright as the
// 300 cd/m^2 panel (300 lx / pi ~ 95 cd/m^2), split into ambient and one light from above.
struct Lighting {
  float ambient = 0.12f;      // linear, white surface lit from every side
  float directional = 0.22f;  // linear, white surface facing the light
  // Direction the light travels (arena frame, normalised by the renderer): from above, a little
  // from the south-west, so vertical faces of a cube differ in brightness.
  Vec3 direction{0.3, 0.4, -0.866};
  float encoding_gamma = 2.2f;        // camera output encoding (sRGB-like) of the linear light
  Rgba8 background{40, 40, 40, 255};  // what is seen beyond the arena (the room), sRGB
};

// How an equidistant (fisheye) lens is rendered.
enum class FisheyeMethod {
  // Each vertex projected through the lens into the lens image (meshes drawn at a level of detail
  // whose edges stay short enough, render/lod.hpp), the TV plane as a grid of exact lens rays:
  // every pixel rendered once.
  Direct,
  // One pinhole image holding every ray of the lens, at the lens's centre density, resampled
  // bilinearly (render/lens_warp.hpp): straight edges exact, 3.6x the pixels; the reference
  // Direct is tested against.
  Warp,
};

struct RenderOptions {
  // Camera images are rendered at supersample x the lens resolution and averaged in
  // supersample x supersample squares. 1 (default) = 320 x 200 directly. 2 = the Pixy's
  // 640 x 400 sensor mode, whose 2 x 2 Bayer quads make one block-space pixel (docs/hardware.md
  // §8): the closer model of a pixel's footprint, at about twice the cost per frame
  // (docs/benchmark.md, *Rendered camera*). A world chooses it with camera.render.supersample
  // (cameraRenderOptions).
  int supersample = 1;
  Lighting lighting;
  double near_clip = 0.003;  // m, closest visible distance (own plate edge is ~3 cm away)
  double far_clip = 4.0;     // m, beyond the arena's diagonal
  FisheyeMethod fisheye = FisheyeMethod::Direct;
  // rad, Direct only: longest angle a drawn edge may subtend from the camera (render/lod.hpp).
  // By the curvature bound a chord of 0.3 rad strays up to ~1 px from the lens's curve in the
  // image corners (less toward the centre); 0.3 rad is as close to Warp as 0.1 rad at a fraction
  // of the triangles (docs/benchmark.md, *Rendered camera*).
  double lod_angle = 0.3;
};

// The options a world's camera.render keys choose (supersample, fisheye method, lod_angle), the
// rest at their defaults: what the rendered Pixy and the render command draw with.
RenderOptions cameraRenderOptions(const desc::WorldDescription& world);

class Renderer {
 public:
  explicit Renderer(const desc::WorldDescription& world, const RenderOptions& options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // What a camera with this lens sees from `camera_in_arena` (the pixy_optical frame: z forward,
  // x image right, y image down; OpenCV convention), at lens.width x lens.height (320x200
  // default). `labels`, when given, receives the object id seen through each pixel centre
  // (a label pass at the lens resolution, not supersampled).
  // skip_robot >= 0 leaves that robot out entirely (tests only: a real camera sees its own
  // skirt and plate in the lower image). Throws std::invalid_argument for a lens whose field
  // this renderer cannot cover (an equidistant lens seeing more than 75 deg off axis).
  ImageRgba8 renderCamera(const SceneState& s, const Iso3& camera_in_arena, const LensDef& lens,
                          LabelImage* labels = nullptr, int skip_robot = -1);
  // Straight-down orthographic view of the whole arena (the screen and its walls), width_px
  // wide (height by aspect): arena x = image right, arena y = image up.
  ImageRgba8 renderOverhead(const SceneState& s, int width_px);

  const RenderOptions& options() const { return options_; }
  // How many times the TV texture has been uploaded: once for the first frame, then once per
  // change of SceneState::field or field_version (never per frame or per camera).
  std::uint64_t fieldUploads() const;

 private:
  struct Impl;
  RenderOptions options_;
  std::unique_ptr<Impl> impl_;
};

// The pixy_optical frame of a robot at `robot_in_arena` (throws std::invalid_argument when the
// robot body has no such frame).
Iso3 pixyCameraPose(const desc::BodyDescription& robot, const Iso3& robot_in_arena);

}  // namespace zt::render
