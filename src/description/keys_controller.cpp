// robots.controller.*: the controller type, the map form, and each type's parameters.
#include "description/detail/key_kinds.hpp"

namespace zt::desc::detail {
namespace {

template <class P>
const std::string& typeOf() {
  static const std::string name = [] {
    ControllerDef def = P{};
    return controllerTypeName(def);
  }();
  return name;
}

[[noreturn]] void wrongController(const std::string& key, const WorldDescription& w,
                                  const ParseContext& ctx) {
  const std::string& type = controllerTypeName(w.robots.controller);
  ctx.fail(key, "a key of the " + type + " controller (" + controllerKeyNames(type) + ")");
}

// One field of one controller's parameter struct, e.g. robots.controller.cruise (wander), reached
// by `field(params)` (nested structs included, e.g. robots.controller.drive.gauge of oc2).
template <class P, class Field>
KeySpec controllerKeyAt(std::string name, std::string unit, std::string meaning, Field field,
                        Range range) {
  using M = std::remove_cvref_t<decltype(field(std::declval<P&>()))>;
  const std::string key = kControllerPrefix + name;
  KeySpec s;
  s.info =
      KeyInfo{key, typeName<M>(), std::move(unit), "", typeOf<P>() + " controller: " + meaning};
  s.controller = typeOf<P>();
  s.apply = [key, field, range](const YAML::Node& n, WorldDescription& w, const ParseContext& ctx) {
    P* p = std::get_if<P>(&w.robots.controller);
    if (p == nullptr) wrongController(key, w, ctx);
    if constexpr (std::is_same_v<M, bool>) {
      if (!plainScalar(n) || (n.Scalar() != "true" && n.Scalar() != "false"))
        ctx.fail(key, "true or false, got " + shown(n));
      field(*p) = n.Scalar() == "true";
    } else {
      field(*p) = readNumber<M>(n, key, range, ctx);
    }
  };
  s.format = [field](const WorldDescription& w) {
    const P* p = std::get_if<P>(&w.robots.controller);
    P defaults{};
    return formatValue(p != nullptr ? field(const_cast<P&>(*p)) : field(defaults));
  };
  return s;
}

template <class P, class M>
KeySpec controllerKey(std::string name, std::string unit, std::string meaning, M P::*member,
                      Range range) {
  return controllerKeyAt<P>(
      std::move(name), std::move(unit), std::move(meaning),
      [member](P& p) -> M& { return p.*member; }, range);
}

KeySpec stepsKey() {
  const std::string key = std::string(kControllerPrefix) + "steps";
  KeySpec s;
  s.info = KeyInfo{
      key, "list", "s, setSpeeds, setSpeeds", "",
      "scripted controller: timed motor commands [t, left, right], t in seconds since the trial "
      "start and strictly increasing; each command holds until the next step, the motors are "
      "off (0, 0) before the first"};
  s.controller = typeOf<ctl::ScriptedParams>();
  s.apply = [key](const YAML::Node& n, WorldDescription& w, const ParseContext& ctx) {
    auto* p = std::get_if<ctl::ScriptedParams>(&w.robots.controller);
    if (p == nullptr) wrongController(key, w, ctx);
    std::vector<ctl::ScriptStep> steps;
    if (!n.IsNull()) {
      if (!n.IsSequence()) ctx.fail(key, "a list of [t, left, right], got " + shown(n));
      const Range speed = closed(-kMaxSpeed, kMaxSpeed);
      for (std::size_t i = 0; i < n.size(); ++i) {
        const YAML::Node st = n[i];
        const std::string field = index(key, i);
        if (!st.IsSequence() || st.size() != 3)
          ctx.fail(field, "[t, left, right] (s, setSpeeds, setSpeeds)");
        const auto t = toNumber(st[0]);
        const auto left = toInteger(st[1]);
        const auto right = toInteger(st[2]);
        if (!t || *t < 0.0)
          ctx.fail(field, "[t, left, right] with t a number >= 0 s, got t = " + shown(st[0]));
        if (!left || !right || !speed.contains(static_cast<double>(*left)) ||
            !speed.contains(static_cast<double>(*right))) {
          ctx.fail(field, "[t, left, right] with left and right " + speed.describe(true) +
                              " (setSpeeds units)");
        }
        if (!steps.empty() && !(*t > steps.back().t)) {
          ctx.fail(field, "a t greater than the previous step's (" + formatNumber(steps.back().t) +
                              " s), got " + formatNumber(*t));
        }
        steps.push_back(ctl::ScriptStep{*t, static_cast<std::int16_t>(*left),
                                        static_cast<std::int16_t>(*right)});
      }
    }
    p->steps = std::move(steps);
  };
  s.format = [](const WorldDescription& w) {
    const auto* p = std::get_if<ctl::ScriptedParams>(&w.robots.controller);
    const std::vector<ctl::ScriptStep> steps =
        p != nullptr ? p->steps : ctl::ScriptedParams{}.steps;
    std::string out = "[";
    for (std::size_t i = 0; i < steps.size(); ++i) {
      out += (i ? ", [" : "[") + formatNumber(steps[i].t) + ", " + std::to_string(steps[i].left) +
             ", " + std::to_string(steps[i].right) + "]";
    }
    return out + "]";
  };
  return s;
}

KeySpec controllerTypeKey() {
  const std::string key(kControllerTypeKey);
  KeySpec s;
  s.info = KeyInfo{
      key, "string", "-", "",
      "Which controller every robot runs: constant (fixed motor commands), scripted (timed "
      "commands), wander (drive, turn away from obstacles) or oc2 (Orbital Construction 2.0, "
      "Algorithm 1 of the paper); a different type starts from that "
      "type's default parameters"};
  s.apply = [key](const YAML::Node& n, WorldDescription& w, const ParseContext& ctx) {
    const auto& types = controllerTypes();
    if (!plainScalar(n) || std::find(types.begin(), types.end(), n.Scalar()) == types.end()) {
      ctx.fail(key, "one of " + joinedControllerTypes() + ", got " + shown(n));
    }
    if (n.Scalar() != controllerTypeName(w.robots.controller)) {
      w.robots.controller = defaultController(n.Scalar());
    }
  };
  s.format = [](const WorldDescription& w) { return controllerTypeName(w.robots.controller); };
  return s;
}

KeySpec controllerMapKey() {
  const std::string key(kControllerKey);
  KeySpec s;
  s.info = KeyInfo{key, "map", "-", "",
                   "The controller every robot runs, as one map: `type` (constant, scripted, "
                   "wander or oc2) and that "
                   "type's robots.controller.* parameters; keys left out take the type's defaults "
                   "(no type: wander)"};
  s.apply = [key](const YAML::Node& n, WorldDescription& w, const ParseContext& ctx) {
    if (!n.IsNull() && !n.IsMap()) {
      ctx.fail(key, "a map with a type (one of " + joinedControllerTypes() +
                        ") and that controller's keys, got " + shown(n));
    }
    const auto items = entries(n, key, ctx);
    // A controller given as a map starts from its type's defaults: the type first, then the rest.
    w.robots.controller = RobotsDef{}.controller;
    const KeySpec* type_spec = findKeySpec(kControllerTypeKey);
    for (const auto& [name, value] : items) {
      if (name == kControllerTypeKey) type_spec->apply(value, w, ctx);
    }
    for (const auto& [name, value] : items) {
      if (name == kControllerTypeKey) continue;
      const KeySpec* spec = findKeySpec(name);
      if (spec == nullptr || spec->controller.empty()) ctx.fail(name, unknownKeyExpected(name));
      spec->apply(value, w, ctx);
    }
  };
  s.format = [](const WorldDescription& w) {
    const std::string& type = controllerTypeName(w.robots.controller);
    std::string out = "{type: " + type;
    for (const KeySpec& k : keySpecs()) {
      if (k.controller == type)
        out += ", " + k.info.key.substr(std::string(kControllerPrefix).size()) + ": " + k.format(w);
    }
    return out + "}";
  };
  return s;
}

}  // namespace

namespace {

// robots.controller: its type and the constant, scripted and wander parameters.
void addCalibrationControllerKeys(std::vector<KeySpec>& t) {
  using ctl::ConstantParams;
  using ctl::WanderParams;
  const Range speed = closed(-kMaxSpeed, kMaxSpeed);
  t.push_back(controllerMapKey());
  t.push_back(controllerTypeKey());
  t.push_back(
      controllerKey("left", "setSpeeds",
                    "left track command in Zumo32U4Motors::setSpeeds units (400 = full forward)",
                    &ConstantParams::left, speed));
  t.push_back(
      controllerKey("right", "setSpeeds",
                    "right track command in Zumo32U4Motors::setSpeeds units (400 = full forward)",
                    &ConstantParams::right, speed));
  t.push_back(stepsKey());
  t.push_back(controllerKey("cruise", "setSpeeds",
                            "forward command on both tracks while the way ahead is clear",
                            &WanderParams::cruise, speed));
  t.push_back(controllerKey("turn", "setSpeeds",
                            "command magnitude on each track (opposite signs) while spinning away",
                            &WanderParams::turn, closed(0, kMaxSpeed)));
  t.push_back(
      controllerKey("obstacle_level", "counts",
                    "front proximity reading (0..6 counts) at or above which the robot turns away",
                    &WanderParams::obstacle_level, closed(0, 6)));
  t.push_back(controllerKey(
      "turn_min", "s",
      "shortest turn-away; each turn lasts a random time between turn_min and turn_max",
      &WanderParams::turn_min, above(0)));
  t.push_back(controllerKey(
      "turn_max", "s",
      "longest turn-away; each turn lasts a random time between turn_min and turn_max",
      &WanderParams::turn_max, above(0)));
  t.push_back(controllerKey(
      "random_turn_rate", "1/s",
      "rate of spontaneous turns in open space (Poisson process); 0 = turn only at obstacles",
      &WanderParams::random_turn_rate, atLeast(0)));
}

// OC2's masks and veer actions (Algorithm 1).
void addOc2ActionKeys(std::vector<KeySpec>& t) {
  using ctl::Oc2Params;
  t.push_back(controllerKey(
      "puck_mask", "bits",
      "PUCK_MASK: orderings (bits 0..5 of Algorithm 1) in which a puck seen on the left "
      "makes the robot veer left to gather it",
      &Oc2Params::puck_mask, closed(0, 63)));
  t.push_back(
      controllerKey("align_mask", "bits",
                    "ALIGN_MASK: orderings in which the robot veers left to align with the field",
                    &Oc2Params::align_mask, closed(0, 63)));
  t.push_back(controllerKey("v_max", "m/s", "forward speed of the veer actions", &Oc2Params::v_max,
                            above(0)));
  t.push_back(controllerKey("omega_max", "rad/s", "turn rate of the veer actions",
                            &Oc2Params::omega_max, above(0)));
  t.push_back(controllerKey("slow_fraction", "-",
                            "share of v_max for the 'go slowly forwards' fallback",
                            &Oc2Params::slow_fraction, closed(0, 1)));
  t.push_back(
      controllerKey("black_threshold", "-",
                    "calibrated field value (0..1) below which R 'indicates black' (the goal band)",
                    &Oc2Params::black_threshold, closed(0, 1)));
  t.push_back(controllerKeyAt<Oc2Params>(
      "simulator_goal_rule", "-",
      "replace line 17 (R black and C >= L) by the 2D simulator's rule (C black -> veer left)",
      [](Oc2Params& p) -> bool& { return p.simulator_goal_rule; }, Range{}));
  t.push_back(controllerKeyAt<Oc2Params>(
      "black_from_current_right", "-",
      "line 17 tests the right outer sensor as read this tick, not the queued R, for 'R "
      "indicates black' (the order still uses the queued R; false: the queued R; unused with "
      "simulator_goal_rule)",
      [](Oc2Params& p) -> bool& { return p.black_from_current_right; }, Range{}));
  t.push_back(controllerKeyAt<Oc2Params>(
      "recovery", "-", "run Algorithm 1's recovery (lines 1-4)",
      [](Oc2Params& p) -> bool& { return p.recovery; }, Range{}));
}

// OC2's stuck recovery and its odometry.
void addOc2RecoveryKeys(std::vector<KeySpec>& t) {
  using ctl::Oc2Params;
  t.push_back(controllerKey(
      "recovery_window", "s",
      "recovery starts when no field reading moved more than recovery_change over this window",
      &Oc2Params::recovery_window, above(0)));
  t.push_back(controllerKey("recovery_change", "-",
                            "calibrated change (max - min) that counts as moving",
                            &Oc2Params::recovery_change, atLeast(0)));
  t.push_back(controllerKey("recovery_duration", "s", "how long a recovery reverses",
                            &Oc2Params::recovery_duration, above(0)));
  t.push_back(controllerKey("recovery_speed_min", "m/s",
                            "smallest reverse speed of a recovery (uniform draw)",
                            &Oc2Params::recovery_speed_min, atLeast(0)));
  t.push_back(controllerKey("recovery_speed_max", "m/s",
                            "largest reverse speed of a recovery (uniform draw)",
                            &Oc2Params::recovery_speed_max, atLeast(0)));
  t.push_back(controllerKey("recovery_omega_min", "rad/s",
                            "smallest turn rate of a recovery (uniform draw)",
                            &Oc2Params::recovery_omega_min, Range{}));
  t.push_back(controllerKey("recovery_omega_max", "rad/s",
                            "largest turn rate of a recovery (uniform draw)",
                            &Oc2Params::recovery_omega_max, Range{}));
  t.push_back(controllerKey(
      "recovery_stall_fraction", "-",
      "a recovery that also reads the encoders: the tracks count as stalled when they report less "
      "than this share of the commanded belt travel over the recovery window; 0 = encoders "
      "unused (the paper's recovery)",
      &Oc2Params::recovery_stall_fraction, closed(0, 1)));
  t.push_back(controllerKey(
      "recovery_encoders_gate", "-",
      "false: stalled tracks start a recovery as a frozen field does; true: a recovery needs a "
      "frozen field and stalled tracks (no effect while recovery_stall_fraction is 0)",
      &Oc2Params::recovery_encoders_gate, Range{}));
  t.push_back(controllerKey("encoder_counts_per_metre", "1/m",
                            "firmware's encoder counts per metre of belt travel (75:1 gearmotors)",
                            &Oc2Params::encoder_counts_per_metre, above(0)));
  t.push_back(controllerKeyAt<Oc2Params>(
      "gauge", "m", "firmware's track centre-to-centre distance for (v, omega) -> setSpeeds",
      [](Oc2Params& p) -> double& { return p.drive.gauge; }, above(0)));
  t.push_back(controllerKeyAt<Oc2Params>(
      "steering_efficiency", "-", "firmware's share of the track speed difference that becomes yaw",
      [](Oc2Params& p) -> double& { return p.drive.steering_efficiency; },
      Range{0, 1, true, false, {}}));
  t.push_back(controllerKeyAt<Oc2Params>(
      "full_speed", "m/s", "firmware's belt speed at setSpeeds +-400",
      [](Oc2Params& p) -> double& { return p.drive.full_speed; }, above(0)));
}

}  // namespace

void addControllerKeys(std::vector<KeySpec>& t) {
  addCalibrationControllerKeys(t);
  addOc2ActionKeys(t);
  addOc2RecoveryKeys(t);
}

}  // namespace zt::desc::detail
