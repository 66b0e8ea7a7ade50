// tessera fe unwarp DECK -o OUT [--json] [--part PID]... [--warping-limit DEG ...]: warping removal
// (thesis §2.3.1), the deck written back in its own format with only the moved GRIDs regenerated.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "fe_repair_io.hpp"
#include "param_options.hpp"
#include "tessera/core/status.hpp"
#include "tessera/fe/unwarp/unwarp.hpp"

namespace tessera::cli {

namespace {

struct UnwarpArgs {
  DeckOptions deck;
  std::vector<std::int64_t> parts;
  fe::UnwarpParams params;
};

nlohmann::json report_json(const fe::FeModel& m, const fe::UnwarpResult& r, double seconds) {
  nlohmann::json j = repair_json({.seconds = seconds,
                                  .nodes_moved = r.nodes_moved_count,
                                  .max_displacement = r.max_displacement,
                                  .max_surface_distance = r.max_surface_distance},
                                 r.quality_before, r.quality_after);
  j["iterations"] = r.iteration_count;
  j["warped_before"] = r.warped_before_count;
  j["warped_after"] = r.warped_after_count;
  j["corners"] = r.corner_count;
  j["degenerate_skipped"] = r.degenerate_count;
  j["duplicates_skipped"] = r.duplicate_count;
  nlohmann::json rem = nlohmann::json::array();
  for (const auto& q : r.remaining) rem.push_back({{"element", m.shell_id(q.shell)}, {"warping", std::isfinite(q.warping_deg) ? nlohmann::json(q.warping_deg) : nlohmann::json(nullptr)}, {"reason", fe::to_string(q.reason)}});
  j["remaining"] = rem;
  return j;
}

void print_text(const fe::FeModel& m, const fe::UnwarpResult& r, double seconds) {
  std::printf("unwarp: %d quads above the limit before, %d after; %d iterations, %d nodes moved (max %.4g, max %.4g off the surface), %.3f s\n",
              r.warped_before_count, r.warped_after_count, r.iteration_count, r.nodes_moved_count, r.max_displacement,
              r.max_surface_distance, seconds);
  if (r.degenerate_count || r.duplicate_count)
    std::printf("skipped: %d degenerate or non-finite quads, %d duplicate quads\n", r.degenerate_count, r.duplicate_count);
  std::printf("hard failing elements: %d -> %d\n", r.quality_before.hard_failing_element_count, r.quality_after.hard_failing_element_count);
  for (const auto& q : r.remaining)
    std::printf("  remaining: element %lld warping %.2f deg (%s)\n", (long long)m.shell_id(q.shell), q.warping_deg, fe::to_string(q.reason));
}

}  // namespace

void register_fe_unwarp(CLI::App& fe, CommandContext& ctx) {
  auto args = std::make_shared<UnwarpArgs>();
  auto* cmd = fe.add_subcommand("unwarp", "Flatten warped quads onto their smoothing planes (thesis §2.3.1); corners stay fixed");
  add_deck_options(*cmd, args->deck, true);
  cmd->add_option("--part", args->parts, "unwarp only the quads of this part (PID); repeatable");
  add_field_options(*cmd, fe::unwarp_fields, args->params);
  cmd->callback([args, &ctx] {
    run_reporting_errors(args->deck, ctx.exit_code, [&] {
      io::FeReadResult read = read_deck(args->deck);
      fe::FeModel& model = read.model;
      const std::vector<std::int32_t> shells = shells_of_parts(model, args->parts, args->deck);
      fe::UnwarpParams params = args->params;
      params.only_shells = shells;
      const auto t0 = std::chrono::steady_clock::now();
      const fe::UnwarpResult r = fe::unwarp(model, params);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      throw_if_failed(r.status);
      model.apply_node_moves(r.nodes, r.positions);
      write_deck(model, args->deck);
      if (args->deck.json) std::cout << report_json(model, r, seconds).dump(2) << "\n";
      else print_text(model, r, seconds);
    });
  });
}

}  // namespace tessera::cli
