// Gradations: grading curves, Rosin-Rammler and the EN 13383 classes sampled from the seed.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "common/error.hpp"
#include "scene/gradation_report.hpp"
#include "scene/scene.hpp"

namespace riprap::scene {
namespace {

std::string point_scene(const std::string& gradation) {
  return R"({"water": {"depth": 30}, "seed": 4, "stones": {"density": 2650, "gradation": )" +
         gradation +
         R"(}, "release": {"preset": "point", "position": [0, 0, 20], "interval": 0.1}})";
}

std::vector<std::pair<double, double>> diameter_mass(const std::vector<coupling::StoneInit>& st) {
  std::vector<std::pair<double, double>> dm;
  for (const auto& x : st) dm.emplace_back(x.diameter, x.density * sphere_volume(x.diameter));
  return dm;
}

std::string error_of(const std::string& text) {
  try {
    load_scene_text(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Gradation, CurveD15D50D85ReproducedWithin3PercentFor10000Stones) {
  const Scene s =
      load_scene_text(point_scene(R"({"d15": 0.20, "d50": 0.35, "d85": 0.60, "count": 10000})"));
  const auto st = make_stones(s);
  ASSERT_EQ(st.size(), 10000u);
  const auto dm = diameter_mass(st);
  EXPECT_NEAR(mass_quantile(dm, 0.15) / 0.20, 1.0, 0.03);
  EXPECT_NEAR(mass_quantile(dm, 0.50) / 0.35, 1.0, 0.03);
  EXPECT_NEAR(mass_quantile(dm, 0.85) / 0.60, 1.0, 0.03);
  // Reproducible from the seed, and another seed gives other stones.
  const auto again = make_stones(s);
  for (std::size_t i = 0; i < st.size(); ++i) ASSERT_EQ(st[i].diameter, again[i].diameter);
  const auto other = make_stones(load_scene_text(
      point_scene(R"({"d15": 0.20, "d50": 0.35, "d85": 0.60, "count": 10000})"), {"seed=5"}));
  int same = 0;
  for (std::size_t i = 0; i < st.size(); ++i) same += st[i].diameter == other[i].diameter;
  EXPECT_LT(same, 10);
}

TEST(Gradation, TotalMassIsMetExactlyAndTheCurveStaysWithin3Percent) {
  const Scene s = load_scene_text(
      point_scene(R"({"d15": 0.10, "d50": 0.14, "d85": 0.19, "total_mass": 40000})"));
  const auto st = make_stones(s);
  double m = 0.0;
  for (const auto& x : st) m += x.density * sphere_volume(x.diameter);
  EXPECT_NEAR(m, 40000.0, 1e-6);
  const auto dm = diameter_mass(st);
  EXPECT_GT(st.size(), 5000u);
  EXPECT_NEAR(mass_quantile(dm, 0.15) / 0.10, 1.0, 0.03);
  EXPECT_NEAR(mass_quantile(dm, 0.50) / 0.14, 1.0, 0.03);
  EXPECT_NEAR(mass_quantile(dm, 0.85) / 0.19, 1.0, 0.03);
}

TEST(Gradation, RosinRammlerFollowsTheRockManualCurve) {
  // y = 1 - exp(-ln2 (M/M50)^n): M_y = M50 (-ln(1-y)/ln2)^(1/n). M85/M15 = 6 gives
  // n = ln(ln 0.85 / ln 0.15) / ln(1/6) = 1.3715 (Rock Manual Eq. 3.10).
  const Scene s = load_scene_text(
      point_scene(R"({"rosin_rammler": {"m50": 300, "m85_m15": 6}, "count": 10000})"));
  EXPECT_NEAR(s.stones.gradation.n_rrm, 1.3715, 1e-4);
  const auto dm = diameter_mass(make_stones(s));
  const double n = 1.3715;
  for (double y : {0.15, 0.5, 0.85}) {
    const double m = 300.0 * std::pow(-std::log(1.0 - y) / std::log(2.0), 1.0 / n);
    const double d = std::cbrt(6.0 * m / (kPi * 2650.0));
    EXPECT_NEAR(mass_quantile(dm, y) / d, 1.0, 0.03) << "y = " << y;
  }
}

// EN 13383-1 requirements (share by mass finer than the limit), written out here from the
// standard's definitions rather than read from the code's table: light and heavy gradings
// ELL < 5 %, NLL 0-10 %, NUL 70-100 %, EUL > 97 %; coarse gradings ELL 0-5 %, NLL 0-15 %,
// NUL 90-100 %, EUL 98-100 %; category A mean mass M_em in its window.
struct Expected {
  const char* name;
  double ell, nll, nul, eul, mem_lo, mem_hi;  // kg, or sieve mm for CP
};
const Expected kClasses[] = {
    {"CP 45/125", 22.4, 45, 125, 180, 0, 0},
    {"CP 63/180", 31.5, 63, 180, 250, 0, 0},
    {"CP 90/250", 45, 90, 250, 360, 0, 0},
    {"CP 45/180", 22.4, 45, 180, 250, 0, 0},
    {"CP 90/180", 45, 90, 180, 250, 0, 0},
    {"LMA 5-40", 1.5, 5, 40, 80, 10, 20},
    {"LMA 10-60", 2, 10, 60, 120, 20, 35},
    {"LMA 15-120", 3, 15, 120, 200, 35, 60},
    {"LMA 40-200", 15, 40, 200, 300, 80, 120},
    {"LMA 60-300", 30, 60, 300, 450, 120, 190},
    {"LMA 15-300", 5, 15, 300, 450, 45, 135},
    {"HMA 300-1000", 200, 300, 1000, 1500, 540, 690},
    {"HMA 1000-3000", 650, 1000, 3000, 4500, 1700, 2100},
    {"HMA 3000-6000", 2000, 3000, 6000, 9000, 4200, 4800},
    {"HMA 6000-10000", 4000, 6000, 10000, 15000, 7500, 8500},
    {"HMA 10000-15000", 6500, 10000, 15000, 22500, 12000, 13000},
};

TEST(Gradation, EachEn13383ClassReproducesItsLimits) {
  for (const Expected& e : kClasses) {
    const Scene s = load_scene_text(
        point_scene(std::string(R"({"class": ")") + e.name + R"(", "count": 10000})"));
    const auto st = make_stones(s);
    ASSERT_EQ(st.size(), 10000u);
    const bool coarse = std::string(e.name).rfind("CP", 0) == 0;
    // A sieve size D passes stones of nominal diameter D_n = 0.84 D (Rock Manual 3.4.2).
    const auto mass_of = [&](double limit) {
      return coarse ? 2650.0 * std::pow(0.84 * limit / 1000.0, 3) : limit;
    };
    double total = 0.0, below[4] = {0, 0, 0, 0};
    const double lim[4] = {e.ell, e.nll, e.nul, e.eul};
    for (const auto& x : st) {
      const double m = x.density * sphere_volume(x.diameter);
      total += m;
      for (int k = 0; k < 4; ++k) below[k] += m < mass_of(lim[k]) ? m : 0.0;
    }
    for (double& b : below) b /= total;
    const double mem = total / static_cast<double>(st.size());
    std::printf("%-16s below ELL %5.2f%% NLL %5.2f%% NUL %6.2f%% EUL %6.2f%%  M_em %.4g kg\n",
                e.name, 100 * below[0], 100 * below[1], 100 * below[2], 100 * below[3], mem);
    // EN 13383-1:2002: CP 90/180 allows 0-20 % below NLL and 80-100 % below NUL, the other CP
    // gradings 0-15 % and 90-100 %; the four wide ones at most 50 % through an intermediate
    // sieve (CP 45/125 and 45/180: 63 mm, 63/180: 90 mm, 90/250: 125 mm).
    const bool narrow = std::string(e.name) == "CP 90/180";
    EXPECT_LT(below[0], 0.05) << e.name;
    EXPECT_LE(below[1], narrow ? 0.20 : coarse ? 0.15 : 0.10) << e.name;
    EXPECT_GE(below[2], narrow ? 0.80 : coarse ? 0.90 : 0.70) << e.name;
    const std::string n = e.name;
    const double mid = n == "CP 45/125" || n == "CP 45/180" ? 63.0
                       : n == "CP 63/180"                   ? 90.0
                       : n == "CP 90/250"                   ? 125.0
                                                            : 0.0;
    if (mid > 0.0) {
      double through = 0.0;
      for (const auto& x : st) {
        const double m = x.density * sphere_volume(x.diameter);
        through += m < mass_of(mid) ? m : 0.0;
      }
      EXPECT_LE(through / total, 0.5) << e.name << " at the " << mid << " mm sieve";
    }
    EXPECT_GT(below[3], coarse ? 0.98 : 0.97) << e.name;
    if (e.mem_lo > 0) {
      EXPECT_GE(mem, e.mem_lo) << e.name;
      EXPECT_LE(mem, e.mem_hi) << e.name;
    }
    // summary.json says so too.
    std::vector<double> d, m;
    std::vector<int> c;
    for (const auto& x : st) {
      d.push_back(x.diameter);
      m.push_back(x.density * sphere_volume(x.diameter));
      c.push_back(x.cls);
    }
    const auto j = gradation_summary(s, d, m, c);
    EXPECT_EQ(j["en13383"]["conforms"], true) << e.name << "\n" << j.dump(1);
    EXPECT_EQ(j["en13383"].contains("intermediate"), mid > 0.0) << e.name;
    if (coarse) {
      EXPECT_EQ(j["en13383"]["nll"]["required"][1].get<double>(), narrow ? 0.20 : 0.15) << e.name;
      EXPECT_EQ(j["en13383"]["nul"]["required"][0].get<double>(), narrow ? 0.80 : 0.90) << e.name;
    }
    // LMA 15-120 is in no EN 13383-1 class list available: marked, not silently standard.
    EXPECT_EQ(j["en13383"].contains("note"), n == "LMA 15-120") << e.name;
  }
}

TEST(Gradation, ClassNamesAreForgivingAndBadCurvesAreRefusedWithTheKey) {
  EXPECT_EQ(load_scene_text(point_scene(R"({"class": "lma10-60", "count": 5})"))
                .stones.gradation.standard,
            "LMA 10-60");
  std::string e = error_of(point_scene(R"({"class": "LMA 10-70", "count": 5})"));
  EXPECT_NE(e.find("/stones/gradation/class"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean"), std::string::npos) << e;
  e = error_of(point_scene(R"({"d15": 0.3, "d50": 0.2, "d85": 0.6, "count": 5})"));
  EXPECT_NE(e.find("/stones/gradation/d50"), std::string::npos) << e;
  e = error_of(point_scene(R"({"d15": 0.1, "d50": 0.2, "d85": 0.3})"));
  EXPECT_NE(e.find("/stones/gradation/total_mass"), std::string::npos) << e;
  e = error_of(point_scene(R"({"rosin_rammler": {"m50": 10, "n": 2, "m85_m15": 3}, "count": 5})"));
  EXPECT_NE(e.find("/stones/gradation/rosin_rammler"), std::string::npos) << e;
  e = error_of(R"({"water": {"depth": 10}, "stones": {"gradation": {"class": "LMA 10-60",
      "total_mass": 1000}}, "release": {"preset": "grab", "position": [0, 0, 8], "capacity": 1}})");
  EXPECT_NE(e.find("/stones/gradation/total_mass"), std::string::npos) << e;
}

TEST(Gradation, GrabOfAStandardClassFillsItsCapacityWithoutOverlap) {
  const Scene s = load_scene_text(R"({"water": {"depth": 10}, "seed": 8,
      "stones": {"density": 2700, "gradation": {"class": "LMA 40-200"}},
      "release": {"preset": "grab", "position": [0, 0, 7], "capacity": 3.0, "porosity": 0.4}})");
  const auto st = make_stones(s);
  double m = 0.0;
  for (std::size_t i = 0; i < st.size(); ++i) {
    m += st[i].density * sphere_volume(st[i].diameter);
    for (std::size_t j = i + 1; j < st.size(); ++j) {
      ASSERT_GT((st[i].position - st[j].position).norm(), 0.5 * (st[i].diameter + st[j].diameter))
          << i << " " << j;
    }
  }
  EXPECT_NEAR(m, 3.0 * 0.6 * 2700.0, 1e-6);  // solid rock of the capacity, exactly
}

}  // namespace
}  // namespace riprap::scene

namespace riprap::scene {
namespace {

TEST(Packing, TenThousandStonesInABargeHoldStartWithoutOverlap) {
  // 300 t of LMA 10-60 (about 11 000 stones) packed in a 30 x 8 x 4 m hold. Overlaps are
  // checked by a sweep along x (sorted centres; pairs closer in x than the largest diameter).
  const Scene s = load_scene_text(R"({"water": {"depth": 10}, "seed": 11,
      "stones": {"gradation": {"class": "LMA 10-60"}},
      "release": {"preset": "barge", "position": [0, 0], "hold_length": 30, "hold_width": 8,
                  "hold_height": 4, "load_mass": 300000, "draft": 3.0, "opening_time": 20},
      "domain": {"x": [-40, 60], "y": [-20, 20]}})");
  const auto st = make_stones(s);
  ASSERT_GT(st.size(), 10000u);
  double mass = 0.0, d_max = 0.0;
  for (const auto& x : st) {
    mass += x.density * sphere_volume(x.diameter);
    d_max = std::max(d_max, x.diameter);
  }
  EXPECT_NEAR(mass, 300000.0, 1e-6);  // the load, exactly (scaled sample, gradation.hpp)
  std::vector<std::size_t> order(st.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  // Compare in the hold (the barge does not sail here), sorted by x.
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return st[a].position.x() < st[b].position.x(); });
  std::size_t pairs = 0;
  for (std::size_t a = 0; a < order.size(); ++a) {
    const auto& p = st[order[a]];
    for (std::size_t b = a + 1; b < order.size(); ++b) {
      const auto& q = st[order[b]];
      if (q.position.x() - p.position.x() >= d_max) break;
      ++pairs;
      ASSERT_GT((p.position - q.position).norm(), 0.5 * (p.diameter + q.diameter))
          << "stones " << p.id << " and " << q.id << " overlap";
    }
  }
  EXPECT_GT(pairs, st.size());  // the sweep did look at neighbours
}

}  // namespace
}  // namespace riprap::scene
