#include "fe_repair_io.hpp"

#include <iostream>

#include "tessera/io/fe/quality_json.hpp"
#include "tessera/core/status.hpp"
#include "tessera/io/atomic_file.hpp"
#include "tessera/io/input_file.hpp"

namespace tessera::cli {

void add_deck_options(CLI::App& cmd, DeckOptions& opts, bool with_output) {
  cmd.add_option("deck", opts.input, "FE deck or mesh (Nastran, LS-DYNA, Abaqus, OBJ, OFF, PLY, STL)")->required();
  auto* out = cmd.add_option("-o,--output", opts.output, "write the result here, in the format its extension names");
  if (with_output) out->required();
  cmd.add_flag("--json", opts.json, "print the report as one JSON object");
  cmd.add_flag("--renumber-duplicates", opts.renumber, "give repeated node/element ids new ids instead of failing");
  cmd.add_flag("--drop-nonfinite", opts.drop_nonfinite,
               "drop nodes with NaN/inf coordinates and the shells using them instead of failing");
}

io::FeReadResult read_deck(const DeckOptions& opts) {
  io::FeReadResult read =
      io::read_fe_file(opts.input, {.renumber_duplicates = opts.renumber, .drop_nonfinite = opts.drop_nonfinite});
  for (const auto& w : read.warnings) std::cerr << "tessera: warning: " << w << "\n";
  return read;
}

void write_deck(const fe::FeModel& model, const DeckOptions& opts) {
  io::refuse_overwriting_input(opts.output, io::fe_input_files(model, opts.input));
  io::FeFormat format = io::fe_format_from_extension(opts.output);
  if (format == io::FeFormat::unknown) format = io::detect_fe_format(opts.input);
  const io::FeWriteResult written = io::write_fe_model(model, opts.output, format);
  for (const auto& p : written.inlined)
    std::cerr << "tessera: warning: " << p.string() << " is included by absolute path and was not overwritten; its text is inlined\n";
}

std::vector<std::int32_t> shells_of_parts(const fe::FeModel& model, std::span<const std::int64_t> pids, const DeckOptions& opts) {
  std::vector<std::int32_t> shells;
  for (const std::int64_t pid : pids) {
    const std::int32_t p = model.find_part(pid);
    if (p < 0) throw Error(StatusCode::invalid_input, opts.input + ": no part with PID " + std::to_string(pid));
    const auto s = model.part_shells(p);
    shells.insert(shells.end(), s.begin(), s.end());
  }
  if (!pids.empty() && shells.empty()) throw Error(StatusCode::invalid_input, opts.input + ": the parts given have no shells");
  return shells;
}

nlohmann::json failing_counts_json(const fe::QualityReport& report) {
  nlohmann::json j = nlohmann::json::object();
  for (int m = 0; m < fe::metric_count; ++m) j[fe::metric_name(fe::Metric(m))] = report.criteria[m].hard_failing_count;
  return j;
}

// Parts with a failing element before or after, each with its counts both ways.
nlohmann::json per_part_json(const fe::QualityReport& before, const fe::QualityReport& after) {
  nlohmann::json parts = nlohmann::json::array();
  for (std::size_t p = 0; p < before.parts.size() && p < after.parts.size(); ++p) {
    const fe::PartQuality &b = before.parts[p], &a = after.parts[p];
    if (b.hard_failing_element_count == 0 && a.hard_failing_element_count == 0) continue;
    nlohmann::json fb = nlohmann::json::object(), fa = nlohmann::json::object();
    for (int m = 0; m < fe::metric_count; ++m) {
      fb[fe::metric_name(fe::Metric(m))] = b.criteria[m].hard_failing_count;
      fa[fe::metric_name(fe::Metric(m))] = a.criteria[m].hard_failing_count;
    }
    parts.push_back({{"id", b.part_id}, {"name", b.name}, {"shells", b.shell_count},
                     {"hard_failing_elements_before", b.hard_failing_element_count},
                     {"hard_failing_elements_after", a.hard_failing_element_count},
                     {"failing_before", fb}, {"failing_after", fa}});
  }
  return parts;
}

nlohmann::json repair_json(const RepairFigures& f, const fe::QualityReport& before, const fe::QualityReport& after) {
  return {{"seconds", f.seconds},
          {"nodes_moved", f.nodes_moved},
          {"max_displacement", f.max_displacement},
          {"max_surface_distance", f.max_surface_distance},
          {"failing_before", failing_counts_json(before)},
          {"failing_after", failing_counts_json(after)},
          {"hard_failing_elements_before", before.hard_failing_element_count},
          {"hard_failing_elements_after", after.hard_failing_element_count},
          {"per_part", per_part_json(before, after)}};
}

void run_reporting_errors(const DeckOptions& opts, int& exit_code, const std::function<void()>& body) {
  try {
    body();
  } catch (...) {
    std::cerr << "tessera: error: " << io::user_message(std::current_exception(), opts.input) << "\n";
    exit_code = 1;
  }
}

}  // namespace tessera::cli
