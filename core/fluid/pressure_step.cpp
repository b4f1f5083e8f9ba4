// Pressure equation and velocity correction of the PISO corrector (step 4 of piso.hpp), the
// eddy viscosity (step 1) and the guards (step 5).
#include <algorithm>
#include <cmath>
#include <string>

#include "common/error.hpp"
#include "fluid/eddy_viscosity.hpp"
#include "fluid/parallel.hpp"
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
// restore_gradient (first corrector): the predictor left -c grad p^n in b; add it back in the
// same pass (p still holds p^n), so that b is the matrix source alone for both correctors.
void FluidSolver::compute_hbya(bool restore_gradient) {
  const Box cells = grid_.cells();
  const bool model_a = spec_.model == CouplingModel::A;
  for (int c = 0; c < 3; ++c) {
    const Box L = grid_.lattice(c);
    Stencil7& a = mom_[c];
    double* hb = f_.hbya[c].data();
    double* ra = f_.rau[c].data();
    const double* u = f_.u[c].data();
    const double* eps = f_.eps_f[c].data();
    const double* p = f_.p.data();
    const std::ptrdiff_t sc = L.stride(c), pcs = cells.stride(c);
    const std::ptrdiff_t sx = L.sx(), sxy = L.sxy();
    const double ih = 1.0 / grid_.h[c];
    const int nc = grid_.n[c];
    for_rows(L.n[2], L.n[1], L.real_size(), [&](int k, int j) {
      const std::ptrdiff_t q0 = L.id(0, j, k), p0 = cells.id(0, j, k);
      const double* ap = a.ap.data() + q0;
      const double *aw = a.aw.data() + q0, *ae = a.ae.data() + q0, *as = a.as.data() + q0;
      const double *an = a.an.data() + q0, *ab = a.ab.data() + q0, *at = a.at.data() + q0;
      double* b = a.b.data() + q0;
      const double* uu = u + q0;
      const bool interior_row =
          !((c == 1 && (j == 0 || j == nc)) || (c == 2 && (k == 0 || k == nc)));
      if (restore_gradient && interior_row) {
        const int i0 = c == 0 ? 1 : 0, i1 = c == 0 ? nc : L.n[0];
        for (int i = i0; i < i1; ++i) {
          const double cf = model_a ? eps[q0 + i] : 1.0;
          b[i] += cf * (p[p0 + i] - p[p0 + i - pcs]) * ih;
        }
      }
      for (int i = 0; i < L.n[0]; ++i) {
        const double inv = 1.0 / ap[i];
        const double h = b[i] + aw[i] * uu[i - 1] + ae[i] * uu[i + 1] + as[i] * uu[i - sx] +
                         an[i] * uu[i + sx] + ab[i] * uu[i - sxy] + at[i] * uu[i + sxy];
        hb[q0 + i] = h * inv, ra[q0 + i] = inv;
      }
    });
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
    // outlet faces normal to c: the zero-gradient values of the face inside, outflow only
    for (int side = 0; side < 2; ++side) {
      if (c > 1 || !bc_.is_outlet(2 * c + side)) continue;
      std::array<int, 3> lo{0, 0, 0}, hi{L.n[0] - 1, L.n[1] - 1, L.n[2] - 1};
      lo[c] = hi[c] = side ? grid_.n[c] : 0;
      const std::ptrdiff_t in = side ? -sc : sc;
      for (int k = lo[2]; k <= hi[2]; ++k)
        for (int j = lo[1]; j <= hi[1]; ++j)
          for (int i = lo[0]; i <= hi[0]; ++i) {
            const std::ptrdiff_t q = L.id(i, j, k);
            hb[q] = side ? std::max(hb[q + in], 0.0) : std::min(hb[q + in], 0.0);
            ra[q] = ra[q + in];
          }
    }
  }
}

// Eq. (2) with u = HbyA - rAU c grad p on every face:
//   sum_faces k_f (p_P - p_nb) = -div(eps HbyA) - d(eps)/dt,  k_f = eps_f c_f rAU_f / h^2,
// c_f = eps_f (model A) or 1 (model B); the outlet face links to p_b at h/2 (k doubled).
// coefficients = false (later correctors): a_P and rAU are those of the first corrector, so
// only the right-hand side is rebuilt.
void FluidSolver::assemble_pressure(double dt, bool coefficients) {
  const Box cells = grid_.cells();
  const bool model_a = spec_.model == CouplingModel::A;
  const std::array<bool, 4> out{bc_.is_outlet(0), bc_.is_outlet(1), bc_.is_outlet(2),
                                bc_.is_outlet(3)};
  const std::array<double, 4> pb{bc_.face(0).pressure, bc_.face(1).pressure, bc_.face(2).pressure,
                                 bc_.face(3).pressure};
  const std::array<Box, 3> L{grid_.lattice(0), grid_.lattice(1), grid_.lattice(2)};
  const std::array<double, 3> ih{1.0 / grid_.h[0], 1.0 / grid_.h[1], 1.0 / grid_.h[2]};
  const std::ptrdiff_t s1 = L[1].stride(1), s2 = L[2].stride(2);
  const bool ddt = spec_.ddt_fluid_fraction;
  const int nx = grid_.n[0], ny = grid_.n[1];
  Stencil7& a = peqn_;
  for_rows(grid_.n[2], grid_.n[1], grid_.cell_count(), [&](int k, int j) {
    const std::ptrdiff_t p0 = cells.id(0, j, k);
    const std::ptrdiff_t u0 = L[0].id(0, j, k), v0 = L[1].id(0, j, k), w0 = L[2].id(0, j, k);
    const double *e0 = f_.eps_f[0].data() + u0, *e1 = f_.eps_f[1].data() + v0,
                 *e2 = f_.eps_f[2].data() + w0;
    const double *h0 = f_.hbya[0].data() + u0, *h1 = f_.hbya[1].data() + v0,
                 *h2 = f_.hbya[2].data() + w0;
    const double *r0 = f_.rau[0].data() + u0, *r1 = f_.rau[1].data() + v0,
                 *r2 = f_.rau[2].data() + w0;
    const double* al = f_.alpha.data() + p0;
    const double* alo = f_.alpha_old.data() + p0;
    double* b = a.b.data() + p0;
    for (int i = 0; i < nx; ++i) {
      const double div = (e0[i + 1] * h0[i + 1] - e0[i] * h0[i]) * ih[0] +
                         (e1[i + s1] * h1[i + s1] - e1[i] * h1[i]) * ih[1] +
                         (e2[i + s2] * h2[i + s2] - e2[i] * h2[i]) * ih[2];
      b[i] = -div - (ddt ? (al[i] - alo[i]) / dt : 0.0);
    }
    const auto kf = [&](const double* e, const double* r, std::ptrdiff_t q, double ihd) {
      return e[q] * (model_a ? e[q] : 1.0) * r[q] * ihd * ihd;
    };
    // the outlet links 2 k_f p_b (p_b at h/2 outside the last cell centre)
    if (out[0]) b[0] += 2.0 * kf(e0, r0, 0, ih[0]) * pb[0];
    if (out[1]) b[nx - 1] += 2.0 * kf(e0, r0, nx, ih[0]) * pb[1];
    const bool south = out[2] && j == 0, north = out[3] && j == ny - 1;
    for (int i = 0; i < nx && (south || north); ++i) {
      if (south) b[i] += 2.0 * kf(e1, r1, i, ih[1]) * pb[2];
      if (north) b[i] += 2.0 * kf(e1, r1, i + s1, ih[1]) * pb[3];
    }
    if (!coefficients) return;
    double *ap = a.ap.data() + p0, *aw = a.aw.data() + p0, *ae = a.ae.data() + p0;
    double *as = a.as.data() + p0, *an = a.an.data() + p0, *ab = a.ab.data() + p0;
    double* at = a.at.data() + p0;
    for (int i = 0; i < nx; ++i) {
      aw[i] = kf(e0, r0, i, ih[0]), ae[i] = kf(e0, r0, i + 1, ih[0]);
      as[i] = kf(e1, r1, i, ih[1]), an[i] = kf(e1, r1, i + s1, ih[1]);
      ab[i] = kf(e2, r2, i, ih[2]), at[i] = kf(e2, r2, i + s2, ih[2]);
    }
    if (out[0]) aw[0] *= 2.0;
    if (out[1]) ae[nx - 1] *= 2.0;
    for (int i = 0; i < nx && (south || north); ++i) {
      if (south) as[i] *= 2.0;
      if (north) an[i] *= 2.0;
    }
    for (int i = 0; i < nx; ++i) {
      const double sum = aw[i] + ae[i] + as[i] + an[i] + ab[i] + at[i];
      ap[i] = sum > 0.0 ? sum : 1.0;
    }
  });
}

// u = HbyA - rAU c grad p on the interior faces and the outlet face. On the other boundary
// faces rAU = 0 and HbyA = u, so the same formula leaves them unchanged (the ghost pressures
// it reads there are finite).
void FluidSolver::correct_velocity() {
  const Box cells = grid_.cells();
  const bool model_a = spec_.model == CouplingModel::A;
  for (int c = 0; c < 3; ++c) {
    const Box L = grid_.lattice(c);
    const std::ptrdiff_t sc = cells.stride(c);
    const double ih = 1.0 / grid_.h[c];
    const bool out_lo = c < 2 && bc_.is_outlet(2 * c), out_hi = c < 2 && bc_.is_outlet(2 * c + 1);
    const double pb_lo = bc_.face(2 * c).pressure, pb_hi = bc_.face(2 * c + 1).pressure;
    const int nc = grid_.n[c];
    double* u = f_.u[c].data();
    const double *hb = f_.hbya[c].data(), *ra = f_.rau[c].data(), *eps = f_.eps_f[c].data();
    const double* p = f_.p.data();
    for_rows(L.n[2], L.n[1], L.real_size(), [&](int k, int j) {
      const std::ptrdiff_t q0 = L.id(0, j, k), p0 = cells.id(0, j, k);
      for (int i = 0; i < L.n[0]; ++i) {
        const std::ptrdiff_t q = q0 + i, pc = p0 + i;
        const double cf = model_a ? eps[q] : 1.0;
        u[q] = hb[q] - ra[q] * cf * (p[pc] - p[pc - sc]) * ih;
      }
      // outlet faces: the link to p_b at h/2 (u = HbyA - rAU c (p_b - p_P) 2/h, high side)
      const auto outlet_face = [&](std::ptrdiff_t q, std::ptrdiff_t pc_in, double pb, double sgn) {
        const double cf = model_a ? eps[q] : 1.0;
        u[q] = hb[q] - ra[q] * cf * sgn * (pb - p[pc_in]) * (2.0 * ih);
      };
      if (c == 0) {
        if (out_lo) outlet_face(q0, p0, pb_lo, -1.0);
        if (out_hi) outlet_face(q0 + nc, p0 + nc - 1, pb_hi, 1.0);
      } else if (c == 1 && (out_lo || out_hi)) {
        for (int i = 0; i < L.n[0]; ++i) {
          if (out_lo && j == 0) outlet_face(q0 + i, p0 + i, pb_lo, -1.0);
          if (out_hi && j == nc) outlet_face(q0 + i, p0 + i - sc, pb_hi, 1.0);
        }
      }
    });
  }
}

// nu_eff = nu + l^2 |S| at cell centres (fluid_spec.hpp, EddyViscosity); eps nu_eff for the
// momentum matrices.
void FluidSolver::update_eddy_viscosity() {
  const Box cells = grid_.cells();
  const double nu = spec_.kinematic_viscosity;
  if (spec_.eddy_viscosity == EddyViscosity::none) {
    std::fill(f_.nu_eff.begin(), f_.nu_eff.end(), nu);
  } else if (spec_.eddy_viscosity == EddyViscosity::channel) {  // turb: eddy_viscosity.hpp
    const double depth = grid_.n[2] * grid_.h[2];
    for (int k = 0; k < grid_.n[2]; ++k) {
      const double nu_k =
          nu + channel_eddy_viscosity((k + 0.5) * grid_.h[2], depth, spec_.friction_velocity);
      for (int j = 0; j < grid_.n[1]; ++j)
        for (int i = 0; i < grid_.n[0]; ++i) f_.nu_eff[cells.id(i, j, k)] = nu_k;
    }
  } else {
    // cell-centred velocity on the whole padded cell box (lattice ghosts hold the BCs)
    // (a member: a fresh allocation per step made glibc grow and trim the heap every step)
    std::array<std::vector<double>, 3>& uc = uc_;
    for (int c = 0; c < 3; ++c) {
      uc[c].resize(cells.padded_size(), 0.0);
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
    for_rows(grid_.n[2], grid_.n[1], grid_.cell_count(), [&](int k, int j) {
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
    });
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
  double sum = 0.0;  // contiguous and vectorised; a NaN or Inf anywhere makes it non-finite
  for (int c = 0; c < 3; ++c)
    for (const double v : f_.u[c]) sum += v;
  if (std::isfinite(sum)) return;
  const char* names[3] = {"x-face", "y-face", "z-face"};
  for (int c = 0; c < 3; ++c) {
    const Box L = grid_.lattice(c);
    for (int k = 0; k < L.n[2]; ++k)
      for (int j = 0; j < L.n[1]; ++j)
        for (int i = 0; i < L.n[0]; ++i)
          if (!std::isfinite(f_.u[c][L.id(i, j, k)])) {
            // face node n of lattice c is the low face of cell n (the high face of cell n - 1
            // on the last node)
            std::array<int, 3> cell{i, j, k};
            const bool high = cell[std::size_t(c)] == grid_.n[c];
            if (high) --cell[std::size_t(c)];
            throw NumericalError(
                "NaN velocity",
                cell_name(names[c], i, j, k) + ", the " + (high ? "high" : "low") + " face of " +
                    cell_name("cell", cell[0], cell[1], cell[2]),
                std::string(stage) + " (step from t = " + std::to_string(time_) + " s)");
          }
  }
}

// One pass over the cells for the CFL rate, the divergence and a finiteness flag; only when
// something is not finite do the slower scans run that name the first bad face or cell.
void FluidSolver::check_guards(double dt, StepStats& st) {
  const Box cells = grid_.cells();
  const std::array<Box, 3> L{grid_.lattice(0), grid_.lattice(1), grid_.lattice(2)};
  const std::array<double, 3> ih{1.0 / grid_.h[0], 1.0 / grid_.h[1], 1.0 / grid_.h[2]};
  const std::array<std::ptrdiff_t, 3> s{1, L[1].stride(1), L[2].stride(2)};
  const bool ddt = spec_.ddt_fluid_fraction;
  double rate = 0.0, div_max = -1.0, div_sum = 0.0, psum = 0.0;
  std::array<int, 3> w_rate{}, w_div{};
  for (int k = 0; k < grid_.n[2]; ++k)
    for (int j = 0; j < grid_.n[1]; ++j) {
      const std::ptrdiff_t p0 = cells.id(0, j, k);
      std::array<const double*, 3> u, e;
      for (int c = 0; c < 3; ++c) {
        const std::ptrdiff_t q0 = L[c].id(0, j, k);
        u[c] = f_.u[c].data() + q0, e[c] = f_.eps_f[c].data() + q0;
      }
      for (int i = 0; i < grid_.n[0]; ++i) {
        double r = 0.0, div = 0.0;
        for (int c = 0; c < 3; ++c) {
          const double lo = u[c][i], hi = u[c][i + s[c]];
          r += std::max(std::abs(lo), std::abs(hi)) * ih[c];
          div += (e[c][i + s[c]] * hi - e[c][i] * lo) * ih[c];
        }
        const std::ptrdiff_t pc = p0 + i;
        if (ddt) div += (f_.alpha[pc] - f_.alpha_old[pc]) / dt;  // eq. (2)
        psum += f_.p[pc];
        div_sum += std::abs(div);
        const double v = std::abs(div) / f_.alpha[pc];
        if (!(r <= rate)) rate = r, w_rate = {i, j, k};  // also catches NaN
        if (!(v <= div_max)) div_max = v, w_div = {i, j, k};
      }
    }
  if (!std::isfinite(rate) || !std::isfinite(div_max) || !std::isfinite(psum)) {
    check_finite_velocity("after the correctors");
    for (int k = 0; k < grid_.n[2]; ++k)
      for (int j = 0; j < grid_.n[1]; ++j)
        for (int i = 0; i < grid_.n[0]; ++i)
          if (!std::isfinite(f_.p[cells.id(i, j, k)]))
            throw NumericalError("NaN pressure", cell_name("cell", i, j, k),
                                 "after the PISO step at t = " + std::to_string(time_));
  }
  rate_ = rate;
  st.cfl = rate * dt;
  if (!(st.cfl <= spec_.time.cfl_max))
    throw NumericalError("CFL", cell_name("cell", w_rate[0], w_rate[1], w_rate[2]),
                         "Courant number " + std::to_string(st.cfl) + " > cfl_max " +
                             std::to_string(spec_.time.cfl_max) + " (dt " + std::to_string(dt) +
                             " s)");
  st.max_divergence = div_max * dt;
  // |div(eps u) + d eps/dt|_1 from the corrected velocities, normalised like the final
  // pressure residual (equal to it when the correction is consistent)
  st.continuity_residual =
      div_sum / st.pressure[std::size_t(spec_.piso_correctors - 1)].norm_factor;
  if (!(st.max_divergence <= spec_.divergence_max))
    throw NumericalError(
        "divergence", cell_name("cell", w_div[0], w_div[1], w_div[2]),
        "|div(eps u) + d(eps)/dt| dt / eps = " + std::to_string(st.max_divergence) + " > " +
            std::to_string(spec_.divergence_max));
}

}  // namespace riprap::fluid
