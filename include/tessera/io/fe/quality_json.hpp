#pragma once
// JSON form of quality profiles (session files, `--profile FILE`) and reports (`fe check --json`).
// Header-only so the fe library needs no JSON dependency (users link tessera_io, which brings
// nlohmann_json) and fe stays below io: write a profile with
// io::write_file_atomic(path, to_json(profile).dump(2)). Profile form (docs/quality.md):
//   {"name": "thesis", "base": "thesis" | "none",
//    "limits": {"warping": {"hard_max": 45, "target_max": 15}, "skew": {}, ...}}
// A metric listed in "limits" replaces the base's limits for that metric; an empty object removes them.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tessera/core/status.hpp"
#include "tessera/io/params_json.hpp"
#include "tessera/fe/quality/quality_profile.hpp"
#include "tessera/fe/quality/quality_report.hpp"
#include "tessera/io/input_file.hpp"

namespace tessera::fe {

namespace quality_json_detail {
inline nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
}  // namespace quality_json_detail

/// The bounds that are set (metric_limits_fields); an absent bound is left out.
inline nlohmann::json to_json(const MetricLimits& l) {
  nlohmann::json j = nlohmann::json::object();
  for (const FieldInfo& f : metric_limits_fields.fields())
    if (auto v = std::get<std::optional<double>>(f.get(&l))) j[f.key] = *v;
  return j;
}

inline nlohmann::json to_json(const QualityProfile& p) {
  nlohmann::json limits = nlohmann::json::object();
  for (Metric m : all_metrics) limits[metric_name(m)] = to_json(p[m]);
  return {{"name", p.name}, {"base", "none"}, {"limits", limits}};
}

/// Throws Error(invalid_input) naming `where` and the offending key on anything unexpected.
inline QualityProfile quality_profile_from_json(const nlohmann::json& j, const std::string& where = "profile") {
  auto fail = [&](const std::string& what) { throw Error(StatusCode::invalid_input, where + ": " + what); };
  if (!j.is_object()) fail("expected a JSON object");
  QualityProfile p = QualityProfile::thesis();
  for (auto it = j.begin(); it != j.end(); ++it)
    if (it.key() != "name" && it.key() != "base" && it.key() != "limits") fail("unknown key \"" + it.key() + "\"");
  if (j.contains("base")) {
    if (!j["base"].is_string()) fail("\"base\" must be \"thesis\" or \"none\"");
    const std::string base = j["base"].get<std::string>();
    if (base == "none") p = QualityProfile{};
    else if (base != "thesis") fail("\"base\" must be \"thesis\" or \"none\", got \"" + base + "\"");
  }
  p.name = "custom";
  if (j.contains("name")) {
    if (!j["name"].is_string()) fail("\"name\" must be a string");
    p.name = j["name"].get<std::string>();
  }
  if (!j.contains("limits")) return p;
  if (!j["limits"].is_object()) fail("\"limits\" must be an object");
  for (auto it = j["limits"].begin(); it != j["limits"].end(); ++it) {
    const auto m = metric_from_name(it.key());
    if (!m) fail("unknown metric \"" + it.key() + "\" in limits");
    if (!it.value().is_object()) fail("limits." + it.key() + " must be an object");
    for (auto b = it.value().begin(); b != it.value().end(); ++b)
      if (!metric_limits_fields.find(b.key()))
        fail("limits." + it.key() + ": unknown bound \"" + b.key() + "\" (hard_min, hard_max, target_min, target_max)");
    MetricLimits l;
    io::read_fields(metric_limits_fields, it.value(), l, where + ": limits." + it.key());
    p[*m] = l;
  }
  return p;
}

/// Parses profile text; ParseError with line:column for malformed JSON, Error(invalid_input) for bad content.
inline QualityProfile quality_profile_from_text(const std::string& text, const std::string& name = "profile") {
  nlohmann::json j;
  io::check_json_depth(text, name);
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    SourceLocation where{name, 1, 1};
    for (std::size_t i = 0; i + 1 < e.byte && i < text.size(); ++i) {
      if (text[i] == '\n') ++where.line, where.column = 1;
      else ++where.column;
    }
    throw ParseError(where, std::string("expected valid JSON: ") + e.what());
  }
  return quality_profile_from_json(j, name);
}

/// Reads a profile file (Error(io_error) when it cannot be read).
inline QualityProfile load_quality_profile(const std::filesystem::path& path) {
  return quality_profile_from_text(io::read_input_file(path, io::max_json_input_bytes), path.string());
}

inline nlohmann::json to_json(const Histogram& h) {
  return {{"lo", h.lo}, {"hi", h.hi}, {"bin_width", h.bin_width()}, {"counts", h.counts}, {"below", h.below},
          {"above", h.above}};
}

inline nlohmann::json to_json(const CriterionStats& s) {
  using quality_json_detail::number;
  return {{"count", s.element_count},     {"hard_failing", s.hard_failing_count}, {"target_failing", s.target_failing_count},
          {"worst", number(s.worst)}, {"worst_shell", s.worst_shell}, {"min", number(s.min)},
          {"max", number(s.max)}, {"mean", number(s.mean)},     {"histogram", to_json(s.histogram)}};
}

/// Report object: "failing" / "below_target" (metric -> count), "worst" (metric -> value),
/// "criteria" (metric -> stats), "per_part" (list), "profile".
inline nlohmann::json to_json(const QualityReport& r) {
  nlohmann::json failing, below, worst, criteria;
  for (Metric m : all_metrics) {
    const CriterionStats& s = r.criteria[int(m)];
    failing[metric_name(m)] = s.hard_failing_count;
    below[metric_name(m)] = s.target_failing_count;
    worst[metric_name(m)] = quality_json_detail::number(s.worst);
    criteria[metric_name(m)] = to_json(s);
  }
  nlohmann::json parts = nlohmann::json::array();
  for (const PartQuality& p : r.parts) {
    nlohmann::json pf, pw, pc;
    for (Metric m : all_metrics) {
      pf[metric_name(m)] = p.criteria[int(m)].hard_failing_count;
      pw[metric_name(m)] = quality_json_detail::number(p.criteria[int(m)].worst);
      pc[metric_name(m)] = to_json(p.criteria[int(m)]);
    }
    parts.push_back({{"part", p.part}, {"id", p.part_id}, {"name", p.name}, {"shells", p.shell_count},
                     {"quads", p.quad_count}, {"trias", p.tria_count}, {"hard_failing_elements", p.hard_failing_element_count},
                     {"failing", pf}, {"worst", pw}, {"criteria", pc}});
  }
  return {{"shells", r.shell_count},
          {"quads", r.quad_count},
          {"trias", r.tria_count},
          {"hard_failing_elements", r.hard_failing_element_count},
          {"target_failing_elements", r.target_failing_element_count},
          {"failing", failing},
          {"below_target", below},
          {"worst", worst},
          {"criteria", criteria},
          {"per_part", parts},
          {"profile", to_json(r.profile)}};
}

}  // namespace tessera::fe
