#pragma once
// Readers of the scene's sections (internal to scene/). Each reads its object of the top level
// into Scene and throws InputError on the first mistake.
#include "scene/json_reader.hpp"
#include "scene/scene.hpp"

namespace riprap::scene {

void read_stones(const ObjectReader& top, Scene& s);
void read_current(const ObjectReader& top, Scene& s);
/// /current/turbulence (turbulence_section.cpp); cur: the /current reader.
void read_turbulence(const ObjectReader& cur, Scene& s);
void read_bed(const ObjectReader& top, Scene& s);
void read_material(const ObjectReader& top, Scene& s);
void read_contact(const ObjectReader& top, Scene& s);
void read_release(const ObjectReader& top, Scene& s);
void read_domain(const ObjectReader& top, Scene& s);
void read_design(const ObjectReader& top, Scene& s);
/// The "campaign" section (campaign.cpp); after release, domain and design.
void read_campaign(const ObjectReader& top, Scene& s);

/// /uncertainty (uncertainty_section.cpp): Monte Carlo perturbations.
void read_uncertainty(const ObjectReader& top, Scene& s);
/// Checks across sections: release inside water and domain, stones smaller than the depth,
/// stones denser than water, gravity pointing at the bed, ...
void cross_check(const ObjectReader& top, const Scene& s);

}  // namespace riprap::scene
