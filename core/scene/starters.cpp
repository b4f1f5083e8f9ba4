// Starting scenes for `riprap init --preset NAME`: one commented scene per throw preset that runs
// as written (small loads, so a first run takes seconds), to be edited into the real throw. Every
// key is explained where it stands; docs/scene.md has the full list. They double as the probes
// from which `riprap schema` learns what the validator accepts (scene/schema.cpp).
#include "scene/starters.hpp"

#include <algorithm>

#include "common/error.hpp"

namespace riprap::scene {

namespace {

// Sections every starter shares: water, current, bed, material, contacts, fluid, time, output.
// Written once here; each starter puts its stones and release between them.
constexpr const char* kHead =
    R"(  "seed": 1,                          // every random choice (gradation, packing) derives from it
  "gravity": [0, 0, -9.81],           // m/s^2; z is up, the bed at z = 0, the surface at z = depth
  "water": {
    "depth": 10.0,                    // m
    "density": 1000.0,                // kg/m^3 (1025 for sea water)
    "kinematic_viscosity": 1.0e-6     // m^2/s
  },
  "current": {
    "profile": "log",                 // uniform | log | power | table
    "mean_speed": 1.5,                // depth-averaged speed, m/s
    "direction_deg": 0,               // 0 = +x (downstream)
    "bed_roughness": 0.1              // Nikuradse k_s of the bed, m (log profile)
  },
  "bed": {"type": "plane", "slope_deg": 0.0},   // or {"type": "heightmap", "file": "bed.csv"}
  "material": {                       // rock: Hertz-Mindlin contacts between stones and with the bed
    "youngs_modulus": 5.0e10, "poisson_ratio": 0.45,
    "restitution": 0.3, "friction": 0.5, "rolling_friction": 0.1
  },
  "contact": {"model": "auto"},       // auto | none | hertz_mindlin (auto: on for two stones or more)
  "fluid": {
    "coupling": "auto",               // auto | one_way (the tool says which it picked and why)
    "drag": "schiller_naumann",       // or koch_hill_cfdem, benyahia_hkl, di_felice, ganser, ...
    "added_mass": 0.5                 // added-mass coefficient of a sphere
  },
  "time": {"end": "auto"},            // auto: until every stone has landed and rests; or seconds
  "output": {"frames_per_second": 10, "vtk": true, "hdf5": true, "report": true}
)";

struct Starter {
  const char* preset;
  const char* title;  ///< first comment line
  const char* body;   ///< name, description, stones, release, domain, design
};

const std::vector<Starter>& starters() {
  static const std::vector<Starter> s = {
      {"point", "Stones released one after another from one point just under the surface.",
       R"(  "name": "point-release",
  "description": "Six stones of two sizes let go one by one from a point 0.2 m under the surface.",
  "stones": {
    "density": 2650,                  // kg/m^3, for classes that do not give their own
    "gradation": {"table": [          // one entry per size class: diameter (m) or mass (kg), count
      {"diameter": 0.30, "count": 3},
      {"mass": 10, "count": 3, "density": 2700}
    ]}
  },
  "release": {
    "preset": "point",
    "position": [0.0, 0.0, 9.8],      // m
    "velocity": [0.0, 0.0, 0.0],      // m/s at release
    "start_time": 0.0,                // s
    "interval": 0.5,                  // s between stones
    "order": "coarse_first"           // random | coarse_first | fine_first
  },
  "domain": {"x": [-10, 40], "y": [-10, 10]},   // m; stones that leave it are reported as exited
  "design": {"area": [[0, -2], [12, -2], [12, 2], [0, 2]], "thickness": 0.3}   // m
)"},
      {"bag", "A net bag: a packed cluster of stones released at once under water.",
       R"(  "name": "net-bag",
  "description": "A 1 t net bag of 0.15-0.35 m stones opened 1 m under the surface.",
  "stones": {
    "density": 2650,
    "gradation": {"d15": 0.15, "d50": 0.25, "d85": 0.35,   // m: a grading curve, sampled from the seed
                  "total_mass": 1000}                      // kg (or "count": number of stones)
  },
  "release": {
    "preset": "bag",
    "position": [0.0, 0.0, 9.0],      // m: centre of the bag
    "velocity": [0.0, 0.0, 0.0],      // m/s
    "start_time": 0.0,                // s
    "solid_fraction": 0.35            // of the bag's volume filled with rock
  },
  "domain": {"x": [-10, 40], "y": [-10, 10]},
  "design": {"area": [[-2, -3], [12, -3], [12, 3], [-2, 3]], "thickness": 0.5}
)"},
      {"grab", "A clamshell grab opening just above the water.",
       R"(  "name": "grab",
  "description": "A 0.5 m3 clamshell grab of 10-60 kg rock opening 0.5 m above the surface.",
  "stones": {
    "density": 2650,
    "gradation": {"table": [{"mass": 10, "count": 3}, {"mass": 30, "count": 3}, {"mass": 60, "count": 1}]}
  },
  "release": {
    "preset": "grab",
    "position": [0.0, 0.0, 10.5],     // m: bucket bottom (here above the water)
    "velocity": [0.0, 0.0, 0.0],      // m/s
    "start_time": 0.0,                // s
    "capacity": 0.5,                  // m^3 of bulk rock in the bucket
    "porosity": 0.4,                  // bulk porosity of the load
    "opening_time": 1.0               // s for the jaws to open
  },
  "domain": {"x": [-10, 40], "y": [-10, 10]},
  "design": {"area": [[-2, -3], [12, -3], [12, 3], [-2, 3]], "thickness": 0.5}
)"},
      {"side_dump", "A side-dumping vessel pushing stones over its deck edge.",
       R"(  "name": "side-dump",
  "description": "A vessel heading across the current pushes 24 stones over its starboard edge.",
  "stones": {
    "density": 2650,
    "gradation": {"table": [{"mass": 10, "count": 12}, {"mass": 40, "count": 12}]}
  },
  "release": {
    "preset": "side_dump",
    "position": [0.0, -5.0, 10.5],    // m: middle of the deck edge, 0.5 m above the water
    "heading_deg": 90,                // vessel heading, 0 = +x; the edge runs along it
    "side": "starboard",              // starboard | port
    "edge_length": 4.0,               // m
    "push_speed": 0.3,                // m/s across the edge
    "vessel_speed": 0.5,              // m/s along the heading
    "duration": 10,                   // s to push the whole load over
    "start_time": 0.0                 // s
  },
  "domain": {"x": [-10, 40], "y": [-15, 20]},
  "design": {"area": [[-2, -8], [14, -8], [14, 8], [-2, 8]], "thickness": 0.3}
)"},
      {"barge", "A split-hopper barge dumping through its bottom doors.",
       R"(  "name": "barge",
  "description": "A small split-hopper barge (hold 4 x 2 x 1 m) dumping 2 t of LMA 10-60 rock.",
  "stones": {
    "density": 2650,
    "gradation": {"class": "LMA 10-60"}   // an EN 13383-1 grading; or a table, d15/d50/d85, rosin_rammler
  },
  "release": {
    "preset": "barge",
    "position": [0.0, 0.0],           // m: plan centre of the hold
    "hold_length": 4.0, "hold_width": 2.0, "hold_height": 1.0,   // m
    "load_mass": 2000,                // kg (or "load_volume": bulk m^3)
    "porosity": 0.4,                  // bulk porosity of the load
    "draft": 1.0,                     // m: the doors are at depth - draft
    "opening_time": 2.0,              // s for the doors to open
    "heading_deg": 0,                 // vessel heading, 0 = +x
    "vessel_speed": 0.0,              // m/s
    "start_time": 0.0                 // s
  },
  "domain": {"x": [-10, 40], "y": [-10, 10]},
  "design": {"area": [[-3, -3], [12, -3], [12, 3], [-3, 3]], "thickness": 0.4}
)"},
  };
  return s;
}

}  // namespace

std::vector<std::string> starter_presets() {
  std::vector<std::string> names;
  for (const auto& s : starters()) names.emplace_back(s.preset);
  return names;
}

std::string starter_scene(const std::string& preset) {
  const auto& all = starters();
  const auto it =
      std::find_if(all.begin(), all.end(), [&](const Starter& s) { return preset == s.preset; });
  if (it == all.end()) {
    std::string names;
    for (const auto& n : starter_presets()) names += (names.empty() ? "" : ", ") + n;
    throw InputError("--preset", "\"" + preset + "\"", "one of " + names);
  }
  return std::string("// ") + it->title +
         "\n// Written by `riprap init`; edit and run with `riprap run scene.json --out DIR`.\n"
         "// Every key: docs/scene.md. Check it with `riprap check scene.json`; editors can\n"
         "// validate it while you type against `riprap schema` (docs/scene.md, "
         "\"Editors\").\n{\n" +
         it->body + ",\n" + kHead + "}\n";
}

}  // namespace riprap::scene
