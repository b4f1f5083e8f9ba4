// Pressure equation and velocity correction of the PISO corrector (step 4 of piso.hpp), the
// eddy viscosity (step 1) and the guards (step 5).
#include <algorithm>
#include <cmath>
#include <string>

#include "common/error.hpp"
#include "fluid/piso.hpp"

namespace riprap::fluid {
namespace {

std::string cell_name(const char* what, int i, int j, int k) {
  return std::string(what) + " (" + std::to_string(i) + ", " + std::to_string(j) + ", " +
         std::to_string(k) + ")";
}

// 2 S_ij S_ij at cell (i, j, k): diagonal gradients from the two faces, off-diagonal ones
// centred from the cell-centred velocity uc (padded, ghosts from the lattice ghosts).
double strain_rate_squared(const Grid& g, const std::array<std::vector<double>, 3>& u,
                           const std::array<std::vector<double>, 3>& uc, int i, int j, int k) {
  const Box cells = g.cells();
  const std::ptrdiff_t pc = cells.id(i, j, k);
  double grad[3][3];
  for (int c = 0; c < 3; ++c)
    for (int d = 0; d < 3; ++d) {
      if (c == d) {
        const Box L = g.lattice(c);
        const std::ptrdiff_t q = L.id(i, j, k);
        grad[c][d] = (u[c][q + L.stride(c)] - u[c][q]) / g.h[c];
      } else {
        const std::ptrdiff_t s = cells.stride(d);
        grad[c][d] = (uc[c][pc + s] - uc[c][pc - s]) / (2.0 * g.h[d]);
      }
    }
  double ss = 0.0;
  for (int c = 0; c < 3; ++c)
    for (int d = 0; d < 3; ++d) ss += 0.5 * std::pow(grad[c][d] + grad[d][c], 2);
  return ss;
}

}  // namespace

// HbyA = H(u)/a_P and rAU = 1/a_P at every face (fixed faces: HbyA = u, rAU = 0). The outlet
// face takes the zero-gradient values of the face upstream, with HbyA >= 0 so that only the
// pressure, never an extrapolation, can draw fluid in through the outlet.
void FluidSolver::compute_hbya() {
  for (int c = 0; c < 3; ++c) {
    const Box L = grid_.lattice(c);
    const Stencil7& a = mom_[c];
    std::vector<double>& hb = f_.hbya[c];
    std::vector<double>& ra = f_.rau[c];
    const std::vector<double>& u = f_.u[c];
    const std::ptrdiff_t sc = L.stride(c);
    const bool outlet = c == 0 && bc_.has_outlet();
    const std::ptrdiff_t sx = L.sx(), sxy = L.sxy();
#pragma omp parallel for collapse(2) schedule(static) if (L.real_size() > kParallelMinNodes)
    for (int k = 0; k < L.n[2]; ++k)
      for (int j = 0; j < L.n[1]; ++j) {
        const std::ptrdiff_t q0 = L.id(0, j, k);
        for (std::ptrdiff_t q = q0; q < q0 + L.n[0]; ++q) {
          const double inv = 1.0 / a.ap[q];
          const double h = a.b[q] + a.aw[q] * u[q - 1] + a.ae[q] * u[q + 1] + a.as[q] * u[q - sx] +
                           a.an[q] * u[q + sx] + a.ab[q] * u[q - sxy] + a.at[q] * u[q + sxy];
          hb[q] = h * inv, ra[q] = inv;
        }
      }
    // boundary-normal planes (identity rows): HbyA = the fixed value, rAU = 0
    for (int side = 0; side < 2; ++side) {
      std::array<int, 3> lo{0, 0, 0}, hi{L.n[0] - 1, L.n[1] - 1, L.n[2] - 1};
      lo[c] = hi[c] = side ? grid_.n[c] : 0;
      for (int k = lo[2]; k <= hi[2]; ++k)
        for (int j = lo[1]; j <= hi[1]; ++j)
          for (int i = lo[0]; i <= hi[0]; ++i) {
            const std::ptrdiff_t q = L.id(i, j, k);
            hb[q] = u[q], ra[q] = 0.0;
          }
    }
    if (!outlet) continue;
    for (int k = 0; k < L.n[2]; ++k)
      for (int j = 0; j < L.n[1]; ++j) {
        const std::ptrdiff_t q = L.id(grid_.n[0], j, k);
        hb[q] = std::max(hb[q - sc], 0.0);
        ra[q] = ra[q - sc];
      }
  }
}

// Eq. (2) with u = HbyA - rAU c grad p on every face:
//   sum_faces k_f (p_P - p_nb) = -div(eps HbyA) - d(eps)/dt,  k_f = eps_f c_f rAU_f / h^2,
// c_f = eps_f (model A) or 1 (model B); the outlet face links to p_b at h/2 (k doubled).
void FluidSolver::assemble_pressure(double dt) {
  const Box cells = grid_.cells();
  const bool model_a = spec_.model == CouplingModel::A;
  const bool outlet = bc_.has_outlet();
  const double pb = bc_.face(1).pressure;
  std::array<Box, 3> L{grid_.lattice(0), grid_.lattice(1), grid_.lattice(2)};
  Stencil7& a = peqn_;
#pragma omp parallel for collapse(2) schedule(static) if (grid_.cell_count() > kParallelMinNodes)
  for (int k = 0; k < grid_.n[2]; ++k)
    for (int j = 0; j < grid_.n[1]; ++j)
      for (int i = 0; i < grid_.n[0]; ++i) {
        const std::ptrdiff_t pc = cells.id(i, j, k);
        double ap = 0.0, div = 0.0, b = 0.0;
        std::array<double, 6> kf{};
        for (int d = 0; d < 3; ++d) {
          const double ih = 1.0 / grid_.h[d];
          const std::ptrdiff_t q0 = L[d].id(i, j, k);
          for (int side = 0; side < 2; ++side) {
            const std::ptrdiff_t q = q0 + (side ? L[d].stride(d) : 0);
            const double e = f_.eps_f[d][q];
            double kk = e * (model_a ? e : 1.0) * f_.rau[d][q] * ih * ih;
            if (outlet && d == 0 && side == 1 && i == grid_.n[0] - 1) {
              kk *= 2.0;
              b += kk * pb;
            }
            kf[std::size_t(2 * d + side)] = kk;
            ap += kk;
            div += (side ? 1.0 : -1.0) * e * f_.hbya[d][q] * ih;
          }
        }
        b -= div;
        if (spec_.ddt_fluid_fraction) b -= (f_.alpha[pc] - f_.alpha_old[pc]) / dt;
        a.ap[pc] = ap > 0.0 ? ap : 1.0;
        a.aw[pc] = kf[0], a.ae[pc] = kf[1], a.as[pc] = kf[2], a.an[pc] = kf[3];
        a.ab[pc] = kf[4], a.at[pc] = kf[5];
        a.b[pc] = b;
      }
}

// u = HbyA - rAU c grad p on the interior faces and the outlet face.
void FluidSolver::correct_velocity() {
  const Box cells = grid_.cells();
  const bool model_a = spec_.model == CouplingModel::A;
  for (int c = 0; c < 3; ++c) {
    const Box L = grid_.lattice(c);
    const std::ptrdiff_t sc = cells.stride(c);
    const double ih = 1.0 / grid_.h[c];
    const bool outlet = c == 0 && bc_.has_outlet();
    const double pb = bc_.face(1).pressure;
#pragma omp parallel for collapse(2) schedule(static) if (L.real_size() > kParallelMinNodes)
    for (int k = 0; k < L.n[2]; ++k)
      for (int j = 0; j < L.n[1]; ++j)
        for (int i = 0; i < L.n[0]; ++i) {
          const std::array<int, 3> n{i, j, k};
          const std::ptrdiff_t q = L.id(i, j, k), pc = cells.id(i, j, k);
          const double cf = model_a ? f_.eps_f[c][q] : 1.0;
          if (n[c] > 0 && n[c] < grid_.n[c]) {
            f_.u[c][q] = f_.hbya[c][q] - f_.rau[c][q] * cf * (f_.p[pc] - f_.p[pc - sc]) * ih;
          } else if (outlet && n[c] == grid_.n[c]) {
            f_.u[c][q] = f_.hbya[c][q] - f_.rau[c][q] * cf * (pb - f_.p[pc - sc]) * (2.0 * ih);
          }
        }
  }
}

// nu_eff = nu + l^2 |S| at cell centres (fluid_spec.hpp, EddyViscosity); eps nu_eff for the
// momentum matrices.
void FluidSolver::update_eddy_viscosity() {
  const Box cells = grid_.cells();
  const double nu = spec_.kinematic_viscosity;
  if (spec_.eddy_viscosity == EddyViscosity::none) {
    std::fill(f_.nu_eff.begin(), f_.nu_eff.end(), nu);
  } else {
    // cell-centred velocity on the whole padded cell box (lattice ghosts hold the BCs)
    std::array<std::vector<double>, 3> uc;
    for (int c = 0; c < 3; ++c) {
      uc[c].assign(cells.padded_size(), 0.0);
      const Box L = grid_.lattice(c);
      for (int k = -1; k <= grid_.n[2]; ++k)
        for (int j = -1; j <= grid_.n[1]; ++j)
          for (int i = -1; i <= grid_.n[0]; ++i) {
            const std::ptrdiff_t q = L.id(i, j, k);
            uc[c][cells.id(i, j, k)] = 0.5 * (f_.u[c][q] + f_.u[c][q + L.stride(c)]);
          }
    }
    const double delta = std::cbrt(grid_.h[0] * grid_.h[1] * grid_.h[2]);
    const double depth = grid_.n[2] * grid_.h[2];
#pragma omp parallel for collapse(2) schedule(static) if (grid_.cell_count() > kParallelMinNodes)
    for (int k = 0; k < grid_.n[2]; ++k)
      for (int j = 0; j < grid_.n[1]; ++j)
        for (int i = 0; i < grid_.n[0]; ++i) {
          const std::ptrdiff_t pc = cells.id(i, j, k);
          const double ss = strain_rate_squared(grid_, f_.u, uc, i, j, k);
          double l = spec_.smagorinsky_cs * delta;
          if (spec_.eddy_viscosity == EddyViscosity::mixing_length) {
            const double z = (k + 0.5) * grid_.h[2];
            l = kVonKarman * z * std::sqrt(std::max(0.0, 1.0 - z / depth));
          }
          f_.nu_eff[pc] = nu + l * l * std::sqrt(ss);
        }
  }
  bc_.fill_cell_ghosts(f_.nu_eff);
  for (std::size_t q = 0; q < enu_.size(); ++q) enu_[q] = f_.alpha[q] * f_.nu_eff[q];
}

double FluidSolver::max_divergence(std::array<int, 3>* where, double* sum_abs) const {
  const Box cells = grid_.cells();
  double best = -1.0, sum = 0.0;
  const bool ddt = spec_.ddt_fluid_fraction && last_dt_ > 0.0;
  for (int k = 0; k < grid_.n[2]; ++k)
    for (int j = 0; j < grid_.n[1]; ++j)
      for (int i = 0; i < grid_.n[0]; ++i) {
        double div = 0.0;
        for (int d = 0; d < 3; ++d) {
          const Box L = grid_.lattice(d);
          const std::ptrdiff_t q = L.id(i, j, k), q1 = q + L.stride(d);
          div += (f_.eps_f[d][q1] * f_.u[d][q1] - f_.eps_f[d][q] * f_.u[d][q]) / grid_.h[d];
        }
        const std::ptrdiff_t pc = cells.id(i, j, k);
        const double err =
            div + (ddt ? (f_.alpha[pc] - f_.alpha_old[pc]) / last_dt_ : 0.0);  // eq. (2)
        const double v = std::abs(err) / f_.alpha[pc];
        sum += std::abs(err);
        if (!(v <= best)) {
          best = v;
          if (where) *where = {i, j, k};
        }
      }
  if (sum_abs) *sum_abs = sum;
  return best;
}

// Step 5: guards. NaN first (it poisons the others), then CFL, then mass.
void FluidSolver::check_finite_velocity(const char* stage) const {
  const char* names[3] = {"x-face", "y-face", "z-face"};
  for (int c = 0; c < 3; ++c) {
    const Box L = grid_.lattice(c);
    for (int k = 0; k < L.n[2]; ++k)
      for (int j = 0; j < L.n[1]; ++j)
        for (int i = 0; i < L.n[0]; ++i)
          if (!std::isfinite(f_.u[c][L.id(i, j, k)]))
            throw NumericalError(
                "NaN velocity", cell_name(names[c], i, j, k),
                std::string(stage) + " (step from t = " + std::to_string(time_) + " s)");
  }
}

void FluidSolver::check_guards(double dt, StepStats& st) const {
  check_finite_velocity("after the correctors");
  const Box cells = grid_.cells();
  for (int k = 0; k < grid_.n[2]; ++k)
    for (int j = 0; j < grid_.n[1]; ++j)
      for (int i = 0; i < grid_.n[0]; ++i)
        if (!std::isfinite(f_.p[cells.id(i, j, k)]))
          throw NumericalError("NaN pressure", cell_name("cell", i, j, k),
                               "after the PISO step at t = " + std::to_string(time_));
  std::array<int, 3> w{};
  st.cfl = cfl(dt, &w);
  if (st.cfl > spec_.time.cfl_max)
    throw NumericalError("CFL", cell_name("cell", w[0], w[1], w[2]),
                         "Courant number " + std::to_string(st.cfl) + " > cfl_max " +
                             std::to_string(spec_.time.cfl_max) + " (dt " + std::to_string(dt) +
                             " s)");
  double sum = 0.0;
  st.max_divergence = max_divergence(&w, &sum) * dt;
  // |div(eps u) + d eps/dt|_1 from the corrected velocities, normalised like the final
  // pressure residual (equal to it when the correction is consistent)
  st.continuity_residual = sum / st.pressure[std::size_t(spec_.piso_correctors - 1)].norm_factor;
  if (st.max_divergence > spec_.divergence_max)
    throw NumericalError(
        "divergence", cell_name("cell", w[0], w[1], w[2]),
        "|div(eps u) + d(eps)/dt| dt / eps = " + std::to_string(st.max_divergence) + " > " +
            std::to_string(spec_.divergence_max));
}

}  // namespace riprap::fluid
