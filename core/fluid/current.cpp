#include "fluid/current.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace riprap::fluid {

Current::Current(const CurrentSpec& spec, double depth) : spec_(spec), depth_(depth) {
  if (!(depth > 0.0)) throw std::invalid_argument("Current: depth must be positive");
  const double a = spec.direction_deg * kPi / 180.0;
  dir_ = Vec3(std::cos(a), std::sin(a), 0.0);
  switch (spec.profile) {
    case ProfileKind::uniform:
      break;
    case ProfileKind::log: {
      z0_ = spec.bed_roughness / 30.0;
      if (!(z0_ > 0.0 && z0_ < depth)) throw std::invalid_argument("Current: bad roughness");
      u_star_ = kVonKarman * spec.mean_speed / (std::log(depth / z0_) - 1.0 + z0_ / depth);
      break;
    }
    case ProfileKind::power:
      u_surface_ = spec.mean_speed * (spec.exponent + 1.0) / spec.exponent;
      break;
    case ProfileKind::table: {
      if (spec.table.empty()) throw std::invalid_argument("Current: empty table");
      table_scale_ = 1.0;
      if (spec.mean_speed_given) {
        const double m = table_mean();
        table_scale_ = m != 0.0 ? spec.mean_speed / m : 0.0;
      }
      break;
    }
  }
}

double Current::table_speed(double z) const {
  const auto& t = spec_.table;
  if (z <= t.front().first) return t.front().second;
  if (z >= t.back().first) return t.back().second;
  auto it =
      std::upper_bound(t.begin(), t.end(), z,
                       [](double v, const std::pair<double, double>& p) { return v < p.first; });
  const auto& hi = *it;
  const auto& lo = *(it - 1);
  const double s = (z - lo.first) / (hi.first - lo.first);
  return lo.second + s * (hi.second - lo.second);
}

// Exact integral of the piecewise-linear, end-clamped table over [0, H], divided by H.
double Current::table_mean() const {
  const auto& t = spec_.table;
  double integral = 0.0;
  double z_prev = 0.0;
  double u_prev = table_speed(0.0);
  auto add_to = [&](double z) {
    z = std::clamp(z, 0.0, depth_);
    if (z <= z_prev) return;
    const double u = table_speed(z);
    integral += 0.5 * (u + u_prev) * (z - z_prev);
    z_prev = z;
    u_prev = u;
  };
  for (const auto& p : t) add_to(p.first);
  add_to(depth_);
  return integral / depth_;
}

double Current::speed(double z) const {
  switch (spec_.profile) {
    case ProfileKind::uniform:
      return spec_.mean_speed;
    case ProfileKind::log:
      return z > z0_ ? u_star_ / kVonKarman * std::log(z / z0_) : 0.0;
    case ProfileKind::power:
      return z > 0.0 ? u_surface_ * std::pow(std::min(z, depth_) / depth_, 1.0 / spec_.exponent)
                     : 0.0;
    case ProfileKind::table:
      return table_scale_ * table_speed(z);
  }
  return 0.0;
}

double Current::ramp(double t) const {
  if (spec_.ramp_time <= 0.0) return 1.0;
  return std::clamp(t / spec_.ramp_time, 0.0, 1.0);
}

Vec3 Current::velocity(const Vec3& x, double t) const {
  return (ramp(t) * speed(std::min(x.z(), depth_))) * dir_;
}

Vec3 Current::acceleration(const Vec3& x, double t) const {
  if (spec_.ramp_time <= 0.0 || t < 0.0 || t >= spec_.ramp_time) return Vec3::Zero();
  return (speed(std::min(x.z(), depth_)) / spec_.ramp_time) * dir_;
}

double Current::depth_mean() const {
  switch (spec_.profile) {
    case ProfileKind::uniform:
      return spec_.mean_speed;
    case ProfileKind::log:
      return u_star_ / kVonKarman * (std::log(depth_ / z0_) - 1.0 + z0_ / depth_);
    case ProfileKind::power:
      return u_surface_ * spec_.exponent / (spec_.exponent + 1.0);
    case ProfileKind::table:
      return table_scale_ * table_mean();
  }
  return 0.0;
}

}  // namespace riprap::fluid
