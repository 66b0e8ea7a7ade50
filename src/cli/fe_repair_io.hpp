#pragma once
// What the FE repair subcommands (fe unwarp, relax, relax-local, deviation) share: the deck
// options of `fe check`, reading with its repairs and warnings, writing the deck back in its own
// format (atomically, never over an input file), and the common JSON report fields.
#include <CLI/CLI.hpp>
#include <functional>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "tessera/fe/model/model.hpp"
#include "tessera/fe/quality/quality_report.hpp"
#include "tessera/io/fe/fe_io.hpp"

namespace tessera::cli {

struct DeckOptions {
  std::string input, output;
  bool json = false, renumber = false, drop_nonfinite = false;
};

/// DECK positional, -o/--output (required when `with_output`), --json, --renumber-duplicates,
/// --drop-nonfinite.
void add_deck_options(CLI::App& cmd, DeckOptions& opts, bool with_output);
/// Reads opts.input, printing reader warnings on stderr. Throws what read_fe_file throws.
io::FeReadResult read_deck(const DeckOptions& opts);
/// Writes `model` to opts.output in its format (by extension, else the input's); refuses to write
/// over a file the model was read from. Throws Error.
void write_deck(const fe::FeModel& model, const DeckOptions& opts);

/// The shells of the parts with these PIDs (--part); Error naming the deck for an unknown PID or
/// parts without shells.
std::vector<std::int32_t> shells_of_parts(const fe::FeModel& model, std::span<const std::int64_t> pids, const DeckOptions& opts);

/// criterion name (as `fe check` names it) -> elements beyond the hard limit.
nlohmann::json failing_counts_json(const fe::QualityReport& report);

/// The fields every repair report has: seconds, nodes_moved, max_displacement,
/// max_surface_distance, failing_before, failing_after (criterion -> count), and per_part (the
/// parts failing before or after, with their counts).
struct RepairFigures {
  double seconds = 0;
  long long nodes_moved = 0;
  double max_displacement = 0;      // model units
  double max_surface_distance = 0;  // model units, to the surface before the tool ran
};
nlohmann::json repair_json(const RepairFigures& figures, const fe::QualityReport& before, const fe::QualityReport& after);

/// Runs `body`, turning any exception into "tessera: error: ..." naming opts.input and exit 1.
void run_reporting_errors(const DeckOptions& opts, int& exit_code, const std::function<void()>& body);

}  // namespace tessera::cli
