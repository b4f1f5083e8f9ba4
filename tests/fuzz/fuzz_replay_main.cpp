// Replays files (or every file under folders) through LLVMFuzzerTestOneInput, for builds without
// libFuzzer: the seed corpus then runs in the ordinary test suite. Exit 0 when all inputs ran
// (a bug aborts), 1 when no input was found.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  std::size_t n = 0;
  const auto run = [&](const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    const std::string s((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(s.data()), s.size());
    ++n;
  };
  for (int i = 1; i < argc; ++i) {
    if (fs::is_directory(argv[i])) {
      for (const auto& e : fs::recursive_directory_iterator(argv[i]))
        if (e.is_regular_file()) run(e.path());
    } else if (fs::is_regular_file(argv[i])) {
      run(argv[i]);
    }
  }
  std::printf("fuzz_replay: %zu inputs ran without a crash or a non-InputError exception\n", n);
  return n > 0 ? 0 : 1;
}
