// physics.*: step rate, solver and contact parameters.
#include "description/detail/key_kinds.hpp"

namespace zt::desc::detail {

namespace {

// The step rate, solver and contact materials.
void addSolverKeys(std::vector<KeySpec>& t) {
  t.push_back(numberKey("physics.rate", "Hz",
                        "Fixed physics step rate; a trial takes a whole number of steps",
                        ZT_FIELD(physics.rate), above(0)));
  t.push_back(numberKey(
      "physics.solver_iterations", "-",
      "Bullet constraint solver iterations per step; more gives stiffer contacts and costs time",
      ZT_FIELD(physics.solver_iterations), atLeast(1)));
  t.push_back(numberKey("physics.contact_erp", "-",
                        "Share of a contact's penetration removed per step by the split-impulse "
                        "pass (Bullet m_erp2); 1 removes it all, without adding velocity",
                        ZT_FIELD(physics.contact_erp), closed(0, 1)));
  t.push_back(numberKey("physics.warmstart_factor", "-",
                        "Share of each contact's last-step impulse the solver starts from (Bullet "
                        "m_warmstartingFactor); 1 carries it over whole",
                        ZT_FIELD(physics.warmstart_factor), closed(0, 1)));
  t.push_back(numberKey("physics.puck_friction", "-",
                        "Friction coefficient of a puck (ABS) on the screen film",
                        ZT_FIELD(physics.puck_friction), atLeast(0)));
  t.push_back(numberKey("physics.puck_puck_friction", "-", "Friction coefficient between two pucks",
                        ZT_FIELD(physics.puck_puck_friction), atLeast(0)));
  t.push_back(
      numberKey("physics.skirt_friction", "-",
                "Friction coefficient of a robot's foam-board skirt against pucks and tracks",
                ZT_FIELD(physics.skirt_friction), atLeast(0)));
  t.push_back(numberKey("physics.skirt_skirt_friction", "-",
                        "Friction coefficient between the foam-board skirts of two robots",
                        ZT_FIELD(physics.skirt_skirt_friction), atLeast(0)));
  t.push_back(numberKey("physics.wall_friction", "-", "Friction coefficient of the arena walls",
                        ZT_FIELD(physics.wall_friction), atLeast(0)));
  t.push_back(numberKey("physics.restitution", "-",
                        "Coefficient of restitution of every contact: 0 = no bounce, 1 = elastic",
                        ZT_FIELD(physics.restitution), closed(0, 1)));
}

// Collision detection: thresholds, margins, speculative contacts, sleeping.
void addContactKeys(std::vector<KeySpec>& t) {
  t.push_back(numberKey(
      "physics.contact_breaking_threshold", "m",
      "Distance at which Bullet drops a persistent contact point (gContactBreakingThreshold)",
      ZT_FIELD(physics.contact_breaking_threshold), above(0)));
  t.push_back(
      numberKey("physics.broadphase_margin", "m",
                "Margin added around each body's bounding box in Bullet's broadphase (gDbvtMargin)",
                ZT_FIELD(physics.broadphase_margin), atLeast(0)));
  t.push_back(numberKey("physics.collision_margin", "m",
                        "Bullet collision margin of convex hulls and boxes",
                        ZT_FIELD(physics.collision_margin), atLeast(0)));
  t.push_back(numberKey(
      "physics.speculative_steps", "-",
      "Polyhedra that could meet within this many time steps, at their current velocities, get "
      "contact points before they touch, so that a fast approach stops at contact instead of "
      "overlapping; 0 = Bullet's SAT alone (contacts only once touching)",
      ZT_FIELD(physics.speculative_steps), atLeast(0)));
  t.push_back(numberKey("physics.max_contact_depth", "m",
                        "A contact point deeper than this is a collision-detection failure and is "
                        "dropped (counted as rejected_contacts in summary.json)",
                        ZT_FIELD(physics.max_contact_depth), above(0)));
  t.push_back(boolKey(
      "physics.sleeping",
      "Let resting bodies sleep (not simulated until touched): faster, and pucks at rest stay "
      "exactly still",
      ZT_FIELD(physics.sleeping)));
}

// physics.fidelity and what physics.fast.* changes.
void addFidelityKeys(std::vector<KeySpec>& t) {
  t.push_back(choiceKey(
      "physics.fidelity",
      "How Bullet is used: full (the validation model) or fast (the physics.fast.* settings "
      "replace physics.rate and physics.solver_iterations; for sweeps and calibration, "
      "held equivalent on outcomes in docs/equivalence/)",
      ZT_FIELD(physics.fidelity),
      std::vector<std::pair<std::string, Fidelity>>{{"full", Fidelity::Full},
                                                    {"fast", Fidelity::Fast}}));
  t.push_back(numberKey("physics.fast.rate", "Hz",
                        "physics.rate when physics.fidelity is fast (docs/fidelity.md)",
                        ZT_FIELD(physics.fast.rate), above(0)));
  t.push_back(numberKey("physics.fast.solver_iterations", "-",
                        "physics.solver_iterations when physics.fidelity is fast",
                        ZT_FIELD(physics.fast.solver_iterations), atLeast(1)));
  t.push_back(numberKey("physics.fast.cylinder_sides", "-",
                        "With physics.fidelity fast, faces of the prism each collision cylinder "
                        "(the skirt circle, the camera collar) collides as; full uses 32",
                        ZT_FIELD(physics.fast.cylinder_sides), closed(3, 256)));
  t.push_back(boolKey("physics.fast.planar",
                      "With physics.fidelity fast, robots and pucks turn about the vertical "
                      "only (no pitch or roll); off by default: it breaks the track drive, "
                      "docs/fidelity.md",
                      ZT_FIELD(physics.fast.planar)));
  t.push_back(numberKey("physics.fast.wall_height", "m",
                        "With physics.fidelity fast, each arena wall collides as a box reaching at "
                        "least this high above the screen (grown upwards; 0 = the URDF's)",
                        ZT_FIELD(physics.fast.wall_height), atLeast(0)));
  t.push_back(numberKey("physics.fast.wall_thickness", "m",
                        "With physics.fidelity fast, each arena wall collides as a box at least "
                        "this thick (grown outwards, its inner face kept, and as far past the "
                        "corners and below the screen; 0 = the URDF's)",
                        ZT_FIELD(physics.fast.wall_thickness), atLeast(0)));
  t.push_back(numberKey("physics.fast.restitution_threshold", "m/s",
                        "With physics.fidelity fast, approach speed below which a contact does not "
                        "bounce (physics.restitution applies above it); full uses Bullet's 0.2",
                        ZT_FIELD(physics.fast.restitution_threshold), atLeast(0)));
  t.push_back(boolKey("physics.fast.plain_pucks",
                      "With physics.fidelity fast, a puck of one collision shape collides as "
                      "that shape, not a compound, its centre of mass moved to the shape's "
                      "centre; off by default, docs/fidelity.md",
                      ZT_FIELD(physics.fast.plain_pucks)));
  t.push_back(boolKey("physics.fast.gliding_pucks",
                      "With physics.fidelity fast, pucks glide in the screen's plane: no screen "
                      "contact, its friction on their weight applied to their speed and spin "
                      "each step (on by default); docs/fidelity.md",
                      ZT_FIELD(physics.fast.gliding_pucks)));
  t.push_back(boolKey("physics.fast.flat_puck_contacts",
                      "With physics.fidelity fast and gliding pucks, a puck's contacts are found "
                      "in the screen's plane (outlines seen from above clipped in 2-D, level "
                      "normals); docs/fidelity.md",
                      ZT_FIELD(physics.fast.flat_puck_contacts)));
  t.push_back(boolKey("physics.fast.flat_robot_contacts",
                      "With physics.fidelity fast, robots meet each other and the walls in the "
                      "screen's plane, as physics.fast.flat_puck_contacts does for pucks; "
                      "docs/fidelity.md",
                      ZT_FIELD(physics.fast.flat_robot_contacts)));
  t.push_back(boolKey("physics.fast.screen_plane_contacts",
                      "With physics.fidelity fast, bodies meet the screen at its top face: each "
                      "collision shape's vertices (a sphere's lowest point) at or below it, found "
                      "by height; docs/fidelity.md",
                      ZT_FIELD(physics.fast.screen_plane_contacts)));
}

}  // namespace

void addPhysicsKeys(std::vector<KeySpec>& t) {
  addSolverKeys(t);
  addContactKeys(t);
  addFidelityKeys(t);
}

}  // namespace zt::desc::detail
