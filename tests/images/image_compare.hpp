#pragma once
// Image comparison for snapshot tests: both images are cut into 16 x 16 pixel blocks and the
// mean colour of each block compared. Tolerant of anti-aliasing noise, not of a moved marker,
// a changed colour or a missing label.
#include <filesystem>
#include <string>

namespace riprap::test {

struct ImageDifference {
  bool same_size = false;
  double max_block = 0.0;   ///< largest block mean difference, any channel, 0..255
  double mean_block = 0.0;  ///< mean over blocks of the largest channel difference
  int width = 0, height = 0;
  /// Within tolerance: max block difference <= 6 and mean <= 0.5 (of 255).
  bool matches() const { return same_size && max_block <= 6.0 && mean_block <= 0.5; }
  std::string describe() const;
};

ImageDifference compare_png(const std::filesystem::path& a, const std::filesystem::path& b);
/// Number of distinct 16 x 16 block mean colours (rounded to integers); 0 for a missing or
/// unreadable file, 1 for a blank image. A real figure has dozens.
int distinct_block_colours(const std::filesystem::path& f);

}  // namespace riprap::test
