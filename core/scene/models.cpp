// Scene -> the models and controls the run loop takes.
#include "scene/scene.hpp"

namespace riprap::scene {

coupling::OneWayModel make_one_way_model(const Scene& s) {
  coupling::OneWayModel m;
  m.gravity = s.gravity;
  m.water = s.water;
  m.current = s.water.present ? fluid::Current(s.current, s.water.depth)
                              : fluid::Current(fluid::CurrentSpec{}, 1.0);
  m.drag = s.fluid.drag;
  m.added_mass = s.fluid.added_mass;
  m.relaxation_fraction = s.time.relaxation_fraction;
  m.max_step = s.time.max_step;
  m.domain = s.domain;
  m.bed_z = 0.0;
  m.bed = s.bed.surface;
  if (s.water.present && s.bed_layer && s.current.profile == fluid::ProfileKind::uniform &&
      s.current.mean_speed > 0.0) {
    fluid::CurrentSpec bed = s.current;
    bed.profile = fluid::ProfileKind::log;
    m.bed_layer = fluid::Current(bed, s.water.depth);
    m.bed_layer_mean = coupling::bed_layer_depth_mean(m);
  }
  return m;
}

coupling::RunControls make_run_controls(const Scene& s) {
  coupling::RunControls rc;
  rc.auto_end = s.time.auto_end;
  rc.end_time = s.time.end;
  rc.frame_interval = 1.0 / s.output.frames_per_second;
  return rc;
}

coupling::ContactSetup make_contact_setup(const Scene& s, std::size_t stone_count) {
  coupling::ContactSetup c;
  c.enabled = s.contact.enabled && (!s.contact.automatic || stone_count >= 2);
  c.spec = s.contact.dem;
  return c;
}

}  // namespace riprap::scene
