#pragma once
// Per-format readers and writers behind io/fe.hpp.
#include <algorithm>
#include <climits>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "deck_text.hpp"
#include "tessera/fe/model/model.hpp"
#include "tessera/io/fe/fe_io.hpp"

namespace tessera::io::fe_detail {

std::string nastran_include(std::string_view line, std::string_view next, bool& uses_next);
std::string lsdyna_include(std::string_view line, std::string_view next, bool& uses_next);
std::string abaqus_include(std::string_view line, std::string_view next, bool& uses_next);

/// What a reader is asked to repair and what it reports back (see FeReadParams).
struct ReadContext {
  FeReadParams params;
  std::vector<std::string> warnings;
  std::vector<std::int32_t> renumber_nodes;   // node indices whose id repeats an earlier one
  std::vector<std::int32_t> renumber_shells;  // shell indices whose id repeats an earlier one
  std::size_t dropped_elements = 0;           // non-shell element cards with a repeated id (lost in a rebuild)
  bool nonfinite = false;                     // some node position is NaN/inf (drop_nonfinite)
  bool needs_rebuild() const { return !renumber_nodes.empty() || !renumber_shells.empty() || dropped_elements || nonfinite; }
};

/// Entities with their file ids and where they were defined, for the duplicate check.
struct IdPlace {
  std::int64_t id;
  std::uint64_t offset;   // byte offset of the card / line
  std::int32_t entity;    // shell index, node index, or -1 (an element tessera keeps verbatim)
};
/// Pairs (first, repeat) of indices into `places` for every id that occurs again, repeats in
/// file order.
std::vector<std::pair<std::size_t, std::size_t>> find_duplicate_ids(const std::vector<IdPlace>& places);
/// Reports each duplicate: an error naming both places, or (renumber_duplicates) a renumbering
/// recorded in `ctx`. `what` is e.g. "node id" or "element id"; `label(i)` names the entity ("GRID 7").
template <class Label>
void handle_duplicates(const DeckText& deck, ReadContext& ctx, const std::vector<IdPlace>& places, bool nodes, const char* what,
                       Label label) {
  for (auto [first, repeat] : find_duplicate_ids(places)) {
    if (!ctx.params.renumber_duplicates)
      deck.fail(places[repeat].offset, label(places[repeat]) + ": duplicate " + what + ", first defined at " +
                                           deck.locate(places[first].offset).str() + " (--renumber-duplicates gives it a new id)");
    const std::int32_t e = places[repeat].entity;
    if (e < 0) ++ctx.dropped_elements;
    else (nodes ? ctx.renumber_nodes : ctx.renumber_shells).push_back(e);
  }
}

/// The duplicate check of the readers that keep shell cards raw until the deck is read (Abaqus,
/// LS-DYNA): node ids (defined at `node_offsets`) and shell ids, each repeat named as
/// "*NODE <id>" / "<shell_card> <id>".
template <class RawShell>
void handle_duplicate_nodes_and_shells(const DeckText& deck, ReadContext& ctx, const fe::FeModel& model,
                                       const std::vector<std::uint64_t>& node_offsets, const std::vector<RawShell>& shells,
                                       const char* node_what, const char* shell_what, const char* shell_card) {
  std::vector<IdPlace> places(model.node_count());
  for (std::size_t i = 0; i < places.size(); ++i) places[i] = {model.node_id(i), node_offsets[i], std::int32_t(i)};
  handle_duplicates(deck, ctx, places, true, node_what, [](const IdPlace& p) { return "*NODE " + std::to_string(p.id); });
  places.resize(shells.size());
  for (std::size_t i = 0; i < shells.size(); ++i) places[i] = {shells[i].id, shells[i].offset, std::int32_t(i)};
  handle_duplicates(deck, ctx, places, false, shell_what,
                    [&](const IdPlace& p) { return std::string(shell_card) + " " + std::to_string(p.id); });
}

/// Node file id -> node index (-1: not defined), the first definition where an id repeats; for
/// the readers that resolve shell cards once every node is read (Abaqus, LS-DYNA).
class NodeIndexById {
 public:
  explicit NodeIndexById(const fe::FeModel& model);
  std::int32_t operator()(std::int64_t id) const {
    auto it = std::lower_bound(ids_.begin(), ids_.end(), std::pair<std::int64_t, std::int32_t>{id, INT32_MIN});
    return it != ids_.end() && it->first == id ? it->second : -1;
  }

 private:
  std::vector<std::pair<std::int64_t, std::int32_t>> ids_;  // sorted
};

/// A coordinate field that is a number but not a finite one ("nan", "inf", "1e999"): an error
/// naming the node, or (drop_nonfinite) NaN so the node is dropped later.
double nonfinite_coordinate(const DeckText& deck, ReadContext& ctx, const char* at, const std::string& node, const char* axis,
                            std::string_view field);
/// True when `s` reads as a number outside the finite doubles (nan, inf, 1e999).
bool is_nonfinite_number(std::string_view s);

/// Card names and keywords are printable ASCII; anything else is damage, not an unknown card.
bool printable_ascii(std::string_view s);

fe::FeModel read_nastran(DeckText deck, ReadContext& ctx);
fe::FeModel read_lsdyna(DeckText deck, ReadContext& ctx);
fe::FeModel read_abaqus(DeckText deck, ReadContext& ctx);
/// OBJ / OFF / PLY / STL from bytes in memory; `name` for messages (file:line:col, or file: byte N).
fe::FeModel read_mesh(std::string_view bytes, FeFormat format, const std::string& name, ReadContext& ctx);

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

/// The walk over the source records that every deck writer makes, noting each record's output
/// offset in `record_out` (see write_nastran). A record goes out as read, except a node that moved
/// (`node(record, raw)` writes it) and a shell record: left out when its shell was removed, else
/// `shell(s, record, raw)` writes it (s: the shell's current index). The model's new entities go
/// in once, by `emit_new()`: at byte `insert_at` of the text when a verbatim record holds it
/// (npos: nowhere); else `after(i)`, called after record i until it returns true, writes them
/// (or some of them) there and returns true when none are left; else at the end.
template <class Node, class Shell, class EmitNew, class After>
void write_records(const fe::FeModel& m, const WritePlan& plan, std::size_t insert_at, std::string& out,
                   std::vector<std::uint64_t>* record_out, Node&& node, Shell&& shell, EmitNew&& emit_new, After&& after) {
  const fe::DeckSource& src = *m.source();
  const std::string& t = src.text;
  bool pending = true;
  if (record_out) record_out->assign(src.records.size() + 1, 0);
  for (std::size_t i = 0; i < src.records.size(); ++i) {
    if (record_out) (*record_out)[i] = out.size();
    const auto& r = src.records[i];
    std::string_view raw(t.data() + r.begin, r.length);
    if (r.kind == fe::RecordKind::verbatim) {
      if (pending && insert_at != std::string::npos && r.begin <= insert_at && insert_at < r.begin + r.length) {
        out.append(raw.substr(0, insert_at - r.begin));
        emit_new();
        pending = false;
        out.append(raw.substr(insert_at - r.begin));
      } else {
        out.append(raw);
      }
    } else if (r.kind == fe::RecordKind::node) {
      if (!m.node_modified(r.entity)) out.append(raw);
      else node(r, raw);
    } else {
      const std::int32_t s = std::size_t(r.entity) < plan.shell_now.size() ? plan.shell_now[r.entity] : -1;
      if (s >= 0) shell(s, r, raw);
    }
    if (pending && after(i)) pending = false;
  }
  if (pending) emit_new();
  if (record_out) record_out->back() = out.size();
}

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
