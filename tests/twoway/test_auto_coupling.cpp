// fluid.coupling "auto" (scene/models.cpp decide_coupling): two-way where the cloud criterion
// (coupling/fidelity.hpp; Bush et al. 2003 fall-out height) finds the drift of a class changed by
// more than its tolerance, one-way otherwise, and one-way with a stated reason where two-way
// cannot run. The 100-stone bag of TwoWayCloud, which falls as a cloud over its whole 11 m fall.
#include <gtest/gtest.h>

#include <string>

#include "common/error.hpp"
#include "scene/scene.hpp"

namespace riprap {
namespace {

std::string bag_scene(const std::string& domain, const std::string& fluid) {
  return R"({
    "name": "bag", "seed": 3,
    "water": {"depth": 12.0},
    "current": {"profile": "uniform", "mean_speed": 0.5},
    )" + domain +
         R"(
    "stones": {"shape": "sphere", "gradation": {"table": [{"mass": 16, "density": 2650, "count": 100}]}},
    "release": {"preset": "bag", "position": [0.0, 0.0, 11.0], "solid_fraction": 0.35},
    "fluid": )" +
         fluid + R"(,
    "time": {"end": 3.0}
  })";
}

const std::string kBox = R"("domain": {"x": [-4.0, 12.0], "y": [-4.0, 4.0]},)";

TEST(AutoCoupling, ACompactCloudRunsTwoWay) {
  const scene::Scene s = scene::load_scene_text(bag_scene(kBox, R"({"coupling": "auto"})"));
  const auto stones = scene::make_stones(s);
  const scene::CouplingDecision d = scene::decide_coupling(s, stones);
  EXPECT_TRUE(d.two_way);
  EXPECT_NE(d.reason.find("auto: the criterion's largest drift change"), std::string::npos)
      << d.reason;
  EXPECT_TRUE(d.fallback.empty());
  EXPECT_TRUE(scene::make_two_way_setup(s, stones).enabled);
}

TEST(AutoCoupling, OneStoneAndOneWayRequestStayOneWay) {
  const scene::Scene one = scene::load_scene_text(bag_scene(kBox, R"({"coupling": "one_way"})"));
  EXPECT_FALSE(scene::decide_coupling(one, scene::make_stones(one)).two_way);
  // the same bag spread out as single stones released one at a time: no cloud
  std::string text = bag_scene(kBox, R"({"coupling": "auto"})");
  text.replace(text.find(R"("count": 100)"), 12, R"("count": 1)");
  const scene::Scene single = scene::load_scene_text(text);
  const scene::CouplingDecision d = scene::decide_coupling(single, scene::make_stones(single));
  EXPECT_FALSE(d.two_way);
  EXPECT_TRUE(d.fallback.empty());  // the criterion itself says one-way: nothing to explain
}

// The domain's widest allowed extent (docs/scene.md: +-1e7 m), more than the grid box takes.
const std::string kUnbounded = R"("domain": {"x": [-5e6, 5e6], "y": [-4.0, 4.0]},)";

TEST(AutoCoupling, AnUnboundedDomainFallsBackToOneWayWithItsReason) {
  const scene::Scene s = scene::load_scene_text(bag_scene(kUnbounded, R"({"coupling": "auto"})"));
  const auto stones = scene::make_stones(s);
  const scene::CouplingDecision d = scene::decide_coupling(s, stones);
  EXPECT_FALSE(d.two_way);
  EXPECT_NE(d.fallback.find("the domain is unbounded"), std::string::npos) << d.fallback;
  EXPECT_FALSE(scene::make_two_way_setup(s, stones).enabled);  // no InputError: one-way runs
  // two_way requested on the same scene is still refused, naming the key
  const scene::Scene r =
      scene::load_scene_text(bag_scene(kUnbounded, R"({"coupling": "two_way"})"));
  try {
    scene::make_two_way_setup(r, scene::make_stones(r));
    ADD_FAILURE() << "two_way on an unbounded domain was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/domain"), std::string::npos) << e.what();
  }
}

TEST(AutoCoupling, ABoxTooSmallForTheAutoCellFallsBackButAnExplicitCellSizeIsAnError) {
  // 16 kg stones: d = 0.23 m, auto cells of 2 d50 = 0.45 m; a 0.6 m wide box holds 1.3 of them
  const std::string narrow = R"("domain": {"x": [-4.0, 12.0], "y": [-0.3, 0.3]},)";
  const scene::Scene s = scene::load_scene_text(bag_scene(narrow, R"({"coupling": "auto"})"));
  const auto stones = scene::make_stones(s);
  const scene::CouplingDecision d = scene::decide_coupling(s, stones);
  EXPECT_FALSE(d.two_way);
  EXPECT_NE(d.fallback.find("too small for a grid"), std::string::npos) << d.fallback;
  const scene::Scene e =
      scene::load_scene_text(bag_scene(narrow, R"({"coupling": "auto", "cell_size": 0.5})"));
  EXPECT_THROW(scene::make_two_way_setup(e, scene::make_stones(e)), InputError);
  EXPECT_THROW(
      scene::make_two_way_setup(
          scene::load_scene_text(bag_scene(narrow, R"({"coupling": "two_way", "cell_size": 0.5})")),
          scene::make_stones(e)),
      InputError);
}

}  // namespace
}  // namespace riprap
