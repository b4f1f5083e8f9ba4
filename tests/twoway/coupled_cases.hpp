#pragma once
// Small coupled runs for the two-way tests: a closed box of still water (slip sides and surface,
// no-slip bed) with stones in it, run by Simulation with two-way coupling on.
#include <memory>
#include <vector>

#include "coupling/simulation.hpp"

namespace riprap::coupling::test {

struct BoxCase {
  Vec3 size{1.5, 1.5, 8.0};  ///< box (x, y, depth) [m]
  double cell = 0.2;         ///< cell size [m]
  MapSpec map;
  SlipCorrection correction = SlipCorrection::none;
  double dt_max = 0.01;   ///< fluid step cap [s]
  double fixed_dt = 0.0;  ///< > 0: fixed fluid step
  double frame = 0.05;    ///< frame interval [s]
  double end = 2.0;       ///< [s]
  bool sleep = false;
};

inline std::unique_ptr<Simulation> make_box_run(const BoxCase& c,
                                                const std::vector<StoneInit>& stones) {
  OneWayModel m;
  m.water.depth = c.size.z();
  m.current = fluid::Current(fluid::CurrentSpec{}, c.size.z());
  m.drag = SchillerNaumann{};
  m.domain = {0.0, c.size.x(), 0.0, c.size.y()};
  RunControls rc;
  rc.auto_end = false;
  rc.end_time = c.end;
  rc.frame_interval = c.frame;
  ContactSetup cs;
  cs.enabled = true;
  cs.spec.sleep.enabled = c.sleep;
  TwoWaySetup tw;
  tw.enabled = true;
  tw.map = c.map;
  tw.correction = c.correction;
  fluid::FluidSpec& fs = tw.fluid;
  fs.grid.origin = Vec3::Zero();
  fs.grid.length = c.size;
  fs.grid.cell_size = c.cell;
  for (auto& f : fs.boundary.face) f = fluid::FaceBc{fluid::BcType::slip};
  fs.boundary.face[4] = fluid::FaceBc{fluid::BcType::no_slip};
  fs.current = fluid::CurrentSpec{};
  fs.time.dt_max = c.dt_max;
  fs.time.fixed_dt = c.fixed_dt;
  return std::make_unique<Simulation>(m, stones, rc, cs, tw);
}

inline StoneInit stone(std::int64_t id, double d, const Vec3& x, const Vec3& v) {
  StoneInit s;
  s.id = id;
  s.diameter = d;
  s.density = 2650.0;
  s.position = x;
  s.velocity = v;
  return s;
}

}  // namespace riprap::coupling::test
