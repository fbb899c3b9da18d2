// camera.*: the Pixy: geometric or rendered, lens, signatures, block limits.
#include "description/detail/key_kinds.hpp"

namespace zt::desc::detail {

namespace {

// camera.mode and camera.lens.*: how a frame is made and through which lens.
void addCameraLensKeys(std::vector<KeySpec>& t) {
  t.push_back(choiceKey(
      "camera.mode",
      "How each robot's Pixy frame is made: geometric (puck and marker geometry projected "
      "through the lens, occlusion by ray queries; the default, being the fast path) or "
      "rendered (an OSMesa render segmented by the firmware's colour connected components "
      "with camera.signatures)",
      ZT_FIELD(camera.mode),
      std::vector<std::pair<std::string, CameraMode>>{{"geometric", CameraMode::Geometric},
                                                      {"rendered", CameraMode::Rendered}}));
  t.push_back(choiceKey(
      "camera.lens.model",
      "Pixy lens: equidistant (wide-angle fisheye, r = f theta, the robots' lens) or pinhole "
      "(the stock 75 x 47 deg lens)",
      ZT_FIELD(camera.lens.model),
      std::vector<std::pair<std::string, LensModel>>{{"equidistant", LensModel::Equidistant},
                                                     {"pinhole", LensModel::Pinhole}}));
  t.push_back(numberKey(
      "camera.lens.h_fov", "rad",
      "Full horizontal field of view across the 320 px image (110 deg, docs/hardware.md §8)",
      ZT_FIELD(camera.lens.h_fov), Range{0, 3.141592653589793, true, true, {}}));
  t.push_back(numberKey(
      "camera.lens.v_fov", "rad",
      "Full vertical field of view across the 200 px image, pinhole lens only (equidistant "
      "pixels are square); stock lens 47 deg",
      ZT_FIELD(camera.lens.v_fov), Range{0, 3.141592653589793, true, true, {}}));
}

// Signatures, ranges and the frame clock: which blocks a frame reports, and when.
void addCameraBlockKeys(std::vector<KeySpec>& t) {
  t.push_back(filePathKey(
      "camera.signatures",
      "Taught Pixy colour signatures (JSON, written by `zumotwin teach`), used by the rendered "
      "camera and checked at load whatever the mode; relative to the world file or the project "
      "root",
      "a JSON signature file", ZT_FIELD(camera.signatures)));
  t.push_back(numberKey("camera.puck_signature", "-", "Signature id (1..7) of the pucks",
                        ZT_FIELD(camera.puck_signature), closed(1, 7)));
  t.push_back(numberKey("camera.robot_signature", "-", "Signature id (1..7) of the robot marker",
                        ZT_FIELD(camera.robot_signature), closed(1, 7)));
  t.push_back(numberKey(
      "camera.puck_range", "m",
      "Puck blocks farther than this on the ground (robot centre to the block's bottom-centre "
      "ray on z = 0, as the robot estimates it) are ignored; default 420 px of the 2D "
      "simulator at 1.729 mm/px",
      ZT_FIELD(camera.puck_range), above(0)));
  t.push_back(numberKey(
      "camera.robot_range", "m",
      "Robot blocks farther than this on the ground (robot centre to the block centre's ray "
      "at the marker's height) are ignored; default 140 px of the 2D simulator at 1.729 mm/px "
      "(its robotViewRadius 100 px on the other robot's disc, radius 40 px)",
      ZT_FIELD(camera.robot_range), above(0)));
  t.push_back(numberKey(
      "camera.frame_rate", "Hz",
      "Pixy frames per second (colour connected components run at 50 Hz); frames are taken "
      "at control ticks, so at most robots.control_rate",
      ZT_FIELD(camera.frame_rate), above(0)));
  t.push_back(numberKey(
      "camera.latency", "s",
      "Capture-to-controller delay (frame time + transfer): the controller uses the newest "
      "frame captured at least this long ago",
      ZT_FIELD(camera.latency), atLeast(0)));
}

// camera.ccc.*: the firmware's colour connected components.
void addCameraCccKeys(std::vector<KeySpec>& t) {
  t.push_back(numberKey(
      "camera.ccc.min_brightness", "-",
      "Pixy 'Min brightness' (fraction of full-scale R + G + B): darker pixels never match a "
      "signature",
      ZT_FIELD(camera.ccc.min_brightness), closed(0, 1)));
  t.push_back(numberKey("camera.ccc.min_block_area", "px",
                        "Pixy 'Min block area': smaller blobs are dropped",
                        ZT_FIELD(camera.ccc.min_block_area), atLeast(0)));
  t.push_back(numberKey(
      "camera.ccc.merge_distance", "px",
      "Same-signature boxes whose facing edges are this close merge (blobs.h MAX_MERGE_DIST)",
      ZT_FIELD(camera.ccc.merge_distance), atLeast(0)));
  t.push_back(numberKey("camera.ccc.run_merge_gap", "px",
                        "Hits of one signature at most this many columns apart join one run",
                        ZT_FIELD(camera.ccc.run_merge_gap), atLeast(1)));
  t.push_back(numberKey("camera.ccc.max_blocks", "-", "Pixy 'Max blocks' (clamped to 100)",
                        ZT_FIELD(camera.ccc.max_blocks), atLeast(0)));
  t.push_back(numberKey("camera.ccc.max_blocks_per_signature", "-",
                        "Pixy 'Max blocks per signature' (firmware constructor default 20)",
                        ZT_FIELD(camera.ccc.max_blocks_per_signature), atLeast(0)));
  t.push_back(boolKey("camera.ccc.drop_one_line_blobs",
                      "Drop blobs one or two rows tall, as the firmware's blobify() does",
                      ZT_FIELD(camera.ccc.drop_one_line_blobs)));
}

// What of a frame reaches the robot: the transfer limit and dropout.
void addCameraLinkKeys(std::vector<KeySpec>& t) {
  t.push_back(numberKey(
      "camera.max_blocks_sent", "-",
      "Blocks the robot reads per frame (I2C at 100 kHz: about 8-10 per 20 ms frame); the rest "
      "of the frame's list, pucks first then robots, is lost",
      ZT_FIELD(camera.max_blocks_sent), atLeast(0)));
  t.push_back(numberKey(
      "camera.dropout", "-",
      "Probability that the Pixy misses a block it would report (each block of each frame, "
      "independently, seeded per robot); 0 = none",
      ZT_FIELD(camera.dropout), closed(0, 1)));
}

// camera.mount.*: where the Pixy stands on its post (moves the URDF's `pixy` link and its
// optical frame, collision box and mesh with it).
void addCameraMountKeys(std::vector<KeySpec>& t) {
  t.push_back(numberKey("camera.mount.forward", "m",
                        "Pixy's origin (the `pixy` link) ahead of the body origin, on the centre "
                        "line, within the skirt's 69 mm radius (naming no camera.mount key keeps the robot "
                        "URDF's own camera pose)",
                        ZT_FIELD(camera.mount.forward), closed(-0.069, 0.069)));
  t.push_back(numberKey("camera.mount.height", "m",
                        "Pixy's origin (the `pixy` link) above the screen",
                        ZT_FIELD(camera.mount.height), openClosed(0, 0.3)));
  t.push_back(numberKey("camera.mount.pitch", "rad",
                        "Pixy's tilt down from level (0.5236 = 30 deg; negative looks up)",
                        ZT_FIELD(camera.mount.pitch),
                        closed(-1.5707963267948966, 1.5707963267948966)));
}

// camera.render.*: how the rendered camera draws.
void addCameraRenderKeys(std::vector<KeySpec>& t) {
  t.push_back(numberKey(
      "camera.render.supersample", "-",
      "Rendered camera: render at N x 320 x 200 and average N x N squares (2 = the Pixy's "
      "640 x 400 sensor mode, whose 2 x 2 Bayer quads make one block-space pixel; ~1.5-1.8x the "
      "cost per frame)",
      ZT_FIELD(camera.render.supersample), closed(1, 4)));
  t.push_back(choiceKey(
      "camera.render.fisheye",
      "Rendered camera, wide-angle lens: direct (each vertex projected through the lens, meshes "
      "at a level of detail by camera.render.lod_angle; the default) or warp (one pinhole render "
      "resampled into the lens: the slower reference, src/render/README.md)",
      ZT_FIELD(camera.render.fisheye),
      std::vector<std::pair<std::string, FisheyeRendering>>{{"direct", FisheyeRendering::Direct},
                                                            {"warp", FisheyeRendering::Warp}}));
  t.push_back(numberKey(
      "camera.render.lod_angle", "rad",
      "Rendered camera, direct fisheye: longest angle a drawn edge may subtend from the camera "
      "(0.3 rad: edges within ~1 px of the lens's curves in the image corners)",
      ZT_FIELD(camera.render.lod_angle), closed(0.01, 1.0)));
}

}  // namespace

void addCameraKeys(std::vector<KeySpec>& t) {
  addCameraLensKeys(t);
  addCameraBlockKeys(t);
  addCameraCccKeys(t);
  addCameraLinkKeys(t);
  addCameraMountKeys(t);
  addCameraRenderKeys(t);
}

}  // namespace zt::desc::detail
