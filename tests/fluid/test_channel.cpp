// Channel flows with an inlet and an outlet:
//  - laminar plane Poiseuille flow: a uniform inflow U between no-slip plates develops into
//    u(z) = 1.5 U (1 - (2z/H - 1)^2) (e.g. White, Viscous Fluid Flow, 3rd ed., eq. 3-34);
//  - a non-uniform fluid fraction alpha(y, z) with no exchange keeps a uniform flow uniform
//    (the alpha terms of eq. (1)-(2) are consistent), models A and B;
//  - an open channel over a rough bed (Nikuradse wall function) with the mixing-length eddy
//    viscosity keeps the log law u = (u*/kappa) ln(30 z / k_s) (Nikuradse 1933) when driven by
//    the body force u*^2 / H that balances the bed shear.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fluid_cases.hpp"

namespace riprap::fluid {
namespace {

FluidSpec channel(double length, double depth, double h, double nu) {
  FluidSpec s = test::box_spec(length, h, depth, h, nu);
  s.boundary.face[0] = FaceBc{BcType::inlet};
  s.boundary.face[1] = FaceBc{BcType::outlet};
  s.current.profile = ProfileKind::uniform;
  s.current.mean_speed = 1.0;
  return s;
}

TEST(FluidChannel, PoiseuilleProfileWithinHalfPercent) {
  const double H = 1.0, h = H / 20;
  FluidSpec s = channel(8.0, H, h, 0.1);  // Re = U H / nu = 10
  s.boundary.face[4] = FaceBc{BcType::no_slip};
  s.boundary.face[5] = FaceBc{BcType::no_slip};
  FluidSolver fs(s);
  fs.set_velocity([](const Vec3&) { return Vec3(1.0, 0.0, 0.0); });
  double max_cont = 0.0;
  while (fs.time() < 25.0) max_cont = std::max(max_cont, fs.step().continuity_residual);
  EXPECT_LE(max_cont, 1e-6);
  const Grid& g = fs.grid();
  const int i = int(6.0 / g.h[0]);  // x = 6 H, past the entrance length (~ (0.6 + 0.05 Re) H)
  double worst = 0.0;
  for (int k = 0; k < g.n[2]; ++k) {
    const double z = (k + 0.5) * g.h[2];
    const double exact = 1.5 * (1.0 - std::pow(2.0 * z / H - 1.0, 2));
    worst = std::max(worst, std::abs(fs.face_velocity(0, i, 0, k) - exact) / 1.5);
  }
  std::printf("Poiseuille: max |u - u_exact| / u_max = %.4f %%\n", 100 * worst);
  EXPECT_LT(worst, 0.005);
}

TEST(FluidChannel, NonUniformFluidFractionKeepsUniformFlowUniform) {
  for (CouplingModel model : {CouplingModel::A, CouplingModel::B}) {
    FluidSpec s = channel(4.0, 2.0, 0.25, 1e-3);
    s.grid.length.y() = 2.0;
    s.model = model;
    FluidSolver fs(s);
    fs.set_velocity([](const Vec3&) { return Vec3(1.0, 0.0, 0.0); });
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> U(0.4, 1.0);
    const Grid& g = fs.grid();
    std::vector<double> col(std::size_t(g.n[1] * g.n[2]));
    for (double& a : col) a = U(rng);
    for (int k = 0; k < g.n[2]; ++k)
      for (int j = 0; j < g.n[1]; ++j)
        for (int i = 0; i < g.n[0]; ++i)
          fs.sources().alpha[g.cell_index(i, j, k)] = col[std::size_t(j + g.n[1] * k)];
    for (int n = 0; n < 20; ++n) fs.step();
    double dev = 0.0;
    for (int c = 0; c < 3; ++c) {
      const Box L = g.lattice(c);
      for (int k = 0; k < L.n[2]; ++k)
        for (int j = 0; j < L.n[1]; ++j)
          for (int i = 0; i < L.n[0]; ++i)
            dev = std::max(dev, std::abs(fs.face_velocity(c, i, j, k) - (c == 0 ? 1.0 : 0.0)));
    }
    EXPECT_LT(dev, 1e-9) << "model " << (model == CouplingModel::A ? "A" : "B");
  }
}

TEST(FluidChannel, RoughBedKeepsLogLaw) {
  const double H = 2.0, h = 0.1, ks = 0.05;
  FluidSpec s = channel(16.0, H, h, 1e-6);
  s.current.profile = ProfileKind::log;
  s.current.bed_roughness = ks;
  s.boundary.face[4] = FaceBc{BcType::wall_function};
  s.boundary.face[4].roughness = ks;
  s.eddy_viscosity = EddyViscosity::mixing_length;
  FluidSolver fs(s);
  const Current cur(s.current, H);
  const double us = cur.friction_velocity();
  fs.set_velocity([&](const Vec3& x) { return cur.velocity(x, 0.0); });
  for (auto& f : fs.sources().body_force) f = Vec3(us * us / H, 0.0, 0.0);
  while (fs.time() < 40.0) fs.step();
  const Grid& g = fs.grid();
  const int i = int(0.8 * g.n[0]);
  double worst = 0.0;
  for (int k = 0; k < g.n[2]; ++k) {
    const double z = (k + 0.5) * g.h[2];
    const double log_law = us / kVonKarman * std::log(30.0 * z / ks);
    worst = std::max(worst, std::abs(fs.face_velocity(0, i, 0, k) - log_law) / log_law);
  }
  std::printf("log law: u* = %.4f m/s, max relative deviation at x = 0.8 L: %.2f %%\n", us,
              100 * worst);
  EXPECT_LT(worst, 0.03);
}

}  // namespace
}  // namespace riprap::fluid

namespace riprap::fluid {
namespace {

// Exchange source, models A and B: in a closed box the particles (U_s) cannot drag the fluid
// along, so at rest the pressure balances the exchange term of eq. (1):
//   model A: eps grad p = K U_s  ->  grad p = K U_s / eps;   model B: grad p = K U_s.
TEST(FluidExchange, ClosedBoxPressureBalancesDragModelsAB) {
  for (CouplingModel model : {CouplingModel::A, CouplingModel::B}) {
    FluidSpec s = test::box_spec(2.0, 1.0, 1.0, 0.125, 1e-3);
    s.model = model;
    FluidSolver fs(s);
    const double eps = 0.6, K = 2.0;
    const Vec3 us(0.5, 0.0, -0.25);
    auto& src = fs.sources();
    std::fill(src.alpha.begin(), src.alpha.end(), eps);
    std::fill(src.k_exchange.begin(), src.k_exchange.end(), K);
    std::fill(src.u_solid.begin(), src.u_solid.end(), us);
    for (int n = 0; n < 30; ++n) fs.step(0.02);
    const Vec3 expect = model == CouplingModel::A ? Vec3(K * us / eps) : Vec3(K * us);
    const Vec3 gp = fs.kinematic_pressure_gradient(Vec3(1.0, 0.5, 0.5));
    EXPECT_NEAR((gp - expect).norm(), 0.0, 1e-6 * expect.norm()) << gp.transpose();
    EXPECT_LT(fs.velocity(Vec3(0.7, 0.3, 0.6)).norm(), 1e-6 * us.norm());  // p tolerance 1e-6
  }
}

// Implicit drag K (U_s = 0) on a Taylor-Green vortex without viscosity: the vortex is
// divergence-free and its convection is a pure gradient, so the amplitude follows the
// implicit-Euler decay (1 + K dt)^-n of du/dt = -K u.
TEST(FluidExchange, ImplicitDragDecay) {
  const int n = 32;
  FluidSpec s = test::box_spec(kPi, kPi, kPi / n, kPi / n, 0.0);
  FluidSolver fs(s);
  fs.set_velocity([](const Vec3& x) {
    return Vec3(std::sin(x.x()) * std::cos(x.y()), -std::cos(x.x()) * std::sin(x.y()), 0.0);
  });
  const double K = 3.0, dt = 0.01;
  std::fill(fs.sources().k_exchange.begin(), fs.sources().k_exchange.end(), K);
  const int steps = 50;
  for (int m = 0; m < steps; ++m) fs.step(dt);
  const double expect = std::pow(1.0 + K * dt, -steps);
  const Vec3 x(kPi / 2, 0.0, 0.5 * kPi / n);  // u = sin x cos y: amplitude on the wall y = 0
  EXPECT_NEAR(fs.velocity(x).x(), expect, 2e-3 * expect);
}

// Smagorinsky: in a uniform shear u = gamma z the strain rate is |S| = gamma, so
// nu_t = (C_s Delta)^2 gamma at every interior cell.
TEST(FluidEddyViscosity, SmagorinskyOnUniformShear) {
  FluidSpec s = test::box_spec(1.0, 1.0, 1.0, 0.125, 1e-6);
  s.eddy_viscosity = EddyViscosity::smagorinsky;
  FluidSolver fs(s);
  const double gamma = 0.4;
  fs.set_velocity([&](const Vec3& x) { return Vec3(gamma * x.z(), 0.0, 0.0); });
  fs.step(1e-3);
  const double expect = 1e-6 + std::pow(0.17 * 0.125, 2) * gamma;
  const Box cells = fs.grid().cells();
  EXPECT_NEAR(fs.fields().nu_eff[std::size_t(cells.id(4, 4, 4))], expect, 1e-3 * expect);
}

}  // namespace
}  // namespace riprap::fluid

namespace riprap::fluid {
namespace {

// ddt_fluid_fraction (CFDEM useDDTvoidfraction "b"): eq. (2) div(eps u) = -d(eps)/dt. When
// stones fill part of the channel within one step, the water they displace leaves through the
// outlet: outflow - inflow = -sum d(eps)/dt V.
TEST(FluidExchange, FluidFractionChangeDisplacesWater) {
  FluidSpec s = test::box_spec(4.0, 1.0, 1.0, 0.125, 1e-3);
  s.boundary.face[0] = FaceBc{BcType::inlet};
  s.boundary.face[1] = FaceBc{BcType::outlet};
  s.current.mean_speed = 0.5;
  s.ddt_fluid_fraction = true;
  FluidSolver fs(s);
  fs.set_velocity([](const Vec3&) { return Vec3(0.5, 0.0, 0.0); });
  fs.step(0.01);
  const Grid& g = fs.grid();
  double dv = 0.0;  // sum of d(eps)/dt V
  const double dt = 0.01;
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i)
        if (i >= 8 && i < 16) {
          fs.sources().alpha[g.cell_index(i, j, k)] = 0.8;
          dv += (0.8 - 1.0) / dt * g.cell_volume();
        }
  fs.step(dt);
  double q_in = 0.0, q_out = 0.0;
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j) {
      q_in += fs.face_velocity(0, 0, j, k) * g.h[1] * g.h[2];
      q_out += fs.face_velocity(0, g.n[0], j, k) * g.h[1] * g.h[2];
    }
  EXPECT_NEAR(q_out - q_in, -dv, 1e-5 * std::abs(dv));
}

}  // namespace
}  // namespace riprap::fluid
