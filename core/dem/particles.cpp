#include "dem/particles.hpp"

namespace riprap::dem {

void Particles::reserve(std::size_t n) {
  x.reserve(n);
  v.reserve(n);
  omega.reserve(n);
  q.reserve(n);
  radius.reserve(n);
  mass.reserve(n);
  inertia.reserve(n);
  cls.reserve(n);
  id.reserve(n);
  active.reserve(n);
}

std::size_t Particles::add_sphere(std::int64_t stone_id, int size_class, const Vec3& position,
                                  double diameter, double density) {
  const double r = 0.5 * diameter;
  const double m = density * sphere_volume(diameter);
  x.push_back(position);
  v.push_back(Vec3::Zero());
  omega.push_back(Vec3::Zero());
  q.push_back(Quat::Identity());
  radius.push_back(r);
  mass.push_back(m);
  inertia.push_back(0.4 * m * r * r);
  cls.push_back(size_class);
  id.push_back(stone_id);
  active.push_back(1);
  return x.size() - 1;
}

}  // namespace riprap::dem
