// tessera fe deviation DECK --reference REF [--json] [--samples N ...]: how far DECK lies from the
// surface of REF (thesis Fig. 2.18): node distances, Hausdorff in both directions. Flags beside
// --reference come from fe::deviation_fields (docs/parameters.md).
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "fe_repair_io.hpp"
#include "param_options.hpp"
#include "tessera/fe/deviation/deviation.hpp"

namespace tessera::cli {

namespace {

struct DeviationArgs {
  DeckOptions deck;
  std::string reference;
  fe::DeviationParams params;
};

nlohmann::json report_json(const fe::DeviationResult& r, double seconds) {
  return {{"seconds", seconds},
          {"node_count", r.node_count},
          {"max", r.max},
          {"mean", r.mean},
          {"rms", r.rms},
          {"hausdorff_forward", r.hausdorff_forward},
          {"hausdorff_backward", r.hausdorff_backward},
          {"hausdorff", r.hausdorff},
          {"forward_point_count", r.forward.point_count},
          {"backward_point_count", r.backward.point_count},
          {"lower", r.lower},
          {"upper", r.upper}};
}

void print_text(const DeviationArgs& a, const fe::DeviationResult& r, double seconds) {
  std::printf("%s\n  against %s (%.3f s)\n", a.deck.input.c_str(), a.reference.c_str(), seconds);
  std::printf("  %-28s %14s\n", "nodes measured", std::to_string(r.node_count).c_str());
  std::printf("  %-28s %14.6g\n  %-28s %14.6g\n  %-28s %14.6g\n", "max node distance", r.max, "mean", r.mean, "rms", r.rms);
  std::printf("  %-28s %14.6g  (%zu points)\n", "hausdorff deck -> reference", r.hausdorff_forward, r.forward.point_count);
  std::printf("  %-28s %14.6g  (%zu points)\n", "hausdorff reference -> deck", r.hausdorff_backward, r.backward.point_count);
  std::printf("  %-28s %14.6g\n", "hausdorff (symmetric)", r.hausdorff);
}

}  // namespace

void register_fe_deviation(CLI::App& fe, CommandContext& ctx) {
  auto a = std::make_shared<DeviationArgs>();
  auto* cmd = fe.add_subcommand("deviation", "Distance of a deck to a reference surface: max, mean, RMS, Hausdorff both ways");
  add_deck_options(*cmd, a->deck, false);
  cmd->add_option("--reference,--ref", a->reference, "The reference deck or mesh (any format `fe check` reads)")->required();
  add_field_options(*cmd, fe::deviation_fields, a->params);
  cmd->callback([a, &ctx] {
    run_reporting_errors(a->deck, ctx.exit_code, [&] {
      const fe::FeModel current = read_deck(a->deck).model;
      DeckOptions ref_opts = a->deck;
      ref_opts.input = a->reference;
      fe::FeModel reference;
      run_reporting_errors(ref_opts, ctx.exit_code, [&] { reference = read_deck(ref_opts).model; });
      if (ctx.exit_code) return;
      const auto t0 = std::chrono::steady_clock::now();
      const fe::DeviationResult r = fe::deviation(current, reference, a->params);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      throw_if_failed(r.status);
      if (a->deck.json) std::cout << report_json(r, seconds).dump() << "\n";
      else print_text(*a, r, seconds);
    });
  });
}

}  // namespace tessera::cli
