#pragma once
// A world file (worlds/*.yaml) after loading: plain Def structs with in-class defaults. Each field
// maps one to one onto a dotted world key (see key_registry.hpp, `zumotwin list`).
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "control/params.hpp"
#include "core/image.hpp"
#include "core/lens.hpp"
#include "core/pose.hpp"
#include "description/body_description.hpp"
#include "description/shape_loader.hpp"
#include "skirt/skirt.hpp"
#include "vision/ccc.hpp"
#include "vision/signature.hpp"

namespace zt::desc {

// Controller parameters are the controller library's own plain structs (control/params.hpp), so the
// world file maps onto exactly what the firmware-like code receives.
using ControllerDef =
    std::variant<ctl::ConstantParams, ctl::ScriptedParams, ctl::WanderParams, ctl::Oc2Params>;

struct MotorDef {
  int gear_ratio = 75;          // nominal 50, 75 or 100 (:1, Pololu HP micro metal gearmotor)
  double free_speed = 0.0;      // m/s, belt speed at full duty, no load; 0 = from gear ratio
  double stall_force = 0.0;     // N per track at full duty, stalled; 0 = from gear ratio
  double time_constant = 0.05;  // s, no-load first-order lag of belt speed after a duty step
};

struct DriveDef {
  double track_friction = 1.0;        // Coulomb coefficient, silicone track on the screen film
  double steering_efficiency = 0.77;  // 0..1, share of the track speed difference that becomes yaw
  double sprocket_radius = 0.01875;   // m, effective, converts belt speed to encoder counts
};

struct ArenaDef {
  std::string tv = "urdf/lg_75uk6190.urdf";
  BodyDescription body;   // loaded
  double width = 1.649;   // m, screen active area along x (from the URDF's "screen" link)
  double height = 0.928;  // m, along y
  std::string field;      // PNG shown full-screen (core/arena_image.hpp); "" = uniformly white
  double gamma = 2.2;     // display gamma: luminance ~ (grey / 255)^gamma
  double peak_luminance = 300.0;  // cd/m^2, full white (docs/hardware.md §11, EST)
  double black_luminance = 0.3;   // cd/m^2, full black, 1000:1 (docs/hardware.md §11, EST)
  ImageRgba8 field_image;         // loaded from `field`; empty (0 x 0) when `field` is ""
  // loaded from the shape.yaml beside `field` (worlds/fields/*/: the file `zumotwin field` drew
  // it from), when there is one; the trial measures an L's form from its polyline
  // (experiment/lshape.hpp)
  std::optional<ShapeDescription> field_shape;
  // PNG goal mask for the metric (same pixel size as `field`, same stretch over the screen): a
  // pixel with red < 128 is goal; "" = no goal metric (no metrics.csv)
  std::string eval;
  ImageRgba8 eval_image;  // loaded from `eval`; empty when `eval` is ""
  // m, the walls moved this far outwards from the screen edge (and lengthened to close the
  // corners); the strip between is the TV's bezel: flush with the screen, no light (the
  // phototransistors read black there). 0 = the TV URDF's walls on the edge.
  double wall_offset = 0.0;
  // A blemish in the picture (the paper blames one for pucks gathered just outside the goal): a
  // disc where the screen shows `grey` whatever the field image says. Seen by the phototransistors
  // only (renders show the field image). radius 0 = none.
  struct Blemish {
    double x = 0.8245;  // m, arena frame: below the middle of the line field's goal band,
    double y = 0.39;    //   0.074 m from the line (just outside the band's 0.05 m)
    double radius = 0.0;  // m
    int grey = 0;         // 0..255, shown inside the disc (0 = black, reads as goal)
  } blemish;
};

// The four modified front sensors (Rohm RPM-075PT phototransistors on the DN1/DN2/DN4/DN5 lines,
// docs/hardware.md §5, §12), read by RC discharge timing as Zumo32U4LineSensors does, emitters off.
struct PhototransistorDef {
  // Frame names in the robot URDF, left to right: outer left (L), the two middle ones (C), outer
  // right (R).
  std::vector<std::string> sensors{"line_sensor_dn1", "line_sensor_dn2", "line_sensor_dn4",
                                   "line_sensor_dn5"};
  // rad, 60 deg acceptance half-angle (docs/hardware.md §12, EST)
  double half_angle = 1.0471975511965976;
  int rays = 16;                // cosine-weighted directions sampled in the cone
  double responsivity = 2e-7;   // A/lx, photocurrent per illuminance (docs/hardware.md §12, EST)
  double capacitance = 2.2e-9;  // F, RC timing capacitor (docs/hardware.md §5, EST)
  double voltage_swing = 3.5;   // V, V_dd - V_IL discharged before the pin reads low
  double timeout = 0.002;       // s, read timeout (Zumo32U4LineSensors default 2000 us)
  double noise = 5e-6;          // s, standard deviation of the read time (EST)
  int queue_length = 6;         // control ticks L and R lag behind (~20 mm at 0.173 m/s,
                                // 50 Hz; docs/hardware.md §5, EST)
};

// The robot colour marker (the URDF's `marker` link, a cylinder round the camera post): what the
// other robots' Pixys see of a robot. Its size and height are the twin's choice (the paper does
// not publish them); the loader puts this cylinder in place of the URDF's. Defaults: the stock
// urdf/zumo32u4.urdf's.
struct MarkerDef {
  double radius = 0.025;  // m
  double length = 0.035;  // m, bottom to top
  double height = 0.065;  // m, centre above the screen
};

struct RobotsDef {
  int count = 4;
  std::string urdf = "urdf/zumo32u4.urdf";
  std::string skirt;                // SKIRT.yaml replacing the URDF's skirt; "" = the URDF's own
  std::vector<Pose2> poses;         // empty: random, non-overlapping, seeded
  double min_wall_distance = 0.05;  // m, random placement keeps the footprint this far from walls
  double control_rate = 50.0;       // Hz, controller ticks (the Pixy's frame rate); physics.rate
                                    // must be a whole multiple of it
  ControllerDef controller = ctl::WanderParams{};
  // One controller per robot, replacing `controller` when not empty (no world key: set by programs
  // such as the skirt bench, where one robot drives and another stands still).
  std::vector<ControllerDef> controller_per_robot;
  MotorDef motor;
  DriveDef drive;
  PhototransistorDef phototransistors;
  MarkerDef marker;
  BodyDescription body;       // loaded, with the robots.skirt skirt when one is named
  skirt::SkirtDef skirt_def;  // loaded from robots.skirt; the defaults (= the stock URDF) when ""
};

struct PucksDef {
  int count = 40;
  std::string urdf = "urdf/lego_4x4_brick.urdf";
  std::vector<Pose2> poses;         // yaw 0 when given as [x, y]
  double min_wall_distance = 0.05;  // m, paper §IV-B: items placed >= 5 cm from the boundary
  BodyDescription body;             // loaded
};

struct TrialDef {
  double duration = 240.0;  // s, paper §IV-B hardware trials last 4 minutes
  std::uint64_t seed = 1;
  std::uint64_t index = 0;    // trial number within an experiment (seed derivation)
  double record_rate = 10.0;  // Hz, rows per body in trace.csv; 0 = no trace
  bool control_log = false;   // control.csv: every control tick's readings and decision per robot
  double metric_rate = 1.0;   // Hz, rows of metrics.csv (goal metric, needs arena.eval)
  // s, two robots in contact for longer than this count as one stuck event: the OC2 recovery
  // window (2 s), and over 3x a brush-past (two 0.1 m skirts passing at v_max take ~0.6 s)
  double stuck_contact_time = 2.0;
  // s, a break in contact up to this long does not end the run: robots shoving each other bounce
  // apart for one or two 20 ms ticks at a time (StuckEvents tests), which nobody watching would
  // call coming unstuck
  double stuck_contact_gap = 0.25;
  double reposition_pucks_at = 0.0;  // s, every puck moved to a fresh random place then (paper
                                     // §IV-A perturbation, its step 2500 = 50 s); 0 = never
};

// How Bullet is used (physics.fidelity, docs/fidelity.md). Full is the validation model every
// reference hash and example report uses; Fast trades contact stiffness for speed (sweeps and
// calibration) and is held equivalent to Full on outcomes by `zumotwin equivalence`.
enum class Fidelity { Full, Fast };

// The settings Fast replaces (physics.fast.*, docs/fidelity.md has each one's measured gain and
// cost). Applied over PhysicsDef by the world loader when physics.fidelity is fast.
struct FastPhysicsDef {
  // Hz, four physics steps per 50 Hz control tick: the lowest rate measured equivalent to full on
  // studies 4 and 1; at 100 Hz fast is faster but gathers more pucks (docs/fidelity.md).
  double rate = 200.0;
  int solver_iterations = 10;  // Bullet's default
  int cylinder_sides = 32;     // faces of the prism a cylinder (skirt circle, collar) collides as
  // Robots and pucks turn about the vertical only (Bullet angular factor 0 0 1). Off: measured,
  // it breaks the track drive (docs/fidelity.md).
  bool planar = false;
  // m, every arena wall's collision box reaches at least this high above the screen and is at
  // least this thick, grown upwards and outwards (its inner face stays): at 100 Hz and 10 sweeps
  // pucks pressed into a wall were thrown over the 3 cm wall or pushed through the 2 cm one. It
  // also reaches the thickness past the screen's corners and below the screen, so a puck squeezed
  // deep into a wall is pushed back out through the inner face (docs/fidelity.md). 0 keeps the
  // URDF's walls.
  double wall_height = 0.10;
  double wall_thickness = 0.10;
  // m/s, approach speed below which a contact does not bounce (Bullet's restitution velocity
  // threshold; full keeps Bullet's 0.2). The robots' own impacts are slower than 0.2 m/s; what
  // bounces above it are the speeds the coarser step's overlaps are pushed out with, which made
  // pucks hop onto each other at the walls (docs/fidelity.md).
  double restitution_threshold = 0.5;
  // A puck of one collision shape collides as that shape alone, not as a compound of one child:
  // Bullet's compound algorithms cost per pair and step whether or not the child touches. A Bullet
  // body's shape is centred on its centre of mass, so the puck's centre of mass moves to the
  // shape's centre (1.5 mm lower for the brick, 0.9 mm for the plate; its principal moments are
  // kept). Off: what it saves and moves is in docs/fidelity.md (*Levers, measured*).
  bool plain_pucks = false;
  // Pucks glide in the screen's plane: no contact with the screen (they cannot tip, lift or stack)
  // and the screen's friction on their weight taken from their speed and spin each step, in place
  // of the 4-point contact patch an awake puck has on the screen (what it saves and what it
  // moves: docs/fidelity.md, *Gliding pucks*).
  bool gliding_pucks = true;
  // With gliding pucks, every contact a puck makes is found in the screen's plane: the two
  // outlines seen from above, clipped in 2-D, the points at the middle of the shared height, the
  // normal level (physics/flat_contacts.hpp; what it saves and moves: docs/fidelity.md).
  bool flat_puck_contacts = false;
  // Robots meet each other and the walls in the same way (level normals: a robot cannot ride up
  // another's skirt or a wall).
  bool flat_robot_contacts = false;
  // Robots (and pucks that do not glide) meet the screen at its top face: each collision shape's
  // vertices at or below it, found by height (physics/flat_contacts.hpp; docs/fidelity.md).
  bool screen_plane_contacts = false;
};

struct PhysicsDef {
  Fidelity fidelity = Fidelity::Full;
  FastPhysicsDef fast;  // used when fidelity is Fast
  double rate = 250.0;  // Hz, fixed step (5 per 50 Hz control tick); >= 240 for squeezes
  // Solver settings (README *Health*): pinned squeezes (a 4 g puck between a 0.35 kg robot and a
  // wall) converge slowly in Gauss-Seidel. Bullet's defaults (10 iterations, erp2 0.2, warm start
  // 0.85) left 8.1 % of the OC2 trial's steps with a contact > 2 mm deep (8 seeds x 60 s); these
  // leave 0.23 %, and 0.30 % in the 16-robot health world (was 1.0 %; target 0.1 %), for 26 % more
  // instructions in `zumotwin bench`. For sweeps where speed matters more, set 10 / 0.2 / 0.85.
  int solver_iterations = 20;
  double contact_erp = 0.8;       // -, share of a contact's depth the split-impulse pass removes
                                  // per step, on contacts deeper than 0.1 mm (physics_world.cpp)
  double warmstart_factor = 1.0;  // -, share of last step's contact impulse the solver starts
                                  // from (Bullet m_warmstartingFactor)
  double puck_friction = 0.35;    // ABS puck on the screen film
  double puck_puck_friction = 0.4;
  double skirt_friction = 0.4;        // foam board on pucks and tracks (docs/hardware.md §13, EST)
  double skirt_skirt_friction = 0.4;  // foam board against another robot's foam board (EST: the
                                      // paper-faced board on itself, as ABS on foam board)
  double wall_friction = 0.4;         // arena walls against skirts, tracks and pucks (EST)
  double restitution = 0.1;
  double contact_breaking_threshold = 0.002;  // m, Bullet gContactBreakingThreshold
  double broadphase_margin = 0.005;           // m, Bullet gDbvtMargin
  double collision_margin = 0.0005;           // m, convex hull / box margin
  bool sleeping = true;                       // resting pucks sleep
  // time steps (a count, no unit) of approach that the speculative contacts of polyhedra cover,
  // 0 = off (docs/health.md)
  double speculative_steps = 0.0;
  // m, a contact point deeper than this is dropped before the solver sees it. Bullet's SAT on the
  // skirt prism against a 1.7 m wall box now and then returns one point on the wall's far end,
  // ~1 m "deep" (one step, about 1 run in 15 of 240 s); solved, it shifted the robot 19 mm and
  // turned it 9 degrees in 4 ms. The deepest real overlap measured, a pinned puck, is 21 mm.
  double max_contact_depth = 0.05;
};

// How a robot's Pixy frame is made (camera.mode).
enum class CameraMode {
  Geometric,  // puck and marker geometry projected through the lens, occlusion by ray queries
  Rendered,   // an OSMesa render of the robot's view segmented by vision::detectBlocks
};

// The Pixy CMUcam5 on every robot (docs/hardware.md §8-§10, §15): lens, colour connected
// components, block transfer, range limit and latency. The camera sits at the robot URDF's
// `pixy_optical` frame.
// How the rendered camera draws the wide-angle lens (render::FisheyeMethod, render/README.md).
enum class FisheyeRendering { Direct, Warp };

// Image formation of the rendered camera (camera.mode: rendered) and of the render command's
// robot views; render::RenderOptions holds the rest (room light, clip distances).
struct CameraRenderDef {
  // Rendered at supersample x 320 x 200 and averaged in supersample x supersample squares. 1 =
  // block space directly; 2 = the Pixy's 640 x 400 sensor mode, whose 2 x 2 Bayer quads make one
  // block-space pixel (docs/hardware.md §8): the closer model of a pixel's footprint, ~1.5-1.8x
  // the cost per frame (zumotwin render-bench).
  int supersample = 1;
  FisheyeRendering fisheye = FisheyeRendering::Direct;
  // rad, Direct only: longest angle a drawn edge may subtend from the camera (render/lod.hpp).
  double lod_angle = 0.3;
};

// Where the Pixy sits on its post: the `pixy` link's origin in the body frame, on the centre line.
// The paper shows the camera on a post but gives neither height nor tilt (docs/hardware.md §8:
// 80-120 mm and 20-40 deg are plausible). The defaults are the stock URDF's pose; a world that
// names no camera.mount key keeps its robot URDF's own pose, whatever the URDF.
struct CameraMountDef {
  double forward = 0.05;        // m, ahead of the body origin
  double height = 0.12;         // m, above the body origin (the screen)
  double pitch = 0.523598776;   // rad, down from level (30 deg)
};

struct CameraDef {
  // Geometric by default: it is the fast path (>= 50x real time is the target) and the
  // rendered path needs the taught signature file; camera-check holds the two against each other.
  CameraMode mode = CameraMode::Geometric;
  LensDef lens;  // default: equidistant 110 deg fisheye (core/lens.hpp)
  // Taught signatures (JSON, description/signature_file.hpp): read and checked whenever a world
  // names a file, whatever camera.mode; only the rendered Pixy detects blocks with them.
  std::string signatures = "worlds/pixy/signatures.json";
  std::vector<vision::Signature> signature_set;  // loaded from `signatures` (empty if none named)
  int puck_signature = 1;                        // signature id of the pucks (paper: "puck", red)
  int robot_signature = 2;                       // signature id of the robot marker
  // m on the ground from the robot's centre to where the block's ray meets the ground (pucks:
  // bottom centre of the block on z = 0; robots: block centre on the marker's centre height).
  // Defaults: the 2D simulator's regions at 1.729 mm/px (docs/peer-2d-simulator.md §7.3, §7.4),
  // whose tests are on the object's disc reaching within the view radius. Pucks: puckViewRadius
  // 420 px; the twin's estimate also reaches the puck's near edge (the block's bottom). Robots:
  // the other robot's disc within robotViewRadius 100 px, i.e. its centre within 100 + 40 px
  // (robotRadius) = 0.242 m; the twin's estimate reaches the marker, which stands 0.05 m ahead of
  // the other robot's centre, so the centre distance is what matches. With 100 px (0.173 m) on
  // the marker a robot saw another only once their skirts touched (16 December 2026: 0 % of
  // ticks with another robot 0.18-0.30 m ahead, 12 % at 0.16-0.18 m; docs/oc2-diagnosis.md §8).
  // The paper's L-shape study varies the puck range over 420, 100 and 80 px (0.726, 0.173,
  // 0.138 m).
  double puck_range = 0.72618;   // m, 420 px x 1.729 mm/px
  double robot_range = 0.24206;  // m, (100 + 40) px x 1.729 mm/px (0.1729 before 16 Dec 2026)
  double frame_rate = 50.0;      // Hz, colour connected components' mode (docs/hardware.md §8)
  // s from capture to the controller: frame time + processing + I2C transfer (docs/hardware.md §10,
  // EST 25-45 ms). The controller uses the newest frame captured at least this long ago.
  double latency = 0.03;
  vision::CccParams ccc;    // firmware parameters (docs/hardware.md §9), vision/ccc.hpp defaults
  int max_blocks_sent = 8;  // blocks per frame over I2C at 100 kHz (docs/hardware.md §10, EST)
  // Detection drop-outs: the probability that the Pixy misses a block it would report, each
  // block of each frame independently (lighting flicker, motion blur, the colour threshold at its
  // edge). 0 = every block reported (the firmware's pipeline alone).
  double dropout = 0.0;
  CameraMountDef mount;
  CameraRenderDef render;
};

struct WorldDescription {
  std::string file;  // the world file, for error messages
  std::string profile;  // the profile file whose keys the world was loaded with; "" = none
  ArenaDef arena;
  RobotsDef robots;
  PucksDef pucks;
  TrialDef trial;
  PhysicsDef physics;
  CameraDef camera;
};

}  // namespace zt::desc
