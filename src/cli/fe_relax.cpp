// tessera fe relax DECK -o OUT [--part PID] [--nodes FILE] [--json]: spring-mass relaxation
// (thesis §2.3.2); tessera fe relax-local DECK --node ID -o OUT [--json]: hierarchical relaxation
// from one node. Both write the deck back in its own format with only the moved GRIDs regenerated.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "commands.hpp"
#include "fe_repair_io.hpp"
#include "param_options.hpp"
#include "tessera/core/status.hpp"
#include "tessera/fe/relax/relax.hpp"
#include "tessera/fe/relax/relax_local.hpp"
#include "tessera/io/input_file.hpp"

namespace tessera::cli {

namespace {

struct RelaxArgs {
  DeckOptions deck;
  fe::RelaxParams params;
  fe::RelaxLocalParams local;
  std::int64_t part_id = 0, node_id = 0;
  std::string nodes_file;
};

// Node ids separated by white space or commas; '#' starts a comment. Unknown ids are errors.
std::vector<std::int32_t> read_node_ids(const fe::FeModel& model, const std::string& path) {
  const std::string text = io::read_input_file(path);
  std::vector<std::int32_t> out;
  std::istringstream lines(text);
  std::string line;
  for (int line_no = 1; std::getline(lines, line); ++line_no) {
    if (auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    for (char& c : line)
      if (c == ',') c = ' ';
    std::istringstream words(line);
    std::string w;
    while (words >> w) {
      std::size_t used = 0;
      long long id = 0;
      try {
        id = std::stoll(w, &used);
      } catch (...) {
        used = 0;
      }
      const SourceLocation where{path, line_no, int(line.find(w)) + 1};
      if (used != w.size()) throw ParseError(where, "expected a node id, got \"" + io::shorten_for_message(w) + "\"");
      const std::int32_t v = model.find_node(id);
      if (v < 0) throw ParseError(where, "node " + std::to_string(id) + " is not in the deck");
      out.push_back(v);
    }
  }
  if (out.empty()) throw Error(StatusCode::invalid_input, path + ": no node ids");
  return out;
}

void report(const RelaxArgs& args, const fe::RelaxResult& r, double seconds, const char* what, const std::string& extra) {
  if (args.deck.json) {
    RepairFigures fig{seconds, r.nodes_moved_count, r.max_displacement, r.max_surface_distance};
    nlohmann::json j = repair_json(fig, r.quality_before, r.quality_after);
    j["file"] = args.deck.input;
    j["output"] = args.deck.output;
    j["steps_accepted"] = r.steps_accepted_count;
    j["steps_rejected"] = r.steps_rejected_count;
    j["simulated_time"] = r.simulated_time;
    j["converged"] = r.converged;
    j["nodes_pulled_back"] = r.reverted_node_count;
    j["max_line_distance"] = r.max_line_distance;
    j["max_element_deviation"] = r.max_element_deviation;
    j["mean_edge_length"] = r.mean_edge_length;
    j["movable_nodes"] = r.input.movable_node_count;
    j["warnings"] = r.input.warnings;
    std::cout << j.dump(2) << "\n";
    return;
  }
  for (const auto& w : r.input.warnings) std::fprintf(stderr, "tessera: warning: %s\n", w.c_str());
  std::printf("%s: %s %s in %.3f s\n", args.deck.input.c_str(), what, extra.c_str(), seconds);
  std::printf("  nodes moved %d of %d movable, max displacement %.6g, max distance to the original surface %.3g\n",
              r.nodes_moved_count, r.input.movable_node_count, r.max_displacement, r.max_surface_distance);
  std::printf("  element interiors at most %.3g from it (mean edge %.4g), %d nodes pulled back by the guard\n",
              r.max_element_deviation, r.mean_edge_length, r.reverted_node_count);
  std::printf("  elements violating a hard limit: %d -> %d\n", r.quality_before.hard_failing_element_count,
              r.quality_after.hard_failing_element_count);
  for (fe::Metric m : fe::all_metrics) {
    const int b = r.quality_before.criteria[int(m)].hard_failing_count, a = r.quality_after.criteria[int(m)].hard_failing_count;
    if (a || b) std::printf("    %-16s %6d -> %d\n", fe::metric_name(m), b, a);
  }
  std::printf("  wrote %s\n", args.deck.output.c_str());
}

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

void register_fe_relax(CLI::App& fe, CommandContext& ctx) {
  auto args = std::make_shared<RelaxArgs>();
  auto* cmd = fe.add_subcommand("relax", "Spring-mass relaxation keeping surface, feature lines and corners (thesis 2.3.2)");
  add_deck_options(*cmd, args->deck, true);
  cmd->add_option("--part", args->part_id, "Relax only this part (PID); its border slides along itself");
  cmd->add_option("--nodes", args->nodes_file, "Only these nodes move: a file of node ids (white space or commas)");
  add_field_options(*cmd, fe::relax_fields, args->params);
  cmd->callback([args, &ctx] {
    run_reporting_errors(args->deck, ctx.exit_code, [&] {
      const auto t0 = std::chrono::steady_clock::now();
      io::FeReadResult read = read_deck(args->deck);
      fe::FeModel& model = read.model;
      fe::RelaxParams p = args->params;
      std::vector<std::int32_t> shells, nodes;
      if (args->part_id) {
        shells = shells_of_parts(model, std::span(&args->part_id, 1), args->deck);
        p.only_shells = shells;
      }
      if (!args->nodes_file.empty()) {
        nodes = read_node_ids(model, args->nodes_file);
        p.only_nodes = nodes;
      }
      const fe::RelaxResult r = fe::relax(model, p);
      throw_if_failed(r.status);
      model.apply_node_moves(r.nodes, r.positions);
      write_deck(model, args->deck);
      char extra[96];
      std::snprintf(extra, sizeof extra, "(%d steps, %d rejected, t = %.3g s%s)", r.steps_accepted_count, r.steps_rejected_count,
                    r.simulated_time, r.converged ? ", converged" : "");
      report(*args, r, since(t0), "relaxed", extra);
    });
  });

  auto* local = fe.add_subcommand("relax-local", "Hierarchical relaxation from one node, ring by ring (thesis 2.3.2)");
  add_deck_options(*local, args->deck, true);
  local->add_option("--node", args->node_id, "Node id to start from")->required();
  add_field_options(*local, fe::relax_local_fields, args->local);
  local->callback([args, &ctx] {
    run_reporting_errors(args->deck, ctx.exit_code, [&] {
      const auto t0 = std::chrono::steady_clock::now();
      io::FeReadResult read = read_deck(args->deck);
      fe::FeModel& model = read.model;
      fe::RelaxLocalParams p = args->local;
      p.start_node = model.find_node(args->node_id);
      if (p.start_node < 0) throw Error(StatusCode::invalid_input, "node " + std::to_string(args->node_id) + " is not in the deck");
      const fe::RelaxLocalResult r = fe::relax_local(model, p);
      throw_if_failed(r.status);
      model.apply_node_moves(r.nodes, r.positions);
      write_deck(model, args->deck);
      char extra[96];
      std::snprintf(extra, sizeof extra, "(%d rings, %d sweeps, %d placements)", r.ring_count, r.iteration_count, r.node_update_count);
      report(*args, r, since(t0), "relaxed locally", extra);
    });
  });
}

}  // namespace tessera::cli
