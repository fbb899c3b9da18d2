#include "description/key_registry.hpp"

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "description/world_description.hpp"
#include "description/world_loader.hpp"
#include "test_support.hpp"

namespace zt::desc {
namespace {

using test::data;

const std::set<std::string> kPathKeys = {"arena.tv", "robots.urdf", "pucks.urdf"};

TEST(KeyRegistry, EveryKeyHasATypeUnitDefaultAndMeaning) {
  const std::set<std::string> types = {"int", "float", "bool", "string", "list", "map"};
  std::set<std::string> seen;
  for (const KeyInfo& k : worldKeys()) {
    EXPECT_TRUE(seen.insert(k.key).second) << "duplicate " << k.key;
    EXPECT_TRUE(types.count(k.type)) << k.key << ": " << k.type;
    EXPECT_FALSE(k.unit.empty()) << k.key;
    EXPECT_FALSE(k.default_value.empty()) << k.key;
    EXPECT_FALSE(k.meaning.empty()) << k.key;
    EXPECT_EQ(k.meaning.find('\n'), std::string::npos) << k.key;
  }
  EXPECT_EQ(seen.size(), worldKeys().size());
}

TEST(KeyRegistry, KeysAreTheDefStructFieldNames) {
  std::set<std::string> keys;
  for (const KeyInfo& k : worldKeys()) keys.insert(k.key);
  for (const char* k : {"arena.tv",
                        "arena.field",
                        "arena.eval",
                        "arena.gamma",
                        "arena.wall_offset",
                        "arena.blemish.x",
                        "arena.blemish.y",
                        "arena.blemish.radius",
                        "arena.blemish.grey",
                        "arena.peak_luminance",
                        "arena.black_luminance",
                        "robots.count",
                        "robots.urdf",
                        "robots.skirt",
                        "robots.poses",
                        "robots.min_wall_distance",
                        "robots.control_rate",
                        "robots.marker.radius",
                        "robots.marker.length",
                        "robots.marker.height",
                        "robots.controller",
                        "robots.controller.type",
                        "robots.controller.left",
                        "robots.controller.right",
                        "robots.controller.steps",
                        "robots.controller.cruise",
                        "robots.controller.turn",
                        "robots.controller.obstacle_level",
                        "robots.controller.turn_min",
                        "robots.controller.turn_max",
                        "robots.controller.random_turn_rate",
                        "robots.controller.puck_mask",
                        "robots.controller.align_mask",
                        "robots.controller.v_max",
                        "robots.controller.omega_max",
                        "robots.controller.slow_fraction",
                        "robots.controller.black_threshold",
                        "robots.controller.simulator_goal_rule",
                        "robots.controller.black_from_current_right",
                        "robots.controller.recovery",
                        "robots.controller.recovery_window",
                        "robots.controller.recovery_change",
                        "robots.controller.recovery_duration",
                        "robots.controller.recovery_speed_min",
                        "robots.controller.recovery_speed_max",
                        "robots.controller.recovery_omega_min",
                        "robots.controller.recovery_omega_max",
                        "robots.controller.recovery_stall_fraction",
                        "robots.controller.recovery_encoders_gate",
                        "robots.controller.encoder_counts_per_metre",
                        "robots.controller.gauge",
                        "robots.controller.steering_efficiency",
                        "robots.controller.full_speed",
                        "robots.motor.gear_ratio",
                        "robots.motor.free_speed",
                        "robots.motor.stall_force",
                        "robots.motor.time_constant",
                        "robots.drive.track_friction",
                        "robots.drive.steering_efficiency",
                        "robots.drive.sprocket_radius",
                        "robots.phototransistors.sensors",
                        "robots.phototransistors.half_angle",
                        "robots.phototransistors.rays",
                        "robots.phototransistors.responsivity",
                        "robots.phototransistors.capacitance",
                        "robots.phototransistors.voltage_swing",
                        "robots.phototransistors.timeout",
                        "robots.phototransistors.noise",
                        "robots.phototransistors.queue_length",
                        "pucks.count",
                        "pucks.urdf",
                        "pucks.poses",
                        "pucks.min_wall_distance",
                        "trial.duration",
                        "trial.seed",
                        "trial.index",
                        "trial.reposition_pucks_at",
                        "trial.record_rate",
                        "trial.control_log",
                        "trial.metric_rate",
                        "trial.stuck_contact_time",
                        "trial.stuck_contact_gap",
                        "physics.rate",
                        "physics.solver_iterations",
                        "physics.contact_erp",
                        "physics.warmstart_factor",
                        "physics.puck_friction",
                        "physics.puck_puck_friction",
                        "physics.skirt_friction",
                        "physics.skirt_skirt_friction",
                        "physics.wall_friction",
                        "physics.restitution",
                        "physics.contact_breaking_threshold",
                        "physics.broadphase_margin",
                        "physics.collision_margin",
                        "physics.speculative_steps",
                        "physics.max_contact_depth",
                        "physics.sleeping",
                        "physics.fidelity",
                        "physics.fast.rate",
                        "physics.fast.solver_iterations",
                        "physics.fast.cylinder_sides",
                        "physics.fast.planar",
                        "physics.fast.wall_height",
                        "physics.fast.wall_thickness",
                        "physics.fast.restitution_threshold",
                        "physics.fast.plain_pucks",
                        "physics.fast.gliding_pucks",
                        "physics.fast.flat_puck_contacts",
                        "physics.fast.flat_robot_contacts",
                        "physics.fast.screen_plane_contacts",
                        "camera.mode",
                        "camera.lens.model",
                        "camera.lens.h_fov",
                        "camera.lens.v_fov",
                        "camera.signatures",
                        "camera.puck_signature",
                        "camera.robot_signature",
                        "camera.puck_range",
                        "camera.robot_range",
                        "camera.frame_rate",
                        "camera.latency",
                        "camera.ccc.min_brightness",
                        "camera.ccc.min_block_area",
                        "camera.ccc.merge_distance",
                        "camera.ccc.run_merge_gap",
                        "camera.ccc.max_blocks",
                        "camera.ccc.max_blocks_per_signature",
                        "camera.ccc.drop_one_line_blobs",
                        "camera.max_blocks_sent",
                        "camera.dropout",
                        "camera.mount.forward",
                        "camera.mount.height",
                        "camera.mount.pitch",
                        "camera.render.supersample",
                        "camera.render.fisheye",
                        "camera.render.lod_angle"}) {
    EXPECT_TRUE(keys.erase(k)) << "missing " << k;
  }
  EXPECT_TRUE(keys.empty()) << "unexpected " << *keys.begin();
}

TEST(KeyRegistry, DefaultsAreTheFormattedStructDefaults) {
  const auto values = worldValues(WorldDescription{});
  ASSERT_EQ(values.size(), worldKeys().size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    EXPECT_EQ(values[i].first, worldKeys()[i].key);
    EXPECT_EQ(values[i].second, worldKeys()[i].default_value) << values[i].first;
  }
  std::map<std::string, std::string> d(values.begin(), values.end());
  // Spot checks of the text form; the values themselves are whatever the structs say.
  EXPECT_EQ(d["robots.count"], std::to_string(RobotsDef{}.count));
  EXPECT_EQ(d["robots.urdf"], RobotsDef{}.urdf);
  EXPECT_EQ(d["robots.poses"], "[]");
  EXPECT_EQ(d["physics.sleeping"], PhysicsDef{}.sleeping ? "true" : "false");
  EXPECT_EQ(std::stod(d["physics.rate"]), PhysicsDef{}.rate);
  EXPECT_EQ(std::stod(d["physics.collision_margin"]), PhysicsDef{}.collision_margin);
  EXPECT_EQ(std::stod(d["robots.drive.sprocket_radius"]), DriveDef{}.sprocket_radius);
  for (const KeyInfo& k : worldKeys()) {  // a float always looks like one: 240.0, not 240
    if (k.type == "float") {
      EXPECT_NE(k.default_value.find_first_of(".e"), std::string::npos) << k.key;
    }
  }
  EXPECT_EQ(d["robots.controller.type"], "wander");
  EXPECT_EQ(d["robots.controller"],
            "{type: wander, cruise: " + std::to_string(ctl::WanderParams{}.cruise) +
                ", turn: " + std::to_string(ctl::WanderParams{}.turn) +
                ", obstacle_level: " + std::to_string(ctl::WanderParams{}.obstacle_level) +
                ", turn_min: " + d["robots.controller.turn_min"] +
                ", turn_max: " + d["robots.controller.turn_max"] +
                ", random_turn_rate: " + d["robots.controller.random_turn_rate"] + "}");
}

TEST(KeyRegistry, EveryDefaultReadsBackThroughSetUnchanged) {
  const auto minimal = data("worlds/minimal.yaml");
  const auto expected = worldValues(loadWorld(minimal));
  for (const KeyInfo& k : worldKeys()) {
    if (kPathKeys.count(k.key)) continue;  // the fixtures' URDFs stand in for the shipped ones
    const std::string type_of = k.meaning.substr(0, k.meaning.find(' '));
    if (k.key.starts_with("robots.controller.") && k.key != "robots.controller.type" &&
        type_of != "wander") {
      continue;  // a parameter of a controller the default world does not run
    }
    EXPECT_EQ(worldValues(loadWorld(minimal, {Override{k.key, k.default_value}})), expected)
        << k.key;
  }
}

TEST(KeyRegistry, LoadedValuesReadBackThroughSetUnchanged) {
  const auto full = worldValues(loadWorld(data("worlds/full.yaml")));
  std::vector<Override> overrides;
  for (const auto& [key, value] : full) {
    if (kPathKeys.count(key) || key.starts_with("robots.controller."))
      continue;  // the map carries those
    overrides.push_back(Override{key, value});
  }
  EXPECT_EQ(worldValues(loadWorld(data("worlds/minimal.yaml"), overrides)), full);
}

}  // namespace
}  // namespace zt::desc
