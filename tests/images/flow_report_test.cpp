// The report's view of a two-way run, end to end through the files: a run with grid-flow
// snapshots (tests/io/io_test_flow.hpp, an analytic field) writes results.h5, render::load_run
// reads /flow back, and the slices it hands the figures are |u| of the planes io wrote (the
// stones' plane and the lowest cell layer, on the grid's cells); the figures of that run draw
// the grid flow and add the plan view near the bed.
#include <gtest/gtest.h>

#include "../io/io_test_flow.hpp"
#include "io/flow_files.hpp"
#include "io/summary.hpp"
#include "render/figures.hpp"

namespace fs = std::filesystem;
using namespace riprap;

namespace {

TEST(FlowReport, LoadRunReadsTheGridFlowSlicesOfResultsH5) {
  unsetenv("DISPLAY");
  const io_test::FlowRun fr = io_test::make_flow_run("report_flow");
  const auto summary = io::make_summary(fr.run.scene, fr.run.sim->view(), io::RunFacts{});
  const render::RunData r = render::load_run(fr.run.dir, summary);
  ASSERT_TRUE(r.flow.has_value());
  const fluid::Grid g = io_test::flow_grid();
  const auto& frames = fr.run.sim->frames();
  ASSERT_EQ(r.flow->side.size(), frames.size());
  ASSERT_EQ(r.flow->plan.size(), frames.size());
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const render::FlowSlice& side = r.flow->side[k];
    const render::FlowSlice& plan = r.flow->plan[k];
    EXPECT_EQ(r.flow->time[k], frames[k].time);
    EXPECT_NEAR(side.position, io::stone_plane_y(frames[k], g), 1e-12);  // after clamping
    EXPECT_EQ(plan.position, g.origin.z() + 0.5 * g.h[2]);
    EXPECT_EQ(side.a0, g.origin.x());
    EXPECT_EQ(side.b0, g.origin.z());
    EXPECT_EQ(plan.b0, g.origin.y());
    EXPECT_EQ(side.da, g.h[0]);
    EXPECT_EQ(side.db, g.h[2]);
    EXPECT_EQ(plan.db, g.h[1]);
    ASSERT_EQ(side.na, g.n[0]);
    ASSERT_EQ(side.nb, g.n[2]);
    ASSERT_EQ(plan.nb, g.n[1]);
    const io::FlowPlane ps = io::flow_plane(fr.flows[k], 1, side.position);
    const io::FlowPlane pp = io::flow_plane(fr.flows[k], 2, plan.position);
    for (std::size_t q = 0; q < side.speed.size(); ++q)
      ASSERT_NEAR(side.speed[q], ps.velocity[q].norm(), 1e-15) << "frame " << k << " cell " << q;
    for (std::size_t q = 0; q < plan.speed.size(); ++q)
      ASSERT_NEAR(plan.speed[q], pp.velocity[q].norm(), 1e-15) << "frame " << k << " cell " << q;
  }
  const auto figs = render::render_run_figures(r, fr.run.dir / "figures");
  bool plan = false;
  for (const auto& f : figs) {
    plan = plan || f.key == "flow_plan";
    if (f.key.rfind("side_view", 0) == 0) {
      EXPECT_NE(f.caption.find("of the grid"), std::string::npos) << f.caption;
    }
  }
  EXPECT_TRUE(plan);
  fs::remove_all(fr.run.dir);
}

}  // namespace
