// tessera fe check DECK [--profile FILE] [--json] [--histograms]: element quality report (thesis
// §2.1.2) and model topology; exit 3 when a hard limit is violated so it can gate a pipeline.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "commands.hpp"
#include "tessera/core/status.hpp"
#include "tessera/fe/quality/quality.hpp"
#include "tessera/io/fe/quality_json.hpp"
#include "tessera/fe/quality/quality_report.hpp"
#include "tessera/fe/topology/topology.hpp"
#include "tessera/io/fe/fe_io.hpp"
#include "tessera/io/input_file.hpp"

namespace tessera::cli {

namespace {

struct CheckArgs {
  std::string deck, profile;
  bool json = false, histograms = false, renumber = false, drop_nonfinite = false;
};

std::string limits_text(const fe::MetricLimits& l) {
  char buf[96];
  std::string s;
  auto add = [&](const char* what, const std::optional<double>& v) {
    if (!v) return;
    std::snprintf(buf, sizeof buf, "%s%s %g", s.empty() ? "" : ", ", what, *v);
    s += buf;
  };
  add("hard >=", l.hard_min);
  add("hard <=", l.hard_max);
  add("target >=", l.target_min);
  add("target <=", l.target_max);
  return s.empty() ? "-" : s;
}

void print_text(const fe::FeModel& model, const fe::TopologyResult& topo, const fe::QualityReport& rep,
                const CheckArgs& args) {
  std::printf("%s\n", args.deck.c_str());
  std::printf("  nodes %zu, shells %d (%d quads, %d trias), parts %zu\n", model.node_count(), rep.shell_count, rep.quad_count,
              rep.tria_count, model.part_count());
  std::printf("  components %d, boundary loops %d, non-manifold edges %d, coincident nodes %d\n", topo.component_count,
              topo.boundary_loop_count, topo.nonmanifold_edge_count, topo.coincident_node_count);
  std::printf("  profile \"%s\": %d elements violate a hard limit, %d miss a target\n\n", rep.profile.name.c_str(),
              rep.hard_failing_element_count, rep.target_failing_element_count);
  std::printf("  %-16s %9s %9s %12s %10s  %s\n", "criterion", "failing", "!target", "worst", "element", "limits");
  for (fe::Metric m : fe::all_metrics) {
    const fe::CriterionStats& s = rep.criteria[int(m)];
    if (s.element_count == 0) {  // skew and taper of a triangle-only mesh
      std::printf("  %-16s %9s %9s %12s %10s  %s\n", fe::metric_name(m), "-", "-", "n/a", "-",
                  limits_text(rep.profile[m]).c_str());
      continue;
    }
    const long long id = (long long)model.shell_id(std::size_t(s.worst_shell));
    std::printf("  %-16s %9d %9d %12.6g %10lld  %s\n", fe::metric_name(m), s.hard_failing_count, s.target_failing_count, s.worst,
                id, limits_text(rep.profile[m]).c_str());
  }
  std::printf("\n  %-8s %-24s %7s %7s %9s %9s %9s %9s\n", "part", "name", "shells", "failing", "min_ang", "max_ang",
              "warp", "aspect");
  for (const fe::PartQuality& p : rep.parts) {
    if (p.shell_count == 0) continue;
    auto w = [&](fe::Metric m) { return p.criteria[int(m)].worst; };
    std::printf("  %-8lld %-24.24s %7d %7d %9.3f %9.3f %9.3f %9.4f\n", (long long)p.part_id, p.name.c_str(), p.shell_count,
                p.hard_failing_element_count, w(fe::Metric::min_angle), w(fe::Metric::max_angle), w(fe::Metric::warping),
                w(fe::Metric::aspect));
  }
  if (!args.histograms) return;
  for (fe::Metric m : fe::all_metrics) {
    const fe::CriterionStats& s = rep.criteria[int(m)];
    const fe::Histogram& h = s.histogram;
    std::printf("\n  %s histogram (%d elements, bins of %g %s):\n", fe::metric_name(m), s.element_count, h.bin_width(),
                fe::metric_unit(m));
    if (h.below) std::printf("    %10s < %-9g %8d\n", "", h.lo, h.below);
    for (std::size_t i = 0; i < h.counts.size(); ++i)
      std::printf("    %10g .. %-9g %8d\n", h.lo + double(i) * h.bin_width(), h.lo + double(i + 1) * h.bin_width(),
                  h.counts[i]);
    if (h.above) std::printf("    %10s > %-9g %8d\n", "", h.hi, h.above);
  }
}

nlohmann::json make_json(const fe::FeModel& model, const fe::TopologyResult& topo, const fe::QualityReport& rep,
                         const CheckArgs& args) {
  nlohmann::json j = fe::to_json(rep);
  nlohmann::json worst_element;
  for (fe::Metric m : fe::all_metrics) {
    const std::int32_t s = rep.criteria[int(m)].worst_shell;
    worst_element[fe::metric_name(m)] = s >= 0 ? nlohmann::json(model.shell_id(std::size_t(s))) : nlohmann::json();
  }
  j["file"] = args.deck;
  j["nodes"] = model.node_count();
  j["parts"] = model.part_count();
  j["components"] = topo.component_count;
  j["boundary_loops"] = topo.boundary_loop_count;
  j["nonmanifold_edges"] = topo.nonmanifold_edge_count;
  j["coincident_nodes"] = topo.coincident_node_count;
  j["worst_element"] = worst_element;
  j["hard_violation"] = rep.hard_violation();
  return j;
}

}  // namespace

void register_fe_check(CLI::App& fe, CommandContext& ctx) {
  auto args = std::make_shared<CheckArgs>();
  auto* cmd = fe.add_subcommand("check", "Element quality report (thesis limits by default); exit 3 on a hard violation");
  cmd->add_option("deck", args->deck, "FE deck or mesh (.bdf .dat .k .inp .obj .off ...)")->required();
  cmd->add_option("--profile", args->profile, "Threshold profile (JSON, see docs/quality.md)");
  cmd->add_flag("--json", args->json, "Print one JSON object instead of the text report");
  cmd->add_flag("--histograms", args->histograms, "Also print the histogram of every criterion (text report)");
  cmd->add_flag("--renumber-duplicates", args->renumber, "Give repeated node/element ids new ids instead of failing");
  cmd->add_flag("--drop-nonfinite", args->drop_nonfinite, "Drop nodes with NaN/inf coordinates and the shells using them instead of failing");
  cmd->callback([args, &ctx] {
    try {
      fe::QualityParams params;
      if (!args->profile.empty()) params.profile = fe::load_quality_profile(args->profile);
      io::FeReadResult read = io::read_fe_file(args->deck, {.renumber_duplicates = args->renumber, .drop_nonfinite = args->drop_nonfinite});
      for (const auto& w : read.warnings) std::fprintf(stderr, "tessera: warning: %s\n", w.c_str());
      const fe::FeModel& model = read.model;
      const fe::QualityResult quality = fe::compute_quality(model, params);
      const fe::QualityReport report = fe::build_quality_report(model, quality);
      fe::TopologyParams tp;
      tp.collect_loops = false;
      const fe::TopologyResult topo = fe::analyze_topology(model, tp);
      if (args->json) std::cout << make_json(model, topo, report, *args).dump(2) << "\n";
      else print_text(model, topo, report, *args);
      ctx.exit_code = report.hard_violation() ? 3 : 0;
    } catch (...) {
      std::fprintf(stderr, "tessera: error: %s\n", io::user_message(std::current_exception(), args->deck).c_str());
      ctx.exit_code = 1;
    }
  });
}

}  // namespace tessera::cli
