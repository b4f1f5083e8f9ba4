// The standard armourstone gradings of EN 13383-1:2002 ("Armourstone - Part 1: Specification"),
// clause 4.3, as reproduced in CIRIA/CUR/CETMEF (2007) The Rock Manual, C683, section 3.4.3:
//  - coarse gradings CP (limits are square-mesh sieve sizes): EN 13383-1 Table 2, Rock Manual
//    Table 3.5. Share by mass passing: ELL 0-5 %, NLL 0-15 %, NUL 90-100 %, EUL 98-100 %; the
//    narrow CP 90/180 allows NLL 0-20 % and NUL 80-100 %. The four wide gradings also allow at
//    most 50 % passing an intermediate sieve: CP 45/125 at 63 mm, CP 63/180 at 90 mm, CP 90/250
//    at 125 mm, CP 45/180 at 63 mm.
//  - light (LMA) and heavy (HMA) gradings, category A (limits are stone masses; the effective
//    mean mass M_em = total mass / number of stones of a sample must lie in the window):
//    EN 13383-1 Tables 3 and 4, Rock Manual Table 3.6. Share by mass lighter than the limit:
//    ELL < 5 %, NLL 0-10 %, NUL 70-100 %, EUL > 97 %.
// Checked against the secondary sources available (a transcription of prEN 13383-1:2021, the
// NEN-EN 13383-1 table of the `breakwater` Python package, a Rock Manual summary): every CP sieve
// size, the CP 90/180 and intermediate-sieve rules above, the LMA/HMA percentage rules, every
// NLL/NUL and most M_em windows. LMA 15-120 is in none of those class lists (only in third-party
// calculators): it is kept, marked as not confirmed as a standard class. The ELL/EUL masses are
// the standard's values as the author knows them. The EN table numbers are those of the 2002
// edition as cited by the Rock Manual.
#include <algorithm>
#include <cctype>

#include "scene/gradation.hpp"

namespace riprap::scene {

namespace {

constexpr const char* kCoarse = "EN 13383-1:2002 Table 2, as reproduced in CIRIA C683 Table 3.5";
constexpr const char* kLight = "EN 13383-1:2002 Table 3, as reproduced in CIRIA C683 Table 3.6";
constexpr const char* kHeavy = "EN 13383-1:2002 Table 4, as reproduced in CIRIA C683 Table 3.6";

En13383Class coarse(const char* name, double ell, double nll, double nul, double eul,
                    double mid = 0.0, double nll_hi = 0.15, double nul_lo = 0.90) {
  En13383Class c{name, "coarse", ell,    nll,    nul, eul,  0.0,    0.0,
                 0.05, 0.0,      nll_hi, nul_lo, 1.0, 0.98, kCoarse};
  c.mid = mid;
  c.mid_max = mid > 0.0 ? 0.5 : 1.0;
  return c;
}
En13383Class mass_class(const char* name, const char* group, double ell, double nll, double nul,
                        double eul, double mem_lo, double mem_hi) {
  return {name, group,  ell,    nll,  nul,
          eul,  mem_lo, mem_hi, 0.05, 0.0,
          0.10, 0.70,   1.0,    0.97, std::string(group) == "light" ? kLight : kHeavy};
}

En13383Class not_confirmed(En13383Class c) {
  c.standard = false;
  c.note =
      "not confirmed as an EN 13383-1 class: absent from the class lists of prEN 13383-1:2021 "
      "and NEN-EN 13383-1 available here; limits as assumed";
  return c;
}

std::string squash(const std::string& s) {
  std::string out;
  for (char ch : s) {
    if (ch == ' ' || ch == '_') continue;
    out += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  }
  return out;
}

}  // namespace

const std::vector<En13383Class>& en13383_classes() {
  static const std::vector<En13383Class> table = {
      // name, ELL, NLL, NUL, EUL, intermediate sieve (at most 50 % passing): sizes [m]
      coarse("CP 45/125", 0.0224, 0.045, 0.125, 0.180, 0.063),
      coarse("CP 63/180", 0.0315, 0.063, 0.180, 0.250, 0.090),
      coarse("CP 90/250", 0.045, 0.090, 0.250, 0.360, 0.125),
      coarse("CP 45/180", 0.0224, 0.045, 0.180, 0.250, 0.063),
      coarse("CP 90/180", 0.045, 0.090, 0.180, 0.250, 0.0, 0.20, 0.80),
      // name, ELL, NLL, NUL, EUL [kg], M_em window [kg]
      mass_class("LMA 5-40", "light", 1.5, 5, 40, 80, 10, 20),
      mass_class("LMA 10-60", "light", 2, 10, 60, 120, 20, 35),
      not_confirmed(mass_class("LMA 15-120", "light", 3, 15, 120, 200, 35, 60)),
      mass_class("LMA 40-200", "light", 15, 40, 200, 300, 80, 120),
      mass_class("LMA 60-300", "light", 30, 60, 300, 450, 120, 190),
      mass_class("LMA 15-300", "light", 5, 15, 300, 450, 45, 135),
      mass_class("HMA 300-1000", "heavy", 200, 300, 1000, 1500, 540, 690),
      mass_class("HMA 1000-3000", "heavy", 650, 1000, 3000, 4500, 1700, 2100),
      mass_class("HMA 3000-6000", "heavy", 2000, 3000, 6000, 9000, 4200, 4800),
      mass_class("HMA 6000-10000", "heavy", 4000, 6000, 10000, 15000, 7500, 8500),
      mass_class("HMA 10000-15000", "heavy", 6500, 10000, 15000, 22500, 12000, 13000),
  };
  return table;
}

const En13383Class* find_en13383(const std::string& name) {
  const std::string key = squash(name);
  for (const auto& c : en13383_classes()) {
    if (squash(c.name) == key) return &c;
  }
  return nullptr;
}

}  // namespace riprap::scene
