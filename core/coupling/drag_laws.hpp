#pragma once
// Drag laws for a stone in water. Every law returns the implicit drag coefficient
//   beta [kg/s]  with  F_drag = beta (u_f - v)                           (STYLE.md section 1)
// from the stone's volume-equivalent diameter d, the slip speed |u_f - v|, the water density and
// kinematic viscosity, and the fluid fraction eps seen by the stone (1 for an isolated stone; the
// grid solver supplies it in two-way coupling). For a standard-drag law
//   beta = 3 pi mu d * (C_D Re / 24),   Re = |u_f - v| d / nu,
// so C_D is what each law defines. All C_D refer to the projected area pi d^2/4 of the
// volume-equivalent sphere. References and valid ranges per law below;
// formulas as coded in MFIX/CFDEM.
#include <atomic>
#include <cstdint>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace riprap::coupling {

/// Schiller & Naumann (1933), VDI Z. 77:318: C_D = 24/Re (1 + 0.15 Re^0.687), Re <= 1000;
/// 0.44 above (Newton regime). Valid for spheres to Re ~ 2e5 (below the drag crisis).
struct SchillerNaumann {};
/// CFDEMcoupling KochHillDrag as coded (what the source study ran; CFDEMcoupling `KochHillDrag.C`):
/// Hill, Koch & Ladd (2001) F0 with 16.14 and the dense F3 branch everywhere, eps clamped to [0.4,
/// 1]. Its isolated high-Re limit C_D = 1.086 is 2.5x the sphere's 0.44: it is not the Benyahia
/// extension.
struct KochHillCfdem {};
/// Hill-Koch-Ladd with the Benyahia, Syamlal & O'Brien (2006, Powder Technol. 162:166) extension to
/// all Re and volume fractions, as in MFIX `drag_gs.f`. Isolated limit C_D -> 0.44.
struct BenyahiaHkl {};
/// Di Felice (1994, Int. J. Multiphase Flow 20:153): C_D = (0.63 + 4.8/sqrt(Re))^2 (Dallavalle)
/// times the voidage function eps^(2 - chi), as in CFDEM `DiFeliceDrag.C`.
struct DiFelice {};
/// Haider & Levenspiel (1989, Powder Technol. 58:63), non-spherical particles of sphericity phi_s:
/// C_D = 24/Re (1 + A Re^B) + C/(1 + D/Re). Valid Re < 2.6e5.
struct HaiderLevenspiel {
  double sphericity = 1.0;
};
/// Ganser (1993, Powder Technol. 77:143), isometric particles of sphericity phi_s (Stokes shape
/// factor K1, Newton shape factor K2). Valid Re K1 K2 < 1e5.
struct Ganser {
  double sphericity = 1.0;
};
/// Brown & Lawler (2003, J. Environ. Eng. 129:222): C_D = 24/Re (1 + 0.15 Re^0.681)
/// + 0.407/(1 + 8710/Re), fitted to sphere data for Re < 2e5.
struct BrownLawler {};
/// Cheng (2009, Powder Technol. 189:395): C_D = 24/Re (1 + 0.27 Re)^0.43
/// + 0.47 (1 - exp(-0.04 Re^0.38)), spheres, Re < 2e5.
struct Cheng {};

/// Gidaspow (1994, Multiphase Flow and Fluidization, Academic Press, ch. 5, eqs. 5.64-5.65 as
/// used in MFIX DRAG_TYPE = 'GIDASPOW'): the dense-bed branch is Ergun (1952, Chem. Eng. Prog.
/// 48:89), beta_gs = 150 phi^2 mu / (eps d^2) + 1.75 phi rho |u_r| / d for eps < 0.8; above it
/// Wen & Yu (1966, Chem. Eng. Prog. Symp. Ser. 62:100), beta_gs = 3/4 C_D eps phi rho |u_r| / d
/// eps^-2.65 with C_D = 24 / (eps Re) (1 + 0.15 (eps Re)^0.687) (0.44 above eps Re = 1000).
/// phi = 1 - eps, u_r the interstitial slip; per stone beta = beta_gs V_p / phi. With the
/// model-A fluid (-eps grad p) a fixed bed then has exactly Ergun's pressure drop. Isolated
/// limit: Schiller-Naumann. The two branches do not meet at eps = 0.8 (a known step of the law).
struct Gidaspow {};
/// Stokes (1851) creeping flow: C_D = 24/Re. Exact for Re -> 0, within 10 % up to Re ~ 0.5;
/// for fine sediment and for analytic tests, not for stones.
struct Stokes {};

using DragLaw = std::variant<SchillerNaumann, KochHillCfdem, BenyahiaHkl, DiFelice,
                             HaiderLevenspiel, Ganser, BrownLawler, Cheng, Gidaspow, Stokes>;

/// Counts of drag evaluations whose fluid fraction lay outside the law's range and was clamped
/// (Koch-Hill CFDEM to [0.4, 1], Di Felice to [0.3, 1], Benyahia-HKL to phi in [1e-10, 1],
/// Gidaspow to [0.1, 1]; the
/// single-sphere laws ignore eps). Thread-safe; the caller owns it (the run loop, the two-way
/// coupling) and reports it.
struct DragClamps {
  std::atomic<std::int64_t> below{0};  ///< eps below the law's floor (raised to the floor)
  std::atomic<std::int64_t> above{0};  ///< eps above 1 (lowered to 1)
  std::int64_t total() const { return below.load() + above.load(); }
};

struct DragInput {
  double diameter;               ///< volume-equivalent diameter d [m]
  double slip_speed;             ///< |u_f - v| [m/s]
  double fluid_density;          ///< rho [kg/m^3]
  double viscosity;              ///< kinematic nu [m^2/s]
  double eps = 1.0;              ///< fluid fraction seen by the stone (1 = isolated)
  DragClamps* clamps = nullptr;  ///< counts clamped eps when set
};

/// The fluid fraction range the law accepts unclamped, [floor, 1] (floor 0 for laws that take
/// any eps in (0, 1] or ignore it).
double drag_fluid_fraction_floor(const DragLaw& law);

/// Implicit drag coefficient beta [kg/s] of one stone.
double drag_beta(const DragLaw& law, const DragInput& in);
/// Effective drag coefficient C_D = beta |u_r| / (rho/2 pi d^2/4 |u_r|^2) at particle Reynolds
/// number Re = |u_r| d / nu and fluid fraction eps.
double drag_cd(const DragLaw& law, double reynolds, double eps = 1.0);

/// snake_case name of the law as written in scenes ("schiller_naumann", ...).
std::string_view drag_name(const DragLaw& law);
/// One-line description with its reference, for the report.
std::string_view drag_reference(const DragLaw& law);
/// Every law name, in table order (the scene table lists these).
const std::vector<std::string>& drag_names();
/// The law of that name with the given sphericity (used by shape-aware laws only);
/// returns false for an unknown name.
bool make_drag_law(std::string_view name, double sphericity, DragLaw& out);
/// True when the law uses the stone's sphericity.
bool drag_uses_sphericity(const DragLaw& law);

}  // namespace riprap::coupling
