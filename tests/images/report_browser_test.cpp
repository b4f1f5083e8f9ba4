// The report of a real run (samples/paper-2.00.json through the riprap binary, DISPLAY unset):
// structurally valid HTML with no unfilled placeholder, every figure embedded, the same report
// rebuilt by `riprap report DIR` without re-running, a comparison of two runs, and the page
// opened in headless Chromium (Debian `chromium`) with every image loaded; its screenshot is
// kept in build/test-artifacts/report.png.
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "shared_run.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path kArtifacts = RIPRAP_ARTIFACT_DIR;

std::string slurp(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

int run(const std::string& cmd) {
  const int rc = std::system(("env -u DISPLAY " + cmd).c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string capture(const std::string& cmd) {
  std::string out;
  if (FILE* p = popen(cmd.c_str(), "r")) {
    char buf[4096];
    std::size_t n;
    while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
    pclose(p);
  }
  return out;
}

// Every non-void element closed in order; <script>/<style> bodies and comments skipped.
// Returns "" when balanced, else what is wrong.
std::string tag_balance(const std::string& html) {
  static const std::set<std::string> kVoid = {"area",   "base",  "br",    "col",  "embed",
                                              "hr",     "img",   "input", "link", "meta",
                                              "source", "track", "wbr"};
  std::vector<std::string> stack;
  std::size_t i = 0;
  while ((i = html.find('<', i)) != std::string::npos) {
    if (html.compare(i, 4, "<!--") == 0) {
      i = html.find("-->", i);
      if (i == std::string::npos) return "unclosed comment";
      continue;
    }
    if (html.compare(i, 2, "<!") == 0) {  // doctype
      i = html.find('>', i);
      continue;
    }
    const bool closing = html[i + 1] == '/';
    std::size_t j = i + (closing ? 2 : 1);
    std::size_t k = j;
    while (k < html.size() && (std::isalnum(static_cast<unsigned char>(html[k])) != 0)) ++k;
    std::string name = html.substr(j, k - j);
    for (auto& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    const std::size_t end = html.find('>', k);
    if (end == std::string::npos) return "unterminated tag <" + name;
    if (name.empty()) {  // a stray '<' in text
      i = end;
      continue;
    }
    if (closing) {
      if (stack.empty() || stack.back() != name) {
        return "</" + name + "> closes " + (stack.empty() ? "nothing" : "<" + stack.back() + ">");
      }
      stack.pop_back();
    } else if (!kVoid.count(name) && html[end - 1] != '/') {
      stack.push_back(name);
      if (name == "script" || name == "style") {
        const std::size_t close = html.find("</" + name, end);
        if (close == std::string::npos) return "unclosed <" + name + ">";
        i = close;
        continue;
      }
    }
    i = end;
  }
  return stack.empty() ? "" : "unclosed <" + stack.back() + ">";
}

// The tests share one run of the sample (shared_run.hpp: the first to start runs it, the others
// wait and read it); a test that changes files works on its own copy, named after the test.
// Pinned to one-way: these tests check the one-way report (its 8 figures); auto runs the sample
// two-way since the cloud criterion asks for it, and the two-way report is FlowReport's.
class Report : public ::testing::Test {
 protected:
  void SetUp() override {
    run_ = riprap::test::shared_run(kArtifacts, "report-paper-2.00",
                                    std::string(RIPRAP_SOURCE_DIR) + "/samples/paper-2.00.json",
                                    "--set fluid.coupling=one_way");
    rc_ = run_.result.code;
    dir_ = run_.dir;
  }
  /// A private copy of the run for a test that rewrites its files.
  fs::path own_copy() const {
    return riprap::test::copy_run(
        run_, kArtifacts / (std::string("report-") +
                            ::testing::UnitTest::GetInstance()->current_test_info()->name()));
  }
  riprap::test::SharedRun run_;
  fs::path dir_;
  int rc_ = -1;
};

TEST_F(Report, IsValidHtmlWithEveryFigureAndNoPlaceholder) {
  ASSERT_EQ(rc_, 0) << run_.result.output;
  const std::string html = slurp(dir_ / "report.html");
  ASSERT_FALSE(html.empty());
  EXPECT_EQ(html.find("{{"), std::string::npos);
  EXPECT_EQ(html.find("}}"), std::string::npos);
  EXPECT_EQ(tag_balance(html), "");
  // 3 side views, landing map, deposit map (stones roll with contacts), drift vs time, drift
  // histogram, deposit profile
  // (counted by hand: std::regex recurses per character and overflows the stack on 40 kB runs)
  const std::string head = "<img src=\"data:image/png;base64,";
  int n = 0;
  for (std::size_t i = html.find(head); i != std::string::npos; i = html.find(head, i + 1)) {
    const std::size_t start = i + head.size();
    std::size_t end = start;
    while (end < html.size() && (std::isalnum(static_cast<unsigned char>(html[end])) != 0 ||
                                 html[end] == '+' || html[end] == '/' || html[end] == '=')) {
      ++end;
    }
    EXPECT_GT(end - start, 1000u) << "figure " << n << " has no image data";
    EXPECT_EQ(html[end], '"');
    ++n;
  }
  EXPECT_EQ(n, 8);
  for (const char* f : {"side_view_1", "side_view_2", "side_view_3", "landing_map", "deposit_map",
                        "drift_time", "drift_histogram", "deposit_profile"}) {
    EXPECT_TRUE(fs::exists(dir_ / "figures" / (std::string(f) + ".png"))) << f;
  }
}

TEST(ReportHtml, TagCheckerCatchesAnUnclosedTag) {
  EXPECT_NE(tag_balance("<html><body><div><p>x</div></body></html>"), "");
  EXPECT_EQ(tag_balance("<html><body><div><p>x</p><img src=a></div></body></html>"), "");
}

TEST_F(Report, ReportCommandRebuildsTheSameReportWithoutRerunning) {
  ASSERT_EQ(rc_, 0) << run_.result.output;
  dir_ = own_copy();
  const std::string before = slurp(dir_ / "report.html");
  const auto results = fs::last_write_time(dir_ / "results.h5");
  fs::remove(dir_ / "report.html");
  ASSERT_EQ(run(std::string(RIPRAP_BINARY) + " report " + dir_.string() + " > /dev/null"), 0);
  EXPECT_EQ(slurp(dir_ / "report.html"), before);
  EXPECT_EQ(fs::last_write_time(dir_ / "results.h5"), results);
}

TEST_F(Report, SeveralRunsGiveAComparison) {
  ASSERT_EQ(rc_, 0) << run_.result.output;
  dir_ = own_copy();  // `report A B --out C` rebuilds A's own report too
  const fs::path slow = dir_.string() + "-speed-1.0";
  fs::remove_all(slow);
  ASSERT_EQ(
      run(std::string(RIPRAP_BINARY) + " run " + RIPRAP_SOURCE_DIR +
          "/samples/paper-2.00.json --set current.mean_speed=1.0 --set fluid.coupling=one_way "
          "--set output.vtk=false "
          "--set output.report=false -q --out " +
          slow.string()),
      0);
  const fs::path cmp = dir_.string() + "-comparison";
  fs::remove_all(cmp);
  ASSERT_EQ(run(std::string(RIPRAP_BINARY) + " report " + dir_.string() + " " + slow.string() +
                " --out " + cmp.string() + " > /dev/null"),
            0);
  const std::string html = slurp(cmp / "comparison.html");
  EXPECT_EQ(tag_balance(html), "");
  EXPECT_EQ(html.find("{{"), std::string::npos);
  EXPECT_NE(html.find("data:image/png;base64,"), std::string::npos);
  EXPECT_TRUE(fs::exists(cmp / "figures" / "settling_vs_current.png"));
  EXPECT_TRUE(fs::exists(slow / "report.html"));  // each run's own report is rebuilt too
}

TEST_F(Report, OpensInHeadlessChromiumWithEveryImageLoaded) {
  ASSERT_EQ(rc_, 0) << run_.result.output;
  const char* chromium = "/usr/bin/chromium";
  if (!fs::exists(chromium)) {
    GTEST_SKIP() << "\n\n*** Chromium not installed (Debian package `chromium`, installed by "
                    "scripts/setup): the browser check of the report is SKIPPED ***\n";
  }
  // A copy with a probe that reports, after load, how many images decoded.
  std::string html = slurp(dir_ / "report.html");
  const std::string probe =
      "<script>window.addEventListener('load',()=>{const im=[...document.images];"
      "const bad=im.filter(i=>!i.complete||i.naturalWidth===0).length;"
      "document.title='IMAGES '+im.length+' BROKEN '+bad;});</script>";
  html.insert(html.rfind("</body>"), probe);
  const fs::path probed = kArtifacts / "report-probe.html";  // not in the shared run
  std::ofstream(probed) << html;
  const std::string flags =
      " --headless --no-sandbox --disable-gpu --hide-scrollbars --virtual-time-budget=3000 ";
  const std::string dom = capture(std::string(chromium) + flags + "--dump-dom file://" +
                                  probed.string() + " 2>/dev/null");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(dom, m, std::regex("<title>IMAGES (\\d+) BROKEN (\\d+)</title>")))
      << "no probe result in Chromium's DOM";
  EXPECT_EQ(m[1], "8");
  EXPECT_EQ(m[2], "0");
  const fs::path shot = kArtifacts / "report.png";
  fs::remove(shot);
  capture(std::string(chromium) + flags + "--window-size=1280,7000 --screenshot=" + shot.string() +
          " file://" + (dir_ / "report.html").string() + " 2>/dev/null");
  EXPECT_TRUE(fs::exists(shot)) << "no screenshot";
  fs::remove(probed);
}

}  // namespace
