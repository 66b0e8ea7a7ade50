#pragma once
// Per-format readers and writers behind io/fe.hpp.
#include <filesystem>
#include <string>

#include "deck_text.hpp"
#include "tessera/fe/model.hpp"
#include "tessera/io/fe.hpp"

namespace tessera::io::fe_detail {

std::string nastran_include(std::string_view line, std::string_view next, bool& uses_next);
std::string lsdyna_include(std::string_view line, std::string_view next, bool& uses_next);
std::string abaqus_include(std::string_view line, std::string_view next, bool& uses_next);

fe::FeModel read_nastran(DeckText deck);
fe::FeModel read_lsdyna(DeckText deck);
fe::FeModel read_abaqus(DeckText deck);
fe::FeModel read_openmesh(const std::filesystem::path& path, FeFormat format);

std::string write_nastran(const fe::FeModel& model);
std::string write_lsdyna(const fe::FeModel& model);
std::string write_abaqus(const fe::FeModel& model);
void write_openmesh(const fe::FeModel& model, const std::filesystem::path& path, FeFormat format);

/// Position of node n in its CP system (what a GRID's X1..X3 hold).
glm::dvec3 local_position(const fe::FeModel& model, std::size_t n);
/// Records of the model's source grouped for writers: which current shell each read-time shell
/// index became (-1 if removed), and the index of the last node / shell record.
struct WritePlan {
  std::vector<std::int32_t> shell_now;  // read-time shell index -> current index or -1
  std::int64_t last_node_record = -1, last_shell_record = -1;
};
WritePlan make_write_plan(const fe::FeModel& model);

}  // namespace tessera::io::fe_detail
