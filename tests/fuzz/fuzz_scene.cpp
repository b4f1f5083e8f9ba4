// libFuzzer target over scene parsing and validation (core/scene): any text must either give a
// valid Scene or an InputError (exit 2 in the CLI). Anything else is a bug the fuzzer reports:
// a crash, a sanitizer finding, a hang, or another exception type (which the CLI would turn
// into "internal failure", exit 1, for what is an input mistake).
//   Built with -DRIPRAP_FUZZ=ON (clang, -fsanitize=fuzzer,address,undefined): scripts/fuzz.
//   Without libFuzzer the same function replays a corpus (fuzz_replay_main.cpp, ctest).
// An input whose first line is "//set key.path=value" applies that override as `--set` would.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "scene/scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> overrides;
  if (text.rfind("//set ", 0) == 0) {
    const auto eol = text.find('\n');
    overrides.push_back(text.substr(6, eol == std::string::npos ? std::string::npos : eol - 6));
  }
  try {
    const riprap::scene::Scene s = riprap::scene::load_scene_text(text, overrides);
    // A valid scene holds finite, positive physical numbers.
    if (s.water.present && !(s.water.depth > 0.0 && s.water.depth <= 11000.0)) std::abort();
    if (!s.gravity.allFinite()) std::abort();
  } catch (const riprap::InputError&) {
    // the expected outcome for broken input
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_scene: not an InputError: %s\n", e.what());
    std::abort();
  }
  return 0;
}
