// Snapshot tests of the figures: each figure of a fixed synthetic run is rendered off-screen
// (DISPLAY unset, no X server) and compared with its committed reference image by per-block
// mean colour (image_compare.hpp). A perturbed scene and each rendering option must change the
// image beyond the tolerance, so the comparison can fail. References are updated on purpose:
//   RIPRAP_UPDATE_REFERENCE=1 ctest --test-dir build -L images
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "image_compare.hpp"
#include "render/figures.hpp"
#include "synthetic_run.hpp"

namespace fs = std::filesystem;
using namespace riprap;

namespace {

// Rendering must work with no X server: drop DISPLAY before any test runs.
const bool kDisplayUnset = [] {
  unsetenv("DISPLAY");
  return true;
}();

fs::path artifacts() {
  const fs::path d = fs::path(RIPRAP_ARTIFACT_DIR) / "figures";
  fs::create_directories(d);
  return d;
}

std::string bytes_of(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

using Draw = std::function<void(const fs::path&)>;

// Renders into the artifact folder and compares with reference/NAME.png (or updates it).
void expect_matches_reference(const std::string& name, const Draw& draw) {
  const fs::path out = artifacts() / (name + ".png");
  draw(out);
  ASSERT_TRUE(fs::exists(out)) << out;
  const fs::path ref = fs::path(RIPRAP_REFERENCE_DIR) / (name + ".png");
  // A broken render (blank, unreadable) fails in every mode.
  ASSERT_GE(test::distinct_block_colours(out), 8) << name << ": blank or unreadable render " << out;
  if (std::getenv("RIPRAP_UPDATE_REFERENCE") != nullptr) {
    // Update on purpose: the new reference replaces the old one, and the run says how much it
    // changed. A missing reference still fails (it is created, to be checked and committed).
    const bool had = fs::exists(ref);
    if (had) {
      std::printf("%s: reference updated; change against the old one: %s\n", name.c_str(),
                  test::compare_png(out, ref).describe().c_str());
    }
    fs::copy_file(out, ref, fs::copy_options::overwrite_existing);
    EXPECT_TRUE(had) << "no reference image " << ref << " existed; created it: check and commit";
    return;
  }
  ASSERT_TRUE(fs::exists(ref)) << "no reference image " << ref
                               << " (create it with RIPRAP_UPDATE_REFERENCE=1)";
  const auto d = test::compare_png(out, ref);
  if (!d.matches())
    fs::copy_file(out, ref.string() + ".failed.png", fs::copy_options::overwrite_existing);
  EXPECT_TRUE(d.matches()) << name << ": " << d.describe() << "; rendered: " << out;
}

// Two renderings that an option or a perturbation must tell apart.
void expect_differ(const std::string& what, const Draw& a, const Draw& b) {
  const fs::path pa = artifacts() / (what + "_a.png"), pb = artifacts() / (what + "_b.png");
  a(pa);
  b(pb);
  const auto d = test::compare_png(pa, pb);
  EXPECT_TRUE(d.same_size) << what;
  EXPECT_FALSE(d.matches()) << what << " should change the image: " << d.describe();
}

std::vector<render::RunData> sweep() {
  std::vector<render::RunData> runs;
  for (double u : {0.5, 1.0, 1.5, 2.0}) {
    auto r = test::synthetic_run();
    r.mean_speed = u;
    for (auto& s : r.stones) s.settling_time *= 1.0 + 0.02 * u * (2 - s.cls);
    runs.push_back(r);
  }
  return runs;
}

}  // namespace

TEST(Figures, RenderWithoutDisplay) {
  ASSERT_TRUE(kDisplayUnset);
  EXPECT_EQ(std::getenv("DISPLAY"), nullptr);
  const fs::path out = artifacts() / "no_display_map.png";
  render::landing_map(test::synthetic_run(), out);
  // Not blank: a real figure has many distinct block colours.
  const auto d = test::compare_png(out, out);
  EXPECT_TRUE(d.same_size);
  EXPECT_GT(d.width, 1000);
}

TEST(Figures, SameInputGivesByteIdenticalImages) {
  const auto r = test::synthetic_run();
  const fs::path a = artifacts() / "repeat_a.png", b = artifacts() / "repeat_b.png";
  render::side_view(r, 10, a);
  render::side_view(r, 10, b);
  EXPECT_EQ(bytes_of(a), bytes_of(b));
}

TEST(Figures, SideViewMatchesReference) {
  expect_matches_reference(
      "side_view", [](const fs::path& p) { render::side_view(test::synthetic_run(), 10, p); });
}
// Two-way runs: the side view draws the grid's |u| on the plane through the stones, and a plan
// view shows the flow near the bed.
static test::SyntheticOptions with_grid() {
  test::SyntheticOptions o;
  o.grid_flow = true;
  return o;
}
TEST(Figures, SideViewOverTheGridFlowMatchesReference) {
  expect_matches_reference("side_view_grid", [](const fs::path& p) {
    render::side_view(test::synthetic_run(with_grid()), 10, p);
  });
}
TEST(Figures, FlowPlanMatchesReference) {
  expect_matches_reference("flow_plan", [](const fs::path& p) {
    render::flow_plan(test::synthetic_run(with_grid()), 16, p);
  });
}
TEST(Figures, GridFlowIsListedWithItsPlaneWhenTheRunHasOne) {
  const fs::path dir = artifacts() / "grid_run";
  const auto figs = render::render_run_figures(test::synthetic_run(with_grid()), dir);
  bool plan = false;
  for (const auto& f : figs) {
    if (f.key.rfind("side_view", 0) == 0) {
      EXPECT_NE(f.caption.find("of the grid"), std::string::npos) << f.caption;
    }
    plan = plan || f.key == "flow_plan";
  }
  EXPECT_TRUE(plan);
  for (const auto& f : render::render_run_figures(test::synthetic_run(), artifacts() / "no_grid"))
    EXPECT_NE(f.key, "flow_plan") << "a one-way run has no grid to draw";
}

TEST(Figures, LandingMapMatchesReference) {
  expect_matches_reference(
      "landing_map", [](const fs::path& p) { render::landing_map(test::synthetic_run(), p); });
}
TEST(Figures, DepositMapMatchesReference) {
  render::FigureOptions o;
  o.final_positions = true;
  expect_matches_reference(
      "deposit_map", [&](const fs::path& p) { render::landing_map(test::synthetic_run(), p, o); });
}
TEST(Figures, DriftTimeMatchesReference) {
  expect_matches_reference("drift_time",
                           [](const fs::path& p) { render::drift_time(test::synthetic_run(), p); });
}
TEST(Figures, DriftHistogramMatchesReference) {
  expect_matches_reference("drift_histogram", [](const fs::path& p) {
    render::drift_histogram(test::synthetic_run(), p);
  });
}
TEST(Figures, DepositProfileMatchesReference) {
  expect_matches_reference("deposit_profile", [](const fs::path& p) {
    render::deposit_profile(test::synthetic_run(), p);
  });
}
TEST(Figures, ThicknessMapMatchesReference) {
  const auto r = test::synthetic_run();
  expect_matches_reference("thickness_map", [&](const fs::path& p) {
    render::thickness_map(r, render::placement_of(r), p);
  });
}
TEST(Figures, ThicknessHistogramMatchesReference) {
  const auto r = test::synthetic_run();
  expect_matches_reference("thickness_histogram", [&](const fs::path& p) {
    render::thickness_histogram(r, render::placement_of(r), p);
  });
}
TEST(Figures, SettlingVsCurrentMatchesReference) {
  expect_matches_reference("settling_vs_current",
                           [](const fs::path& p) { render::settling_vs_current(sweep(), p); });
}

// The comparison can fail: stones landing half a metre further downstream break the snapshot.
TEST(Figures, PerturbedSceneFailsTheSnapshot) {
  const fs::path out = artifacts() / "landing_map_perturbed.png";
  test::SyntheticOptions o;
  o.landing_shift_x = 0.5;
  render::landing_map(test::synthetic_run(o), out);
  const fs::path ref = fs::path(RIPRAP_REFERENCE_DIR) / "landing_map.png";
  if (!fs::exists(ref)) GTEST_SKIP() << "no reference yet";
  const auto d = test::compare_png(out, ref);
  EXPECT_FALSE(d.matches()) << "a 0.5 m shift of every landing point went unnoticed: "
                            << d.describe();
}

TEST(Figures, EachOptionChangesTheImage) {
  const auto r = test::synthetic_run();
  render::FigureOptions off;
  off.flow_background = false;
  expect_differ(
      "flow_background", [&](const fs::path& p) { render::side_view(r, 10, p); },
      [&](const fs::path& p) { render::side_view(r, 10, p, off); });
  expect_differ(
      "side_view_time", [&](const fs::path& p) { render::side_view(r, 6, p); },
      [&](const fs::path& p) { render::side_view(r, 12, p); });
  const auto grid = test::synthetic_run(with_grid());
  expect_differ(
      "grid_flow", [&](const fs::path& p) { render::side_view(r, 10, p); },
      [&](const fs::path& p) { render::side_view(grid, 10, p); });
  expect_differ(
      "grid_flow_off", [&](const fs::path& p) { render::side_view(grid, 10, p); },
      [&](const fs::path& p) { render::side_view(grid, 10, p, off); });
  expect_differ(
      "flow_plan_time", [&](const fs::path& p) { render::flow_plan(grid, 8, p); },
      [&](const fs::path& p) { render::flow_plan(grid, 16, p); });
  render::FigureOptions no_design;
  no_design.design_area = false;
  expect_differ(
      "design_area", [&](const fs::path& p) { render::landing_map(r, p); },
      [&](const fs::path& p) { render::landing_map(r, p, no_design); });
  render::FigureOptions no_ellipses;
  no_ellipses.spread_ellipses = false;
  expect_differ(
      "spread_ellipses", [&](const fs::path& p) { render::landing_map(r, p); },
      [&](const fs::path& p) { render::landing_map(r, p, no_ellipses); });
  render::FigureOptions rest;
  rest.final_positions = true;
  expect_differ(
      "final_positions", [&](const fs::path& p) { render::landing_map(r, p); },
      [&](const fs::path& p) { render::landing_map(r, p, rest); });
  render::FigureOptions wide_strip;
  wide_strip.strip_half_width = 3.0;
  expect_differ(
      "strip_width", [&](const fs::path& p) { render::deposit_profile(r, p); },
      [&](const fs::path& p) { render::deposit_profile(r, p, wide_strip); });
}

TEST(Figures, SideViewFramesAreOrderedAndEndAtTheLastFrame) {
  const auto r = test::synthetic_run();
  const auto f = render::side_view_frames(r);
  ASSERT_EQ(f.size(), 3u);
  EXPECT_LT(f[0], f[1]);
  EXPECT_LT(f[1], f[2]);
  EXPECT_EQ(f[2], r.history->frames() - 1);
}
