// The grid's inflow and outflow faces follow the scene's current direction (scene/models.cpp
// make_two_way_setup): inlet on the upstream side faces, outlet (fixed pressure) on the
// downstream ones, slip where the current runs along a face. A uniform current through a box
// with slip bed and surface is an exact steady solution of the discrete equations (equal
// fluxes in and out of every cell, no gradient), so after many steps it must still be the
// uniform current of the scene's direction to round-off: a wrong outlet link on a low side or
// a y face would show as a pressure gradient or a cross flow.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "fluid/piso.hpp"
#include "scene/scene.hpp"

namespace riprap {
namespace {

using fluid::BcType;

struct Case {
  double deg;
  std::array<BcType, 4> faces;  // x_min, x_max, y_min, y_max
};

TEST(TwoWayCurrentDirection, InletAndOutletFacesFollowTheCurrent) {
  const Case cases[] = {
      {0.0, {BcType::inlet, BcType::outlet, BcType::slip, BcType::slip}},
      {90.0, {BcType::slip, BcType::slip, BcType::inlet, BcType::outlet}},
      {180.0, {BcType::outlet, BcType::inlet, BcType::slip, BcType::slip}},
      {-90.0, {BcType::slip, BcType::slip, BcType::outlet, BcType::inlet}},
      {45.0, {BcType::inlet, BcType::outlet, BcType::inlet, BcType::outlet}},
      {210.0, {BcType::outlet, BcType::inlet, BcType::outlet, BcType::inlet}},
  };
  const double U = 1.2;
  for (const Case& c : cases) {
    const scene::Scene s = scene::load_scene_file(
        RIPRAP_SOURCE_DIR "/samples/single-stone.json",
        {"current.profile=uniform", "current.mean_speed=" + std::to_string(U),
         "current.direction_deg=" + std::to_string(c.deg), "domain.x=[-3, 3]", "domain.y=[-2, 2]",
         "water.depth=3", "release.position=[0, 0, 2.5]", "fluid.coupling=two_way",
         "fluid.cell_size=0.25"});
    coupling::TwoWaySetup tw = scene::make_two_way_setup(s, scene::make_stones(s));
    ASSERT_TRUE(tw.enabled);
    for (int f = 0; f < 4; ++f)
      EXPECT_EQ(static_cast<int>(tw.fluid.boundary.face[f].type), static_cast<int>(c.faces[f]))
          << c.deg << " deg, face " << f;
    EXPECT_EQ(tw.fluid.boundary.face[4].type, BcType::wall_function);
    // the uniform current through the box (slip bed: no wall layer to develop)
    tw.fluid.boundary.face[4] = fluid::FaceBc{BcType::slip};
    fluid::FluidSolver solver(tw.fluid);
    const double a = c.deg * kPi / 180.0;
    const Vec3 u0(U * std::cos(a), U * std::sin(a), 0.0);
    solver.set_velocity([&](const Vec3&) { return u0; });
    // a disturbed start: the boundaries must drive it back to the uniform current
    fluid::CellSources& src = solver.sources();
    for (auto& f : src.body_force) f = Vec3(0.3, -0.2, 0.1);
    for (int n = 0; n < 5; ++n) solver.step(0.05);
    for (auto& f : src.body_force) f = Vec3::Zero();
    for (int n = 0; n < 200; ++n) solver.step(0.05);
    const fluid::Grid& g = solver.grid();
    double err = 0.0;
    for (int k = 0; k < g.n[2]; ++k)
      for (int j = 0; j < g.n[1]; ++j)
        for (int i = 0; i < g.n[0]; ++i)
          err = std::max(err, (solver.cell_velocity(i, j, k) - u0).norm());
    std::printf("current %6.1f deg: faces %d %d %d %d, max |u - U| / U after 10 s = %.2e\n", c.deg,
                static_cast<int>(c.faces[0]), static_cast<int>(c.faces[1]),
                static_cast<int>(c.faces[2]), static_cast<int>(c.faces[3]), err / U);
    EXPECT_LT(err, 1e-3 * U) << c.deg << " deg";
  }
}

}  // namespace
}  // namespace riprap
