// update() must not allocate (firmware rule): this test binary replaces the global operator new and
// counts the allocations made while controllers run.
#include <gtest/gtest.h>

#include <cstddef>
#include <cstdlib>
#include <new>

#include "control/constant.hpp"
#include "control/oc2.hpp"
#include "control/scripted.hpp"
#include "control/wander.hpp"

namespace {
std::size_t g_allocations = 0;
volatile long g_sink = 0;  // keeps the commands observable
}  // namespace

// Every non-aligned form, so that no allocation escapes the count and new/delete pairs match.
void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  return operator new(size);
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  ++g_allocations;
  return std::malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept {
  return operator new(size, tag);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}

namespace zt::ctl {
namespace {

std::size_t allocationsDuring(Controller& controller) {
  const std::size_t before = g_allocations;
  for (long k = 0; k < 100000; ++k) {
    Readings readings;
    readings.time = 0.01 * static_cast<double>(k);
    readings.dt = 0.01;
    readings.prox_left_leds = static_cast<std::uint8_t>(k % 7);
    readings.prox_right_leds = static_cast<std::uint8_t>((k / 5) % 7);
    const MotorCommand command = controller.update(readings);
    g_sink = g_sink + command.left - command.right;
  }
  return g_allocations - before;
}

// OC 2.0 through all its branches: changing field readings with every camera combination, and
// frozen stretches long enough to start recoveries (and to wrap the history ring).
std::size_t oc2AllocationsDuring(Oc2Controller& controller, bool branches_seen[7]) {
  const std::size_t before = g_allocations;
  for (long k = 0; k < 100000; ++k) {
    Readings readings;
    readings.time = 0.02 * static_cast<double>(k);
    readings.dt = 0.02;
    const bool frozen = (k / 1000) % 3 == 2;
    const long j = frozen ? 0 : k;
    readings.left = static_cast<float>((j * 7) % 11) / 10.0f;
    readings.centre = static_cast<float>((j * 3) % 13) / 12.0f;
    readings.right = static_cast<float>((j * 5) % 17) / 16.0f;
    readings.right_now = static_cast<float>((j * 11) % 17) / 16.0f;
    readings.puck_left = (k / 2) % 2 == 1;
    readings.robot_left = (k / 4) % 2 == 1;
    readings.robot_right = (k / 8) % 2 == 1;
    const MotorCommand command = controller.update(readings);
    g_sink = g_sink + command.left - command.right;
    branches_seen[static_cast<int>(controller.lastBranch())] = true;
  }
  return g_allocations - before;
}

TEST(Controllers, ControllersDoNotAllocateInUpdate) {
  ConstantController constant(ConstantParams{.left = 100, .right = 100});
  ScriptedParams script;
  for (int i = 0; i < 50; ++i) {
    script.steps.push_back(ScriptStep{.t = 10.0 * i,
                                      .left = static_cast<std::int16_t>(i),
                                      .right = static_cast<std::int16_t>(-i)});
  }
  const std::size_t before_construction = g_allocations;
  ScriptedController scripted(script);
  ASSERT_GT(g_allocations, before_construction) << "the counter must see the copy of the steps";
  WanderParams wander_params;
  wander_params.seed = 5;
  WanderController wander(wander_params);
  EXPECT_EQ(allocationsDuring(constant), 0u);
  EXPECT_EQ(allocationsDuring(scripted), 0u);
  EXPECT_EQ(allocationsDuring(wander), 0u);
  Oc2Params oc2_params;
  oc2_params.seed = 5;
  Oc2Controller oc2(oc2_params);
  EXPECT_EQ(allocationsDuring(oc2), 0u);
  bool branches_seen[7] = {};
  EXPECT_EQ(oc2AllocationsDuring(oc2, branches_seen), 0u);
  for (int b = 1; b < 7; ++b) {
    EXPECT_TRUE(branches_seen[b]) << "branch " << oc2BranchName(static_cast<Oc2Branch>(b));
  }
}

}  // namespace
}  // namespace zt::ctl
