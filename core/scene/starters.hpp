#pragma once
// Commented starting scenes, one per throw preset, for `riprap init --preset NAME`.
#include <string>
#include <vector>

namespace riprap::scene {

/// The presets that have a starting scene: point, bag, grab, side_dump, barge.
std::vector<std::string> starter_presets();
/// The scene text (JSON with // comments) that runs as written. Throws InputError naming
/// --preset for an unknown name.
std::string starter_scene(const std::string& preset);

}  // namespace riprap::scene
