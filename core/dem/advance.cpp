#include <cmath>
#include <string>

#include "dem/advance.hpp"

namespace riprap::dem::detail {

void non_finite_error(const Particles& p, std::size_t i, const char* what) {
  throw NumericalError("non_finite", "stone " + std::to_string(p.id[i]),
                       std::string("non-finite or invalid ") + what);
}

void substep_error(const Particles& p, std::size_t i, double n, double limit) {
  throw NumericalError(
      "too_many_substeps", "stone " + std::to_string(p.id[i]),
      std::to_string(n) + " substeps needed, /time/max_substeps is " + std::to_string(limit));
}

double reach_of(const DemModel& m, const DemState& st, const Particles& p, std::size_t i,
                double dt) {
  const ParticleLoad& l = st.load[i];
  const Vec3 a = (l.force + st.force[i] + l.drag_coeff * (l.fluid_velocity - p.v[i])) /
                 (p.mass[i] + l.added_mass);
  return m.time.reach_safety * (p.v[i].norm() * dt + 0.5 * a.norm() * dt * dt) + m.skin;
}

}  // namespace riprap::dem::detail
