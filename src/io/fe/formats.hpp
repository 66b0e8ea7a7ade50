#pragma once
// Per-format readers and writers behind io/fe.hpp.
#include <filesystem>
#include <string>

#include "deck_text.hpp"
#include "tessera/fe/model/model.hpp"
#include "tessera/io/fe/fe_io.hpp"

namespace tessera::io::fe_detail {

std::string nastran_include(std::string_view line, std::string_view next, bool& uses_next);
std::string lsdyna_include(std::string_view line, std::string_view next, bool& uses_next);
std::string abaqus_include(std::string_view line, std::string_view next, bool& uses_next);

fe::FeModel read_nastran(DeckText deck);
fe::FeModel read_lsdyna(DeckText deck);
fe::FeModel read_abaqus(DeckText deck);
fe::FeModel read_openmesh(const std::filesystem::path& path, FeFormat format);

/// Deck writers. `record_out`, when given, receives for each source record the output offset where
/// it was written (size records + 1), which is how split_deck_files finds each file's text.
std::string write_nastran(const fe::FeModel& model, std::vector<std::uint64_t>* record_out = nullptr);
std::string write_lsdyna(const fe::FeModel& model, std::vector<std::uint64_t>* record_out = nullptr);
std::string write_abaqus(const fe::FeModel& model, std::vector<std::uint64_t>* record_out = nullptr);
void write_openmesh(const fe::FeModel& model, const std::filesystem::path& path, FeFormat format);

/// Position of node n in its CP system (what a GRID's X1..X3 hold).
glm::dvec3 local_position(const fe::FeModel& model, std::size_t n);
/// Records of the model's source grouped for writers: which current shell each read-time shell
/// index became (-1 if removed), and the index of the last node / shell record.
/// New entities go into the main file, never into an INCLUDEd one (those are often shared
/// between decks), so the last node / shell records are those of the main file.
struct WritePlan {
  std::vector<std::int32_t> shell_now;  // read-time shell index -> current index or -1
  std::int64_t last_node_record = -1, last_shell_record = -1;
  std::vector<std::pair<std::uint64_t, std::uint64_t>> included;  // top-level include spans
  bool in_main(std::uint64_t offset) const {
    for (const auto& [b, e] : included)
      if (offset >= b && offset < e) return false;
    return true;
  }
};
WritePlan make_write_plan(const fe::FeModel& model);

/// One file of a written deck: the main file (span -1) or an included one.
struct DeckFile {
  std::int32_t span = -1;
  std::string text;
};
/// Cuts a writer's output back into the main file and its included files: each included file's
/// text goes to its own DeckFile and its include statement back into the parent. Spans with
/// `inlined[k]` stay spliced into their parent (statement dropped), as format_fe_model does.
std::vector<DeckFile> split_deck_files(const fe::DeckSource& src, const std::string& out, const std::vector<std::uint64_t>& record_out,
                                       const std::vector<bool>& inlined);
/// Writes a deck read with includes as the same files (included ones relative to `path`).
FeWriteResult write_deck_files(const fe::FeModel& model, const std::filesystem::path& path,
                               std::string (*writer)(const fe::FeModel&, std::vector<std::uint64_t>*));

}  // namespace tessera::io::fe_detail
