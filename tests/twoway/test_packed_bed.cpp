// Packed bed (CFDEMcoupling tutorial ErgunTestMPI conditions: d = 1 mm, rho = 10 kg/m^3, nu =
// 1.5e-4 m^2/s, eps = 0.451, U = 0.002-0.01 m/s, below minimum fluidisation 0.0145 m/s): the
// pressure drop the grid builds across a bed of fixed stones equals the drag law's
//   dp = n beta(eps, U / eps) (U / eps) L / eps,   n = (1 - eps) / V_p
// (steady, uniform flow: eps grad p = -n beta u in model A), and is compared with Ergun (1952):
//   dp / L = 150 (1 - eps)^2 / eps^3 mu U / d^2 + 1.75 (1 - eps) / eps^3 rho U^2 / d.
// Hill-Koch-Ladd (2001) laws fit lattice-Boltzmann data, which follow Carman-Kozeny (180 instead
// of Ergun's 150): +20 % against Ergun at these Re; Di Felice's voidage function -16 %.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "coupling/simulation.hpp"

namespace riprap::coupling {
namespace {

struct BedResult {
  double dp_grid, dp_law, dp_ergun, eps_bed;
  double grad_grid, grad_law;  ///< pressure gradient in the middle half of the bed [Pa/m]
  double grad_ergun;           ///< Ergun's dp / L [Pa/m]
};

BedResult packed_bed(double U, const DragLaw& law, MapMode mode) {
  const double d = 1e-3, rho = 10.0, nu = 1.5e-4, eps = 0.451335;
  // body-centred cubic lattice at solid fraction 1 - eps (nearest neighbours 1.07 d apart)
  const double vp = sphere_volume(d), a = std::cbrt(2.0 * vp / (1.0 - eps));
  const int nw = 8, nb = 16, nu_up = 8, n_down = 8;
  const double W = nw * a, L = nb * a, x0 = nu_up * a, len = (nu_up + nb + n_down) * a;
  std::vector<StoneInit> stones;
  std::int64_t id = 0;
  for (int sub = 0; sub < 2; ++sub)
    for (int i = 0; i < nb; ++i)
      for (int j = 0; j < nw; ++j)
        for (int k = 0; k < nw; ++k) {
          StoneInit s;
          s.id = id++;
          s.diameter = d;
          s.density = 1e15;  // held in place by its inertia: a fixed bed
          const double o = 0.25 + 0.5 * sub;
          s.position = Vec3(x0 + (i + o) * a, (j + o) * a, (k + o) * a);
          stones.push_back(s);
        }
  OneWayModel m;
  m.gravity = Vec3::Zero();
  m.water.depth = W;
  m.water.density = rho;
  m.water.viscosity = nu;
  fluid::CurrentSpec cs;
  cs.mean_speed = U;
  m.current = fluid::Current(cs, W);
  m.drag = law;
  m.domain = {0.0, len, 0.0, W};
  RunControls rc;
  rc.auto_end = false;
  rc.end_time = 0.02;
  rc.frame_interval = 0.01;
  ContactSetup contact;
  contact.enabled = true;
  contact.spec.bed = std::nullopt;  // the lattice's lowest stones sit closer than r to z = 0
  TwoWaySetup tw;
  tw.enabled = true;
  tw.map.mode = mode;
  fluid::FluidSpec& fs = tw.fluid;
  fs.grid.length = Vec3(len, W, W);
  fs.grid.cell_size = a;
  fs.density = rho;
  fs.kinematic_viscosity = nu;
  fs.current = cs;
  for (int f = 2; f < 6; ++f) fs.boundary.face[f] = fluid::FaceBc{fluid::BcType::slip};
  fs.time.fixed_dt = 5e-4;  // the tutorial's CFD step
  fs.pressure.tolerance = 1e-10;
  Simulation sim(m, stones, rc, contact, tw);
  while (!sim.finished()) sim.advance_frame();
  const fluid::FluidSolver& s = sim.two_way()->solver();
  const fluid::Grid& g = s.grid();
  // mean pressure over the cross-section at 3 cells before and after the bed
  const auto plane = [&](int i) {
    double sum = 0.0;
    for (int k = 0; k < g.n[2]; ++k)
      for (int j = 0; j < g.n[1]; ++j) sum += s.cell_pressure(i, j, k);
    return rho * sum / (g.n[1] * g.n[2]);
  };
  BedResult r;
  r.dp_grid = plane(nu_up - 3) - plane(nu_up + nb + 3);
  const double slip = U / eps;
  const double beta = drag_beta(law, {d, slip, rho, nu, eps});
  r.dp_law = (1.0 - eps) / vp * beta * slip * L / eps;
  const double mu = rho * nu;
  r.dp_ergun = L * (150.0 * std::pow(1 - eps, 2) / std::pow(eps, 3) * mu * U / (d * d) +
                    1.75 * (1 - eps) / std::pow(eps, 3) * rho * U * U / d);
  const int i1 = nu_up + nb / 4, i2 = nu_up + 3 * nb / 4;
  r.grad_grid = (plane(i1) - plane(i2)) / ((i2 - i1) * a);
  r.grad_law = r.dp_law / L;
  r.grad_ergun = r.dp_ergun / L;
  r.eps_bed = s.fields().alpha[g.cells().id(nu_up + nb / 2, nw / 2, nw / 2)];
  return r;
}

// Kernel mapping: inside the bed the gradient is the law's; the kernel smears the bed's two
// ends over ~2 sigma, where stones see a larger eps and less drag, so the total drop of this
// 16-layer bed is lower (-15 %). Centre-cell mapping (cells aligned with the lattice, two stones
// each): the two faces at the bed's ends average alpha_f (1 and 0.45) and carry half a cell's K
// each, so the total is 3.8 % low; inside, the gradient is the law's.
TEST(TwoWayPackedBed, PressureDropOfTheDragLawAndErgun) {
  std::printf(
      "law              map     U [m/s]  eps_mid  grad grid/law  dp grid [Pa]  dp law  "
      "grid/law  law/Ergun\n");
  for (const auto& [name, law] :
       {std::pair<const char*, DragLaw>{"koch_hill_cfdem", KochHillCfdem{}},
        {"di_felice", DiFelice{}}})
    for (const MapMode mode : {MapMode::kernel, MapMode::centre})
      for (double U : {0.002, 0.01}) {
        const BedResult r = packed_bed(U, law, mode);
        std::printf("%-16s %-7s %.3f    %.4f   %.4f         %8.3f     %8.3f  %.4f    %.4f\n", name,
                    mode == MapMode::kernel ? "kernel" : "centre", U, r.eps_bed,
                    r.grad_grid / r.grad_law, r.dp_grid, r.dp_law, r.dp_grid / r.dp_law,
                    r.dp_law / r.dp_ergun);
        EXPECT_NEAR(r.grad_grid / r.grad_law, 1.0, 0.01) << name << " U = " << U;
      }
}

}  // namespace
}  // namespace riprap::coupling

namespace riprap::coupling {
namespace {

// Gidaspow (1994, drag_laws.hpp): Ergun's branch below eps = 0.8, so the grid's pressure drop
// across the fixed bed is Ergun's (Ergun 1952; as in CFDEMcoupling's ErgunTestMPI tutorial,
// CFD/octave/totalPressureDrop.m) at every U below minimum fluidisation (U_mf = 0.01454 m/s for
// these stones). Measured as the gradient over the middle half of the bed (layers 4 to 12 of 16),
// away from its two ends, which the kernel smears over ~2 sigma and the centre mapping's face
// averaging of alpha_f shifts by half a cell: the oracle is the bed's intrinsic resistance, dp / L.
// Both mappings; the stones' own eps is also checked against the lattice's (else a wrong bed could
// give a right gradient).
TEST(TwoWayPackedBed, GidaspowGivesErgunBelowMinimumFluidisation) {
  const double eps = 0.451335;
  std::printf("gidaspow map     U [m/s]  eps_mid  grad grid/Ergun\n");
  for (const MapMode mode : {MapMode::kernel, MapMode::centre})
    for (double U : {0.002, 0.005, 0.01, 0.0145}) {
      const BedResult r = packed_bed(U, Gidaspow{}, mode);
      std::printf("         %-7s %.4f   %.4f   %.4f\n",
                  mode == MapMode::kernel ? "kernel" : "centre", U, r.eps_bed,
                  r.grad_grid / r.grad_ergun);
      EXPECT_NEAR(r.eps_bed, eps, 0.01 * eps);
      EXPECT_NEAR(r.grad_grid / r.grad_ergun, 1.0, 0.05) << "U = " << U;
    }
}

}  // namespace
}  // namespace riprap::coupling
