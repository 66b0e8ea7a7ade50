// tessera fe holes DECK [--json] [--cell-size L] [--max-perimeter L] ...: the boundary loops of the
// model and how each was classified (thesis §2.4.2), one line each or one JSON object.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "fe_repair_io.hpp"
#include "param_options.hpp"
#include "tessera/core/status.hpp"
#include "tessera/fe/holes/holes.hpp"
#include "tessera/fe/holes/weld.hpp"

namespace tessera::cli {

namespace {

struct HolesArgs {
  DeckOptions deck;
  fe::HoleParams params;
  std::vector<double> region;  // 6 numbers
  double weld = 0;             // > 0: weld coincident nodes within this first
  std::vector<std::int64_t> seed;  // two node ids: report only the loop through that edge
};

nlohmann::json loop_json(const fe::FeModel& m, const fe::BoundaryLoop& l) {
  nlohmann::json parts = nlohmann::json::array();
  for (std::int32_t p : l.parts) parts.push_back(m.part(std::size_t(p)).id);
  return {{"class", fe::to_string(l.kind)}, {"reason", l.reason},   {"nodes", l.nodes.size()},
          {"first_node", m.node_id(std::size_t(l.nodes.front()))}, {"parts", parts},
          {"perimeter", l.perimeter},       {"diameter", l.diameter}, {"area", l.area},
          {"flatness", l.flatness},         {"flat", l.flat},         {"outward", l.outward}, {"extent", l.extent},
          {"closed", l.closed},             {"centroid", {l.centroid.x, l.centroid.y, l.centroid.z}}};
}

}  // namespace

void register_fe_holes(CLI::App& fe, CommandContext& ctx) {
  auto args = std::make_shared<HolesArgs>();
  auto* cmd = fe.add_subcommand("holes", "Boundary loops of the model, each classified as a hole or an outer boundary (thesis §2.4.2)");
  add_deck_options(*cmd, args->deck, false);
  add_field_options(*cmd, fe::hole_fields, args->params);
  cmd->add_option("--region", args->region, "region of interest box: min x y z max x y z (holes outside it are ignored)")->expected(6);
  cmd->add_option("--seed-edge", args->seed, "Only the loop through this boundary edge: two node ids")->expected(2)->delimiter(',');
  cmd->add_option("--weld", args->weld, "Weld nodes closer than this (model units) before detecting (the deck is not written)")
      ->check(CLI::NonNegativeNumber);
  cmd->callback([args, &ctx] {
    run_reporting_errors(args->deck, ctx.exit_code, [&] {
      io::FeReadResult read = read_deck(args->deck);
      fe::FeModel& model = read.model;
      const fe::WeldResult welds = args->weld > 0 ? fe::weld_nodes(model, {.tolerance = args->weld}) : fe::WeldResult{};
      fe::HoleParams params = args->params;
      if (args->region.size() == 6)
        params.region = std::array<double, 6>{args->region[0], args->region[1], args->region[2], args->region[3], args->region[4], args->region[5]};
      const auto t0 = std::chrono::steady_clock::now();
      fe::HoleResult r = fe::detect_holes(model, params);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      throw_if_failed(r.status);
      if (args->seed.size() == 2) {
        const std::int32_t a = model.find_node(args->seed[0]), b = model.find_node(args->seed[1]);
        for (std::int64_t id : args->seed)
          if (model.find_node(id) < 0) throw Error(StatusCode::invalid_input, "--seed-edge: node " + std::to_string(id) + " is not in the deck");
        const int l = fe::loop_through_edge(r, a, b);
        if (l < 0)
          throw Error(StatusCode::invalid_input, "--seed-edge: " + std::to_string(args->seed[0]) + "-" + std::to_string(args->seed[1]) +
                                                     " is not a boundary edge (no loop runs along it)");
        fe::BoundaryLoop only = r.loops[std::size_t(l)];
        r.loops = {only};
      }
      if (args->deck.json) {
        nlohmann::json loops = nlohmann::json::array();
        for (const auto& l : r.loops) loops.push_back(loop_json(model, l));
        std::cout << nlohmann::json{{"file", args->deck.input}, {"loops", loops}, {"loop_count", r.loops.size()}, {"welded_nodes", welds.merged.size()},
                                    {"holes", r.hole_count}, {"outer_boundaries", r.outer_boundary_count}, {"open_chains", r.open_chain_count},
                                    {"ignored", r.ignored_count}, {"seconds", seconds}}
                         .dump(2)
                  << "\n";
        return;
      }
      std::printf("%s: %zu boundary loops: %d holes, %d outer boundaries, %d open chains, %d ignored (%.3f s)\n", args->deck.input.c_str(),
                  r.loops.size(), r.hole_count, r.outer_boundary_count, r.open_chain_count, r.ignored_count, seconds);
      for (std::size_t i = 0; i < r.loops.size(); ++i) {
        const auto& l = r.loops[i];
        std::printf("  %3zu %-14s %5zu nodes  perimeter %-10.4g diameter %-10.4g flat %-3s  from node %lld: %s\n", i + 1, fe::to_string(l.kind),
                    l.nodes.size(), l.perimeter, l.diameter, l.flat ? "yes" : "no", static_cast<long long>(model.node_id(std::size_t(l.nodes.front()))),
                    l.reason.c_str());
      }
    });
  });
}

}  // namespace tessera::cli
