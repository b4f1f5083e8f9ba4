#pragma once
// The scene's design as analysis::PlacementSpec, and a plan point as JSON: shared by the
// placement block (summary.cpp) and the campaign block (campaign_summary.cpp). Private to
// core/io.
#include <nlohmann/json.hpp>

#include "analysis/placement.hpp"
#include "scene/scene.hpp"

namespace riprap::io {

/// [x, y] of a plan point.
inline nlohmann::ordered_json point_json(const analysis::Point2& p) {
  return nlohmann::ordered_json::array({p[0], p[1]});
}

/// What the placement metrics need of the scene: the design and the current's direction.
inline analysis::PlacementSpec placement_spec(const scene::Scene& sc) {
  analysis::PlacementSpec spec;
  spec.area = sc.design.area;
  spec.thickness = sc.design.thickness;
  spec.porosity = sc.design.porosity;
  spec.cell_size = sc.design.map_cell_size;
  spec.current_direction_deg = sc.current.direction_deg;
  return spec;
}

}  // namespace riprap::io
