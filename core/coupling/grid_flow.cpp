#include "coupling/grid_flow.hpp"

namespace riprap::coupling {

void GridFlow::update(const fluid::FluidSolver& s, double dt) {
  const fluid::Grid& g = s.grid();
  const fluid::FlowFields& f = s.fields();
  const fluid::Box cells = g.cells();
  const std::size_t n = g.cell_count();
  if (primed_) std::swap(u_, u_old_);
  u_.resize(n);
  u_int_.resize(n);
  grad_p_.resize(n);
  alpha_.resize(n);
  const double rho = s.spec().density;
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        const std::size_t c = g.cell_index(i, j, k);
        const std::array<int, 3> ijk{i, j, k};
        const std::ptrdiff_t q = cells.id(i, j, k);
        for (int a = 0; a < 3; ++a) {
          const fluid::Box L = g.lattice(a);
          const std::ptrdiff_t lo = L.id(i, j, k), hi = lo + L.stride(a);
          const double ulo = f.u[a][lo], uhi = f.u[a][hi];
          u_[c][a] = 0.5 * (ulo + uhi);
          // a face on the box boundary is an identity row of the momentum system: no exchange
          u_int_[c][a] = 0.5 * ((ijk[a] > 0 ? ulo : 0.0) + (ijk[a] + 1 < g.n[a] ? uhi : 0.0));
          const std::ptrdiff_t st = cells.stride(a);
          grad_p_[c][a] = rho * (f.p[q + st] - f.p[q - st]) / (2.0 * g.h[a]);
        }
        alpha_[c] = f.alpha[q];
      }
  if (!primed_) u_old_ = u_;
  primed_ = true;
  dt_ = dt;
}

template <class T>
T GridFlow::mean(const CellWeight* b, const CellWeight* e, const std::vector<T>& field) {
  T sum = field[b->cell] * 0.0;  // the same sum as SolidMap::gather
  for (; b != e; ++b) sum += b->w * field[b->cell];
  return sum;
}

FlowSample GridFlow::sample(const CellWeight* b, const CellWeight* e) const {
  FlowSample out;
  out.velocity = mean(b, e, u_);
  out.acceleration = dt_ > 0.0 ? Vec3((out.velocity - mean(b, e, u_old_)) / dt_) : Vec3::Zero();
  out.pressure_gradient = mean(b, e, grad_p_);
  out.fluid_fraction = mean(b, e, alpha_);
  out.water = true;
  return out;
}

FlowSample GridFlow::sample(const SolidMap& m, std::size_t k) const {
  const CellWeight* row = m.entry.data();
  return sample(row + m.offset[k], row + m.offset[k + 1]);
}

FlowSample GridFlow::sample_at(const fluid::Grid& g, const MapSpec& spec, const Vec3& x,
                               double d) const {
  thread_local std::vector<CellWeight> w;
  stone_weights(g, spec, x, d, w);
  return sample(w.data(), w.data() + w.size());
}

}  // namespace riprap::coupling
