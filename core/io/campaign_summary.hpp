#pragma once
// summary.json run.campaign: a campaign of throws (scene "campaign") against its design layer,
// throw by throw (analysis/campaign.hpp, docs/outputs.md).
#include <nlohmann/json.hpp>

#include "coupling/run_state.hpp"
#include "scene/scene.hpp"

namespace riprap::io {

/// The campaign block of a finished run of a scene with a campaign.
nlohmann::ordered_json campaign_json(const scene::Scene& sc, const coupling::RunView& view);

}  // namespace riprap::io
