#pragma once
// Many runs of one scene: the Monte Carlo ensemble (montecarlo.cpp) and the parameter sweep
// (sweep.cpp). Each member is one ordinary `riprap run SCENE --out DIR/<folder> --set ...`
// command: locally they run `jobs` at a time as child processes of this binary (one thread
// each); with --emit slurm the same commands go into a Slurm job-array script, one array task
// per member, and a gather script that builds the same aggregate from the member folders.
#include <filesystem>
#include <string>
#include <vector>

#include "io/summary.hpp"

namespace riprap::app {

struct EnsembleMember {
  std::string folder;             ///< relative to the ensemble's output folder
  std::vector<std::string> sets;  ///< --set overrides after the user's own
};

/// fluid.coupling "auto" in an ensemble (montecarlo, sweep): every member runs one_way, the
/// cheaper tier (a 64-member two-way Monte Carlo is 64 two-way runs), pinned with a --set on each
/// member. Returns the sentence the command prints and writes to its JSON: empty when the scene
/// does not ask for auto or when its criterion finds one-way enough anyway (docs/two_way.md,
/// "auto in plan, montecarlo, sweep and campaigns").
std::string pin_auto_coupling(const std::filesystem::path& scene,
                              const std::vector<std::string>& overrides,
                              std::vector<EnsembleMember>& members, const char* command);

struct EnsembleOptions {
  std::filesystem::path scene, out;
  std::vector<std::string> overrides;  ///< the user's --set, applied to every member first
  int jobs = 0;                        ///< parallel members; 0 = hardware threads
  std::string emit;                    ///< "" (run here) or "slurm"
  bool gather = false;                 ///< only aggregate existing member folders
  bool quiet = false;
};

/// The argument vector of one member's run (without the program name).
std::vector<std::string> member_arguments(const EnsembleOptions& o, const EnsembleMember& m);

/// Runs the members here, o.jobs at a time; returns each member's exit code (0 = done). Each
/// member's output goes to DIR/<folder>.log.
std::vector<int> run_members(const EnsembleOptions& o, const std::vector<EnsembleMember>& members);

/// Writes DIR/<name>.sbatch (job array, one task per member) and DIR/<name>-gather.sbatch (the
/// aggregate step: `riprap <gather_args...>`); returns the two paths.
std::vector<std::filesystem::path> emit_slurm(const EnsembleOptions& o, const std::string& name,
                                              const std::vector<EnsembleMember>& members,
                                              const std::vector<std::string>& gather_args);

/// The member's summary.json (throws InputError naming the folder when it is missing).
io::OrderedJson read_member_summary(const std::filesystem::path& dir);

/// The path of this program (for the member runs and the scripts).
std::filesystem::path self_path();
/// A shell word: quoted so that bash reads it back unchanged.
std::string shell_quote(const std::string& s);
/// A number as --set reads it back exactly (shortest round-trip form).
std::string exact(double v);

}  // namespace riprap::app
