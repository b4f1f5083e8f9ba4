// The two-way run loop (issue 12): the output cadence changes no physical result (SPEC: "output
// cadence, thread count and checkpointing never change a physical result"), and a run stopped
// at a checkpoint and resumed from its state is bit-identical to the straight run (the grid
// solver's fields, the exchange waiting for the next fluid step, the audit and the clocks are in
// the state). The three-stone throw of tests/support/two_way_scene.hpp.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "common/archive.hpp"
#include "coupling/simulation.hpp"
#include "scene/scene.hpp"
#include "two_way_scene.hpp"

namespace riprap {
namespace {

scene::Scene small_scene(double fps) {
  return test::three_stone_scene(fps);
}

std::unique_ptr<coupling::Simulation> make(const scene::Scene& sc) {
  auto sim = test::make_run(sc);
  EXPECT_NE(sim->two_way(), nullptr);
  return sim;
}

void expect_same_state(const coupling::Simulation& a, const coupling::Simulation& b) {
  ASSERT_EQ(a.particles().size(), b.particles().size());
  for (std::size_t i = 0; i < a.particles().size(); ++i) {
    EXPECT_EQ(a.particles().x[i], b.particles().x[i]) << "position of stone " << i;
    EXPECT_EQ(a.particles().v[i], b.particles().v[i]) << "velocity of stone " << i;
    EXPECT_EQ(a.particles().omega[i], b.particles().omega[i]) << "spin of stone " << i;
    EXPECT_EQ(a.tracks()[i].landing_time, b.tracks()[i].landing_time) << "stone " << i;
  }
  EXPECT_EQ(a.time(), b.time());
  const auto& ta = a.two_way()->totals();
  const auto& tb = b.two_way()->totals();
  EXPECT_EQ(ta.fluid_steps, tb.fluid_steps);
  EXPECT_EQ(ta.pressure_iterations, tb.pressure_iterations);
  EXPECT_EQ(ta.audit_max, tb.audit_max);
  const fluid::FlowSnapshot fa = fluid::snapshot(a.two_way()->solver());
  const fluid::FlowSnapshot fb = fluid::snapshot(b.two_way()->solver());
  EXPECT_EQ(fa.velocity, fb.velocity) << "grid velocity at the end";
  EXPECT_EQ(fa.pressure, fb.pressure) << "grid pressure at the end";
}

TEST(TwoWayRun, FrameRateChangesNoResult) {
  // 20 frames/s puts a frame on every 5th outer step (fluid.dt_max = 0.02 s); 7 frames/s puts
  // most frames between outer steps (recorded from a copy advanced ahead).
  auto a = make(small_scene(20.0));
  auto b = make(small_scene(7.0));
  while (!a->finished()) a->advance_frame();
  while (!b->finished()) b->advance_frame();
  std::printf("fluid steps %lld / %lld, frames %zu / %zu\n",
              static_cast<long long>(a->two_way()->totals().fluid_steps),
              static_cast<long long>(b->two_way()->totals().fluid_steps), a->frames().size(),
              b->frames().size());
  EXPECT_GT(a->frames().size(), b->frames().size());
  EXPECT_EQ(a->two_way()->flow_frames_recorded(), a->frames().size());
  EXPECT_EQ(b->two_way()->flow_frames_recorded(), b->frames().size());
  // streamed: released snapshots are gone, the latest stays (results.h5 /flow/last)
  const std::size_t n = b->frames().size();
  ASSERT_NE(b->flow_frame(0), nullptr);
  b->release_flow_frames(n);
  EXPECT_EQ(b->flow_frame(0), nullptr);
  EXPECT_EQ(b->flow_frame(n - 2), nullptr);
  ASSERT_NE(b->flow_frame(n - 1), nullptr);
  EXPECT_EQ(b->flow_frame(n - 1)->time, b->frames().back().time);
  expect_same_state(*a, *b);
}

TEST(TwoWayRun, ResumedFromItsStateIsBitIdentical) {
  const scene::Scene sc = small_scene(10.0);
  auto straight = make(sc);
  while (!straight->finished()) straight->advance_frame();

  auto first = make(sc);
  for (int k = 0; k < 6; ++k) first->advance_frame();  // stop at t = 0.6 s
  ArchiveWriter w;
  first->save_state(w);
  auto resumed = make(sc);
  ArchiveReader r(w.bytes());
  resumed->restore_state(r, first->frames());  // holds no snapshot of the restored frames
  EXPECT_TRUE(r.at_end());
  while (!resumed->finished()) resumed->advance_frame();

  expect_same_state(*straight, *resumed);
  ASSERT_EQ(straight->frames().size(), resumed->frames().size());
  for (std::size_t k = 0; k < straight->frames().size(); ++k) {
    EXPECT_EQ(straight->frames()[k].time, resumed->frames()[k].time) << "frame " << k;
    EXPECT_EQ(straight->frames()[k].x, resumed->frames()[k].x) << "frame " << k;
    EXPECT_EQ(straight->frames()[k].fluid_force, resumed->frames()[k].fluid_force) << "frame " << k;
    if (k < first->frames().size()) {
      EXPECT_EQ(resumed->flow_frame(k), nullptr) << "flow frame " << k;
      continue;
    }
    ASSERT_NE(resumed->flow_frame(k), nullptr) << "flow frame " << k;
    EXPECT_EQ(straight->flow_frame(k)->velocity, resumed->flow_frame(k)->velocity)
        << "flow frame " << k;
  }
}

TEST(TwoWayRun, ResumeOfAOneWayStateIntoATwoWayRunIsRefused) {
  const scene::Scene two = small_scene(10.0);
  scene::Scene one = scene::load_scene_file(
      std::string(RIPRAP_SOURCE_DIR) + "/samples/single-stone.json",
      {"fluid.coupling=one_way", "water.depth=4", "release.position=[0.5, 0.0, 3.0]",
       "domain.x=[-1.0, 4.0]", "domain.y=[-1.0, 1.0]",
       "stones.gradation.table=[{\"mass\": 16, \"density\": 2650, \"count\": 3}]",
       "release.preset=bag", "release.solid_fraction=0.3", "time.end=1.3"});
  const auto stones = scene::make_stones(one);
  coupling::Simulation a(scene::make_one_way_model(one), stones, scene::make_run_controls(one),
                         scene::make_contact_setup(one, stones.size()));
  a.advance_frame();
  ArchiveWriter w;
  a.save_state(w);
  auto b = make(two);
  ArchiveReader r(w.bytes());
  EXPECT_THROW(b->restore_state(r, a.frames()), CheckpointError);
}

}  // namespace
}  // namespace riprap
