#include "render/report.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <kainjow/mustache.hpp>

namespace riprap::render {

namespace {

using Json = nlohmann::ordered_json;
using Data = kainjow::mustache::data;

std::string num(const Json& v, int digits) {
  if (!v.is_number()) return "–";
  return fmt::format("{:.{}f}", v.get<double>(), digits);
}

std::string stat(const Json& s, const char* field, int digits) {
  return s.is_object() ? num(s.at(field), digits) : "–";
}

std::string point(const Json& p) {
  if (!p.is_array()) return "–";
  return fmt::format("({:.2f}, {:.2f}, {:.2f})", p[0].get<double>(), p[1].get<double>(),
                     p[2].get<double>());
}

// k of L = k V H / W^(1/6) implied by the class's mean drift (W in kg, V in m/s, H in m).
// summary.json holds it as classes[].practice_k (core/io/summary.cpp); older summaries do not.
std::string implied_k(const Json& cls, double speed, double depth) {
  if (cls.contains("practice_k")) return num(cls["practice_k"], 2);
  if (!cls["drift_x"].is_object() || speed <= 0.0 || depth <= 0.0) return "–";
  const double w = cls["mass"].get<double>();
  return fmt::format(
      "{:.2f}", cls["drift_x"]["mean"].get<double>() * std::pow(w, 1.0 / 6.0) / (speed * depth));
}

Data class_rows(const Json& s, double speed, double depth) {
  Data rows{Data::type::list};
  for (const auto& c : s["classes"]) {
    Data row;
    row.set("class", std::to_string(c["class"].get<int>()));
    row.set("diameter", num(c["diameter"], 3));
    row.set("mass", num(c["mass"], 2));
    row.set("count", std::to_string(c["count"].get<long>()));
    row.set("landed", std::to_string(c["landed"].get<long>()));
    row.set("drift_x_mean", stat(c["drift_x"], "mean", 2));
    row.set("drift_x_std", stat(c["drift_x"], "std", 2));
    row.set("drift_x_min", stat(c["drift_x"], "min", 2));
    row.set("drift_x_max", stat(c["drift_x"], "max", 2));
    row.set("drift_mean", stat(c["drift"], "mean", 2));
    row.set("settling",
            c["settling_time"].is_object()
                ? fmt::format("{:.2f} ± {:.2f}", c["settling_time"]["mean"].get<double>(),
                              c["settling_time"]["std"].get<double>())
                : "–");
    row.set("w_s", num(c["terminal_speed"], 3));
    row.set("w_sn", num(c["terminal_speed_schiller_naumann"], 3));
    row.set("k", implied_k(c, speed, depth));
    rows.push_back(row);
  }
  return rows;
}

Data exited_rows(const Json& s) {
  Data rows{Data::type::list};
  for (const auto& st : s["stones"]) {
    if (st["status"] != "exited") continue;
    Data row;
    row.set("id", std::to_string(st["id"].get<long>()));
    row.set("class", std::to_string(st["class"].get<int>()));
    row.set("diameter", num(st["diameter"], 3));
    row.set("time", num(st["exit_time"], 2));
    row.set("point", point(st["exit_point"]));
    rows.push_back(row);
  }
  return rows;
}

void scene_facts(const Json& s, Data& d, double& speed, double& depth) {
  const Json& sc = s["scene"];
  d.set("scene_name", sc["name"].get<std::string>());
  d.set("scene_description", sc["description"].get<std::string>());
  d.set("seed", std::to_string(sc["seed"].get<std::uint64_t>()));
  const Json& rel = sc["release"];
  d.set("release", fmt::format("preset \"{}\" at {} m", rel["preset"].get<std::string>(),
                               point(rel["position"])));
  depth = sc["water"].is_object() ? sc["water"]["depth"].get<double>() : 0.0;
  speed = sc["current"]["depth_mean_speed"].get<double>();
  d.set("water", sc["water"].is_object()
                     ? fmt::format("depth {:.2f} m, density {:.0f} kg/m³, ν = {:.3g} m²/s", depth,
                                   sc["water"]["density"].get<double>(),
                                   sc["water"]["kinematic_viscosity"].get<double>())
                     : "none (dry run)");
  d.set("current", fmt::format("{} profile, depth-mean speed {:.2f} m/s toward {:.0f}° (0° = +x)",
                               sc["current"]["profile"].get<std::string>(), speed,
                               sc["current"]["direction_deg"].get<double>()));
  d.set("drag", sc["drag"].get<std::string>());
  d.set("drag_reference", sc["drag_reference"].get<std::string>());
  d.set("added_mass", fmt::format("{:g}", sc["added_mass"].get<double>()));
}

// The three quality goals of the trade in one paragraph each: accurate, sufficient, uniform
// (summary.json run.placement, analysis/placement.hpp).
std::string placement_text(const Json& p) {
  const Json& a = p.at("accurate");
  const Json& s = p.at("sufficient");
  const Json& u = p.at("uniform");
  std::string text = fmt::format(
      "<b>Accurate:</b> {:.1f} % of the mass rests inside; the resting mass centroid lies {:.2f} m "
      "along and {:.2f} m across the current from the area's centroid. ",
      100.0 * a.at("mass_share_inside").get<double>(), a.at("along_current").get<double>(),
      a.at("cross_current").get<double>());
  if (s.at("coverage").is_number()) {
    text += fmt::format(
        "<b>Sufficient:</b> {:.1f} % of the design area has at least the design thickness of "
        "{:.2f} m (mean {:.2f} m, porosity {:.2f}); {:.2f} m³ of {:.2f} m³ rock rests outside it "
        "or left the domain. ",
        100.0 * s.at("coverage").get<double>(), s.at("design_thickness").get<double>(),
        s.at("mean_thickness_inside").get<double>(), s.at("porosity").get<double>(),
        s.at("rock_volume_wasted").get<double>(), s.at("rock_volume").get<double>());
  } else {
    text += fmt::format(
        "<b>Sufficient:</b> no design thickness given; mean thickness inside "
        "{:.2f} m. ",
        s.at("mean_thickness_inside").get<double>());
  }
  text += fmt::format("<b>Uniform:</b> coefficient of variation of the thickness {:.2f}",
                      u.at("thickness_cv").get<double>());
  const Json& patch = u.at("largest_thin_patch");
  if (patch.is_object() && patch.at("cells").get<long>() > 0) {
    const Json& c = patch.at("centre");
    text += fmt::format(
        "; the largest patch thinner than half the design thickness covers "
        "{:.1f} m² around ({:.1f}, {:.1f}) m",
        patch.at("area").get<double>(), c.at(0).get<double>(), c.at(1).get<double>());
  }
  return text + ".";
}

// A campaign of throws (summary.json run.campaign, analysis/campaign.hpp): how the layer grew,
// where it is thin, where rock is wasted, and the next throw.
std::string campaign_text(const Json& c) {
  const Json& throws = c.at("throws");
  std::string text = fmt::format(
      "<b>Campaign:</b> {} throws ({}), one every {:.1f} s ({}); {:.1f} t placed of {:.1f} t "
      "loaded.",
      throws.size(), c.at("pattern").get<std::string>(), c.at("interval").get<double>(),
      c.at("interval_rule").get<std::string>() == "given" ? "given" : "auto",
      c.at("mass_placed").get<double>() / 1000.0, c.at("load_total").get<double>() / 1000.0);
  std::string growth;
  std::size_t unsettled = 0;
  for (const Json& t : throws) {
    if (!t.at("at_rest_before_next").get<bool>()) ++unsettled;
    if (!t.contains("layer")) continue;
    const Json& cov = t.at("layer").at("coverage");
    growth +=
        (growth.empty() ? "" : ", ") +
        (cov.is_number()
             ? fmt::format("{:.0f} %", 100.0 * cov.get<double>())
             : fmt::format("{:.2f} m", t.at("layer").at("mean_thickness_inside").get<double>()));
  }
  if (!growth.empty())
    text += " Layer after each throw (coverage, or mean thickness): " + growth + ".";
  if (unsettled > 0)
    text += fmt::format(
        " <b>{} throw(s) opened before the deposit below had come to rest</b> (set a longer "
        "campaign.interval).",
        unsettled);
  if (c.contains("final") && c.at("final").is_object()) {
    const Json& f = c.at("final");
    const Json& d = f.at("largest_deficit");
    if (d.is_object())
      text += fmt::format(
          " Thinnest: the largest deficit is {:.1f} m² around ({:.1f}, {:.1f}) m, {:.2f} m³ of "
          "layer missing.",
          d.at("area").get<double>(), d.at("centre").at(0).get<double>(),
          d.at("centre").at(1).get<double>(), d.at("bulk_volume").get<double>());
    const Json& w = c.at("wasted");
    text += fmt::format(" Wasted: {:.1f} t rests outside the design area",
                        w.at("mass_outside").get<double>() / 1000.0);
    if (w.at("centroid_outside").is_array())
      text += fmt::format(" (centroid ({:.1f}, {:.1f}) m)",
                          w.at("centroid_outside").at(0).get<double>(),
                          w.at("centroid_outside").at(1).get<double>());
    if (w.at("excess_bulk_volume_inside").is_number())
      text += fmt::format(", and {:.2f} m³ of layer lies above the design thickness inside it",
                          w.at("excess_bulk_volume_inside").get<double>());
    text += ".";
  }
  const Json& n = c.at("suggested_next_throw");
  if (n.is_object()) {
    text += fmt::format(" <b>Next throw:</b> release at ({:.2f}, {:.2f}) m",
                        n.at("release").at(0).get<double>(), n.at("release").at(1).get<double>());
    if (n.at("load_mass").is_number())
      text += fmt::format(
          " with {:.1f} t{}", n.at("load_mass").get<double>() / 1000.0,
          n.at("capped_at_hold").get<bool>() ? " (a full hold; the deficit is larger)" : "");
    text += fmt::format(", to put its resting centroid on ({:.2f}, {:.2f}) m.",
                        n.at("target").at(0).get<double>(), n.at("target").at(1).get<double>());
  }
  return text;
}

// The per-class verdict of the fidelity criterion (summary.json run.fidelity.classes).
void fidelity_facts(const Json& f, Data& d) {
  d.set("recommended", f.value("recommended", std::string("–")));
  Data rows{Data::type::list};
  const bool cloud = f.value("release", std::string()) == "compact";
  for (const auto& c : f.value("classes", Json::array())) {
    Data row;
    row.set("class", std::to_string(c["class"].get<int>()));
    row.set("diameter", num(c["diameter"], 3));
    row.set("mode", c["mode"].get<std::string>());
    row.set("w_s", num(c["terminal_speed"], 2));
    row.set("measure",
            cloud ? fmt::format("Z<sub>f</sub> = {:.1f} m", c["fallout_height"].get<double>())
                  : fmt::format("w = {:.2f} m/s ({:.0f} % of w<sub>s</sub>)",
                                c["plume_speed"].get<double>(),
                                100.0 * c["plume_ratio"].get<double>()));
    row.set("change", fmt::format("{:.1f} %", 100.0 * c["drift_change"].get<double>()));
    row.set("verdict", c["exceeds_tolerance"].get<bool>() ? "two-way" : "one-way accurate");
    rows.push_back(row);
  }
  d.set("has_fidelity_classes", !rows.is_empty_list());
  d.set("fidelity_classes", rows);
  d.set("fidelity_tolerance",
        f.contains("tolerance")
            ? fmt::format("{:.0f} %", 100.0 * f["tolerance"]["drift_change"].get<double>())
            : "–");
}

void run_facts(const Json& s, Data& d) {
  const Json& run = s["run"];
  d.set("version", s["riprap"]["version"].get<std::string>());
  d.set("coupling", run["fidelity"]["coupling"].get<std::string>());
  d.set("fidelity_reason", run["fidelity"]["reason"].get<std::string>());
  d.set("contacts", run["fidelity"]["contacts"].get<std::string>());
  fidelity_facts(run["fidelity"], d);
  d.set("turbulence", run.contains("turbulence") ? run["turbulence"]["text"].get<std::string>()
                                                 : std::string("none"));
  const Json& ts = run["time_stepping"];
  std::string stepping = ts["integrator"].get<std::string>();
  if (ts.contains("relaxation_fraction")) {
    stepping += fmt::format("; step fraction {:g} of the relaxation time, at most {:g} s",
                            ts["relaxation_fraction"].get<double>(), ts["max_step"].get<double>());
  } else if (ts.contains("contact_substeps")) {
    stepping += fmt::format("; {} contact substeps (smallest step {:.3g} s), {} free-flight steps",
                            ts["contact_substeps"].get<long>(), ts["dt_min"].get<double>(),
                            ts["free_flight_substeps"].get<long>());
  }
  d.set("time_stepping", stepping);
  d.set("steps", std::to_string(run["steps"].get<long>()));
  d.set("simulated_time", num(run["simulated_time"], 2));
  d.set("wall_simulation", num(s["wall_time"]["simulation_s"], 3));
  const long n = run["stones"].get<long>(), landed = run["landed"].get<long>();
  const long exited = run["exited"].get<long>(), in_flight = run["in_flight"].get<long>();
  d.set("stone_count", std::to_string(n));
  d.set("landed", std::to_string(landed));
  d.set("exited", exited > 0 ? Data(std::to_string(exited)) : Data(false));
  d.set("in_flight", in_flight > 0 ? Data(std::to_string(in_flight)) : Data(false));
  d.set("has_exited", exited > 0);
  Data warnings{Data::type::list};
  for (const auto& w : run["warnings"]) {
    Data item;
    item.set("text", w.get<std::string>());
    warnings.push_back(item);
  }
  if (run.contains("design") && run["design"].is_object()) {
    const Json& g = run["design"];
    std::string text = fmt::format(
        "{} of {} stones ({:.1f} % of the stones, {:.1f} % of the mass) landed "
        "inside the design area",
        g["landed_inside"].get<long>(), g["stones"].get<long>(),
        100.0 * g["share_inside"].get<double>(), 100.0 * g["mass_share_inside"].get<double>());
    if (g.contains("rest_inside")) {
      text += fmt::format("; {} ({:.1f} % of the mass) came to rest inside it",
                          g["rest_inside"].get<long>(),
                          100.0 * g["rest_mass_share_inside"].get<double>());
    }
    d.set("design_text", text + ".");
    d.set("has_design", true);
    d.set("placement_text", run.contains("placement") ? placement_text(run["placement"]) : "");
    d.set("has_placement", run.contains("placement"));
    d.set("campaign_text", run.contains("campaign") ? campaign_text(run["campaign"]) : "");
    d.set("has_campaign", run.contains("campaign"));
  } else {
    d.set("campaign_text", run.contains("campaign") ? campaign_text(run["campaign"]) : "");
    d.set("has_campaign", run.contains("campaign"));
    d.set("has_design", false);
    d.set("has_placement", false);
  }
  d.set("has_warnings", !run["warnings"].empty());
  d.set("warnings", warnings);
}

std::string percent(const Json& v) {
  return v.is_number() ? fmt::format("{:.1f} %", 100.0 * v.get<double>()) : "–";
}

// Gradation requested vs realised (summary.json "gradation", written by core/scene).
void gradation_facts(const Json& s, Data& d) {
  if (!s.contains("gradation") || !s["gradation"].is_object()) {
    d.set("has_gradation", false);
    return;
  }
  const Json& g = s["gradation"];
  d.set("has_gradation", true);
  std::string kind = g.value("kind", std::string("table"));
  if (g.contains("class") && g["class"].is_string()) kind += " " + g["class"].get<std::string>();
  d.set("gradation_kind", kind);
  Data rows{Data::type::list};
  const Json& req = g["requested"];
  const Json& got = g["realised"];
  const std::pair<const char*, const char*> keys[] = {{"d15", "d<sub>15</sub> [m]"},
                                                      {"d50", "d<sub>50</sub> [m]"},
                                                      {"d85", "d<sub>85</sub> [m]"},
                                                      {"m50", "M<sub>50</sub> [kg]"},
                                                      {"mean_mass", "mean mass [kg]"},
                                                      {"total_mass", "total mass [kg]"},
                                                      {"count", "stones"}};
  for (const auto& [key, label] : keys) {
    const bool has_req = req.contains(key) && req[key].is_number();
    const bool has_got = got.contains(key) && got[key].is_number();
    if (!has_req && !has_got) continue;
    Data row;
    row.set("label", std::string(label));
    const int digits = std::string(key)[0] == 'd' ? 3 : std::string(key) == "count" ? 0 : 1;
    row.set("requested", has_req ? num(req[key], digits) : "–");
    row.set("realised", has_got ? num(got[key], digits) : "–");
    rows.push_back(row);
  }
  d.set("gradation_rows", rows);
  Data classes{Data::type::list};
  for (const auto& c : g["classes"]) {
    Data row;
    row.set("name", c.contains("name") ? c["name"].get<std::string>()
                                       : std::to_string(c["class"].get<int>()));
    row.set("range",
            fmt::format("{:.3f} – {:.3f}", c["d_min"].get<double>(), c["d_max"].get<double>()));
    row.set("requested", percent(c["requested_mass_share"]));
    row.set("realised", percent(c["realised_mass_share"]));
    row.set("count", c["count"].is_number() ? std::to_string(c["count"].get<long>()) : "–");
    classes.push_back(row);
  }
  d.set("gradation_classes", classes);
  Data limits{Data::type::list};
  bool has_en = false;
  if (g.contains("en13383") && g["en13383"].is_object()) {
    const Json& en = g["en13383"];
    d.set("en_reference", en.value("reference", std::string()));
    for (const char* k : {"ell", "nll", "nul", "eul"}) {
      if (!en.contains(k)) continue;
      const Json& l = en[k];
      Data row;
      std::string name = k;
      for (auto& ch : name) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
      row.set("name", name);
      row.set("limit", num(l["limit"], 1));
      row.set("share", percent(l["share_below"]));
      row.set("required", fmt::format("{:.0f} – {:.0f} %", 100.0 * l["required"][0].get<double>(),
                                      100.0 * l["required"][1].get<double>()));
      row.set("ok", l["within"].get<bool>() ? "yes" : "NO");
      limits.push_back(row);
      has_en = true;
    }
  }
  d.set("has_en", has_en);
  d.set("en_limits", limits);
}

Data figure_list(const std::vector<EmbeddedFigure>& figures) {
  Data list{Data::type::list};
  for (const auto& f : figures) {
    Data item;
    item.set("key", f.key);
    item.set("title", f.title);
    item.set("caption", f.caption);
    item.set("file", f.file);
    item.set("src", f.data_uri);
    list.push_back(item);
  }
  return list;
}

// Renders a template with the shared style sheet (templates/report.css) filled in.
std::string render_checked(const std::string& tmpl, Data& d) {
  d.set("css", report_css_template());
  kainjow::mustache::mustache m{tmpl};
  if (!m.is_valid()) throw std::runtime_error("report template: " + m.error_message());
  std::string html = m.render(d);
  if (!m.is_valid()) throw std::runtime_error("report rendering: " + m.error_message());
  return html;
}

}  // namespace

std::string render_comparison(const std::vector<Json>& summaries,
                              const std::vector<std::string>& names,
                              const std::vector<EmbeddedFigure>& figures, const std::string& tmpl) {
  Data d;
  Data runs{Data::type::list};
  try {
    d.set("scene_name", summaries.at(0)["scene"]["name"].get<std::string>());
    for (std::size_t i = 0; i < summaries.size(); ++i) {
      const Json& s = summaries[i];
      Data row;
      row.set("folder", names.at(i));
      row.set("name", s["scene"]["name"].get<std::string>());
      row.set("speed", num(s["scene"]["current"]["depth_mean_speed"], 2));
      row.set("landed", std::to_string(s["run"]["landed"].get<long>()));
      row.set("stones", std::to_string(s["run"]["stones"].get<long>()));
      Data cells{Data::type::list};
      for (const auto& c : s["classes"]) {
        Data cell;
        cell.set("drift", stat(c["drift_x"], "mean", 2));
        cell.set("settling", stat(c["settling_time"], "mean", 2));
        cells.push_back(cell);
      }
      row.set("cells", cells);
      runs.push_back(row);
    }
    Data heads{Data::type::list};
    for (const auto& c : summaries.at(0)["classes"]) {
      Data h;
      h.set("diameter", num(c["diameter"], 3));
      heads.push_back(h);
    }
    d.set("class_heads", heads);
    d.set("version", summaries.at(0)["riprap"]["version"].get<std::string>());
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("summary.json lacks a field the comparison needs: ") +
                             e.what());
  }
  d.set("runs", runs);
  d.set("figures", figure_list(figures));
  return render_checked(tmpl, d);
}

std::string render_report(const Json& s, const std::vector<EmbeddedFigure>& figures,
                          const std::string& note, const std::string& tmpl) {
  Data d;
  double speed = 0.0, depth = 0.0;
  try {
    scene_facts(s, d, speed, depth);
    run_facts(s, d);
    gradation_facts(s, d);
    d.set("classes", class_rows(s, speed, depth));
    d.set("exited_stones", exited_rows(s));
    double total = 0.0;
    for (const auto& st : s["stones"]) total += st["mass"].get<double>();
    d.set("total_mass_t", fmt::format("{:.2f}", total / 1000.0));
    d.set("class_count", std::to_string(s["classes"].size()));
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("summary.json lacks a field the report needs: ") +
                             e.what());
  }
  d.set("empirical_note",
        speed > 0.0 ? "The empirical formula fits single stones in practice; a k far from 0.74-0.9 "
                      "points at the drag law (C_D) or at the current profile rather than at the "
                      "formula."
                    : "No current: the empirical drift formula does not apply.");
  d.set("figures", figure_list(figures));
  d.set("has_figures", !figures.empty());
  d.set("figure_note", note);
  d.set("has_figure_note", !note.empty());
  return render_checked(tmpl, d);
}

}  // namespace riprap::render
