// Nastran bulk data reader: small, large (GRID*) and free (comma) field cards with continuations,
// INCLUDE, GRDSET defaults, CORD1x/CORD2x chains, GRID CP resolution, shells and their properties.
// One pass over the text with string_views; fields are never copied.
#include <algorithm>
#include <cctype>
#ifdef __linux__
#include <sys/mman.h>
#endif
#include <unordered_map>

#include "formats.hpp"
#include "nastran_fields.hpp"
#include "tessera/io/input_file.hpp"

namespace tessera::io::fe_detail {

std::string nastran_include(std::string_view line, std::string_view next, bool& uses_next) {
  uses_next = false;
  if (!iequals_prefix(line, "INCLUDE")) return {};
  std::string_view rest = trim(line.substr(7));
  if (rest.empty() || (rest.front() != '\'' && rest.front() != '"')) return std::string(rest);
  const char q = rest.front();
  rest.remove_prefix(1);
  auto close = rest.find(q);
  if (close != std::string_view::npos) return std::string(rest.substr(0, close));
  // Name continued on the next line.
  auto close2 = next.find(q);
  if (close2 == std::string_view::npos) return std::string(rest);
  uses_next = true;
  return std::string(rest) + std::string(trim(next.substr(0, close2)));
}

namespace {

struct RawCoord {
  std::int64_t id = 0, rid = 0;
  char type = 'R';
  bool cord1 = false;
  glm::dvec3 a{0}, b{0}, c{0};      // CORD2: points in rid
  std::int64_t g[3] = {0, 0, 0};    // CORD1: grid ids
  std::uint64_t offset = 0;
  bool done = false;
};

struct RawShell {
  std::int64_t id, pid;
  std::int64_t g[4];
  std::uint32_t record;
  std::uint16_t type;
  std::uint16_t has_mid;  // midside ids in the side table, at index mid
  std::uint32_t mid;
};

std::string comment_part_name(std::string_view c) {
  auto after = [&](std::string_view key) -> std::string_view {
    auto p = c.find(key);
    return p == std::string_view::npos ? std::string_view() : trim(c.substr(p + key.size()));
  };
  if (auto s = after("Pset: \""); !s.empty()) return std::string(s.substr(0, s.find('"')));
  if (auto s = after("HMNAME PROP"); !s.empty()) {
    auto q = s.find('"');
    if (q != std::string_view::npos) { s = s.substr(q + 1); return std::string(s.substr(0, s.find('"'))); }
  }
  if (c.find("Femap Property") != std::string_view::npos || c.find("Properties for region") != std::string_view::npos)
    if (auto p = c.find(" : "); p != std::string_view::npos) return std::string(trim(c.substr(p + 3)));
  if (c.find("property:") != std::string_view::npos)
    if (auto s = after("name:"); !s.empty()) return std::string(s);
  if (auto s = after("tessera part:"); !s.empty()) return std::string(s);
  return {};
}

/// "CQUAD4 17" for the card starting at `offset`: its name and first field, for messages.
std::string card_label(std::string_view text, std::uint64_t offset) {
  std::string_view l = text.substr(offset, 200);
  l = l.substr(0, l.find('\n'));
  std::size_t ne = 0;
  while (ne < l.size() && ne < 8 && l[ne] != ',' && l[ne] != ' ' && l[ne] != '\t' && l[ne] != '*') ++ne;
  std::string name = shorten_for_message(l.substr(0, ne));
  for (char& c : name) c = char(std::toupper(static_cast<unsigned char>(c)));
  std::string_view rest = l.substr(std::min(l.size(), ne));
  while (!rest.empty() && (rest[0] == '*' || rest[0] == ',')) rest.remove_prefix(1);
  const bool free = l.find(',') != std::string_view::npos;
  std::string_view f1 = free ? rest.substr(0, rest.find(',')) : l.substr(std::min<std::size_t>(8, l.size()), l.size() > 8 && l.find('*') < 8 ? 16 : 8);
  return name + " " + shorten_for_message(trim(f1));
}

bool is_element_card(std::string_view n) {
  if (n.size() >= 2 && n[0] == 'C' && !n.starts_with("CORD") && n != "CEND") return true;
  return n.starts_with("RBE") || n.starts_with("RBAR") || n.starts_with("RROD") || n.starts_with("RSPLINE") ||
         n.starts_with("CONM") || n.starts_with("PLOTEL");
}

}  // namespace

fe::FeModel read_nastran(DeckText deck, ReadContext& ctx) {
  auto src = std::make_shared<fe::DeckSource>();
  src->format = fe::DeckFormat::nastran;
  src->text = std::move(deck.text);
  deck.text.clear();
  const std::string& text = src->text;
  deck.text_ref = &src->text;  // messages count lines in the moved text

  fe::FeModel model;
  // Reserve from the line count: regrowing million-entry arrays costs more than the parse.
  const std::size_t lines = std::size_t(std::count(text.begin(), text.end(), '\n')) + 1;
  model.reserve(lines / 2 + 16, lines / 2 + 16);
  std::vector<RawShell> shells;
  shells.reserve(lines / 2 + 16);
  src->records.reserve(lines + 16);
#ifdef __linux__
  for (auto [ptr, bytes] : {std::pair<void*, std::size_t>{src->records.data(), src->records.capacity() * sizeof(fe::SourceRecord)},
                            std::pair<void*, std::size_t>{shells.data(), shells.capacity() * sizeof(RawShell)}}) {
    const std::uintptr_t a = reinterpret_cast<std::uintptr_t>(ptr), huge = 2u << 20;
    const std::uintptr_t b = (a + huge - 1) & ~(huge - 1), e = (a + bytes) & ~(huge - 1);
    if (e > b) madvise(reinterpret_cast<void*>(b), e - b, MADV_HUGEPAGE);
  }
#endif
  std::vector<RawCoord> coords;
  std::vector<std::pair<std::int32_t, std::uint64_t>> cp_nodes;  // node index, GRID offset
  std::vector<std::uint64_t> grid_offsets;                       // for duplicate-id messages
  std::vector<std::string> shell_types;
  std::vector<std::array<std::int64_t, 4>> midsides;
  std::unordered_map<std::int64_t, std::int32_t> part_of_pid;
  std::int64_t grdset_cp = 0, grdset_cd = 0;
  std::string pending_name;
  int large_grids = 0, small_grids = 0;

  auto& records = src->records;
  auto add_record = [&](std::uint64_t b, std::uint64_t e, fe::RecordKind k, std::int32_t entity) {
    if (e <= b) return;
    if (k == fe::RecordKind::verbatim && !records.empty() && records.back().kind == k &&
        records.back().begin + records.back().length == b && records.back().length + (e - b) < (1u << 31)) {
      records.back().length += std::uint32_t(e - b);
      return;
    }
    records.push_back({b, std::uint32_t(e - b), k, entity});
  };

  CardScanner scan(text);
  const auto fail = [&](std::string_view at, const std::string& what) { throw ParseError(deck.locate(std::uint64_t(at.data() - text.data())), what); };
  auto field_int = [&](const Card& c, std::size_t i, std::int64_t dflt, const char* what) -> std::int64_t {
    auto f = c.field(i);
    std::int64_t v;
    if (parse_int(f, v)) return v;  // the common case first: one pass, no separate trim
    if (trim(f).empty()) return dflt;
    fail(c.field_at(i), std::string(c.name) + " " + shorten_for_message(trim(c.field(1))) + ": expected an integer for " + what +
                            ", got \"" + shorten_for_message(trim(f)) + "\"");
    return dflt;  // not reached: fail throws
  };
  auto field_real = [&](const Card& c, std::size_t i, double dflt, const char* what) -> double {
    auto f = c.field(i);
    if (trim(f).empty()) return dflt;
    double v;
    if (!parse_real(f, v))
      fail(c.field_at(i), std::string(c.name) + " " + shorten_for_message(trim(c.field(1))) + ": expected a real number for " + what +
                              ", got \"" + shorten_for_message(trim(f)) + "\"");
    return v;
  };
  auto required_id = [&](const Card& c, std::size_t i, const char* what) -> std::int64_t {
    const auto v = field_int(c, i, 0, what);
    if (v <= 0) fail(c.field_at(i), std::string(c.name) + ": expected a positive integer for " + what + ", got \"" + shorten_for_message(trim(c.field(i))) + "\"");
    return v;
  };

  auto coordinate = [&](const Card& c, std::size_t i, std::int64_t id, const char* what) -> double {
    auto f = c.field(i);
    double v;
    if (parse_real(f, v)) return v;
    if (trim(f).empty()) return 0.0;
    if (is_nonfinite_number(f)) return nonfinite_coordinate(deck, ctx, c.field_at(i).data(), "GRID " + std::to_string(id), what, f);
    fail(c.field_at(i), "GRID " + std::to_string(id) + ": expected a real number for " + what + ", got \"" + shorten_for_message(trim(f)) + "\"");
    return 0.0;
  };
  std::vector<IdPlace> element_places;  // every element card, for the duplicate check
  std::uint64_t last_card = 0;
  bool any_card = false;

  Card card;
  while (scan.next(card)) {
    if (card.kind != CardKind::card) {
      if (card.kind == CardKind::comment) {
        auto n = comment_part_name(card.raw);
        if (!n.empty()) pending_name = std::move(n);
      }
      add_record(card.begin, card.end, fe::RecordKind::verbatim, -1);
      continue;
    }
    const std::string_view name = card.name;
    if (!printable_ascii(name) || name.empty())
      fail(card.raw, "expected a card name (letters and digits), got \"" + shorten_for_message(name) + "\"");
    last_card = card.begin;
    any_card = true;
    if (name == "GRID") {
      const auto id = required_id(card, 1, "ID");
      const auto cp = field_int(card, 2, grdset_cp, "CP");
      const glm::dvec3 x{coordinate(card, 3, id, "X1"), coordinate(card, 4, id, "X2"), coordinate(card, 5, id, "X3")};
      const auto cd = field_int(card, 6, grdset_cd, "CD");
      if (cp < 0 || cp > INT32_MAX || cd < -1 || cd > INT32_MAX)
        fail(card.field_at(cp < 0 || cp > INT32_MAX ? 2 : 6), "GRID " + std::to_string(id) + ": expected a coordinate system id between 0 and 2147483647");
      const auto n = model.push_node(id, x, cp, cd);
      if (cp != 0) cp_nodes.push_back({n, card.begin});
      grid_offsets.push_back(card.begin);
      (card.large ? large_grids : small_grids)++;
      add_record(card.begin, card.end, fe::RecordKind::node, n);
    } else if (name == "CQUAD4" || name == "CTRIA3" || name == "CQUADR" || name == "CTRIAR" || name == "CQUAD8" ||
               name == "CTRIA6") {
      RawShell s{};
      s.id = required_id(card, 1, "EID");
      s.pid = field_int(card, 2, s.id, "PID");
      const bool tri = name[1] == 'T';
      const int nc = tri ? 3 : 4;
      for (int k = 0; k < 4; ++k) s.g[k] = 0;
      static const char* gname[] = {"G1", "G2", "G3", "G4", "G5", "G6", "G7", "G8"};
      for (int k = 0; k < nc; ++k) s.g[k] = required_id(card, 3 + k, gname[k]);
      if (name == "CQUAD8" || name == "CTRIA6") {
        std::array<std::int64_t, 4> mid{0, 0, 0, 0};
        for (int k = 0; k < nc; ++k) mid[k] = field_int(card, 3 + nc + k, 0, gname[nc + k]);
        s.has_mid = 1;
        s.mid = std::uint32_t(midsides.size());
        midsides.push_back(mid);
      }
      auto it = std::find(shell_types.begin(), shell_types.end(), name);
      s.type = std::uint16_t(it - shell_types.begin());
      if (it == shell_types.end()) shell_types.emplace_back(name);
      s.record = std::uint32_t(records.size());
      element_places.push_back({s.id, card.begin, std::int32_t(shells.size())});
      add_record(card.begin, card.end, fe::RecordKind::shell, std::int32_t(shells.size()));
      shells.push_back(s);
    } else {
      if (name == "CORD2R" || name == "CORD2C" || name == "CORD2S") {
        RawCoord c;
        c.id = required_id(card, 1, "CID");
        c.rid = field_int(card, 2, 0, "RID");
        c.type = name[5];
        const char* an[] = {"A1", "A2", "A3", "B1", "B2", "B3", "C1", "C2", "C3"};
        double v[9];
        for (int k = 0; k < 9; ++k) v[k] = field_real(card, 3 + k, 0.0, an[k]);
        c.a = {v[0], v[1], v[2]}; c.b = {v[3], v[4], v[5]}; c.c = {v[6], v[7], v[8]};
        c.offset = card.begin;
        coords.push_back(c);
      } else if (name == "CORD1R" || name == "CORD1C" || name == "CORD1S") {
        for (int set = 0; set < 2; ++set) {
          if (set == 1 && trim(card.field(5)).empty()) break;
          RawCoord c;
          c.cord1 = true;
          c.type = name[5];
          c.id = required_id(card, 1 + 4 * set, "CID");
          for (int k = 0; k < 3; ++k) c.g[k] = required_id(card, 2 + 4 * set + k, "G");
          c.offset = card.begin;
          coords.push_back(c);
        }
      } else if (name == "GRDSET") {
        grdset_cp = field_int(card, 2, 0, "CP");
        grdset_cd = field_int(card, 6, 0, "CD");
      } else if (name == "PSHELL" || name == "PCOMP" || name == "PCOMPG") {
        fe::Part p;
        p.id = required_id(card, 1, "PID");
        p.property = std::string(name);
        if (name == "PSHELL") {
          p.material_id = field_int(card, 2, 0, "MID1");
          p.thickness = field_real(card, 3, 0.0, "T");
        }
        p.name = std::move(pending_name);
        if (!part_of_pid.count(p.id)) part_of_pid[p.id] = model.push_part(std::move(p));
      } else if (is_element_card(name)) {
        std::int64_t eid;
        if (parse_int(card.field(1), eid)) {
          model.note_element_id(eid);
          element_places.push_back({eid, card.begin, -1});
        }
      }
      add_record(card.begin, card.end, fe::RecordKind::verbatim, -1);
    }
    pending_name.clear();
  }
  src->large_field = large_grids > small_grids;
  if (scan.has_begin_bulk() && !scan.ended() && any_card) {
    ctx.warnings.push_back(deck.locate(last_card).str() + ": no ENDDATA after the last card, " + card_label(text, last_card) +
                           " (the deck may be cut short)");
  }

  // Node id -> index.
  const std::size_t nn = model.node_count();
  std::int64_t max_id = model.max_node_id();
  // Dense table when ids are compact. Otherwise (car bodies number nodes per part in millions)
  // the ids sorted, plus the runs of consecutive ids in them: a lookup searches the few runs
  // (cache resident) and lands on its entry directly, where a binary search over a million ids
  // took ~20 dependent cache misses per shell corner.
  {
    std::vector<IdPlace> places(nn);
    for (std::size_t i = 0; i < nn; ++i) places[i] = {model.node_id(i), grid_offsets[i], std::int32_t(i)};
    handle_duplicates(deck, ctx, places, true, "node id", [](const IdPlace& p) { return "GRID " + std::to_string(p.id); });
    handle_duplicates(deck, ctx, element_places, false, "element id", [&](const IdPlace& p) {
      const std::string l = card_label(text, p.offset);
      return l.substr(0, l.find(' ')) + " " + std::to_string(p.id);
    });
  }
  std::vector<std::int32_t> dense;
  std::vector<std::pair<std::int64_t, std::int32_t>> sorted;
  struct Run { std::int64_t first_id; std::size_t first, count; };
  std::vector<Run> runs;
  const bool use_dense = max_id <= std::int64_t(4 * nn + 1000000);
  if (use_dense) {
    dense.assign(std::size_t(max_id) + 1, -1);
    for (std::size_t i = 0; i < nn; ++i) {
      auto& d = dense[model.node_id(i)];
      if (d < 0) d = std::int32_t(i);  // the first definition is the one elements use
    }
  } else {
    sorted.resize(nn);
    for (std::size_t i = 0; i < nn; ++i) sorted[i] = {model.node_id(i), std::int32_t(i)};
    std::sort(sorted.begin(), sorted.end());
    sorted.erase(std::unique(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.first == b.first; }), sorted.end());
    for (std::size_t i = 0; i < sorted.size(); ++i) {
      if (!runs.empty() && sorted[i].first == runs.back().first_id + std::int64_t(runs.back().count)) ++runs.back().count;
      else runs.push_back({sorted[i].first, i, 1});
    }
  }
  std::size_t last_run = 0;  // neighbouring shells use neighbouring nodes: try the last run first
  auto node_index = [&](std::int64_t id) -> std::int32_t {
    if (use_dense) return id >= 0 && id <= max_id ? dense[id] : -1;
    if (runs.empty()) return -1;
    const Run* r = &runs[last_run];
    if (id < r->first_id || id >= r->first_id + std::int64_t(r->count)) {
      auto it = std::upper_bound(runs.begin(), runs.end(), id, [](std::int64_t v, const Run& x) { return v < x.first_id; });
      if (it == runs.begin()) return -1;
      r = &*(it - 1);
      last_run = std::size_t(r - runs.data());
    }
    const std::int64_t k = id - r->first_id;
    return k < std::int64_t(r->count) ? sorted[r->first + std::size_t(k)].second : -1;
  };

  // Coordinate systems: resolve in dependency order (RID chains, CORD1 grids in other systems).
  std::unordered_map<std::int64_t, std::size_t> coord_index;
  for (std::size_t i = 0; i < coords.size(); ++i) {
    if (coord_index.count(coords[i].id))
      fail(std::string_view(text).substr(coords[i].offset), "CORD " + std::to_string(coords[i].id) + ": duplicate coordinate system id");
    coord_index[coords[i].id] = i;
  }
  std::vector<fe::CoordSystem> resolved(coords.size());
  auto system_of = [&](std::int64_t id, const fe::CoordSystem*& out) -> bool {  // false: not resolved yet
    out = nullptr;
    if (id == 0) return true;
    auto it = coord_index.find(id);
    if (it == coord_index.end()) return true;  // reported by the caller
    if (!coords[it->second].done) return false;
    out = &resolved[it->second];
    return true;
  };
  auto grid_global = [&](std::int32_t n, glm::dvec3& out) -> bool {
    const fe::CoordSystem* cs;
    if (!system_of(model.node_cp(n), cs)) return false;
    out = cs ? cs->to_global(model.node_position(n)) : model.node_position(n);
    return true;
  };
  for (bool progress = true; progress;) {
    progress = false;
    for (std::size_t i = 0; i < coords.size(); ++i) {
      auto& c = coords[i];
      if (c.done) continue;
      glm::dvec3 a, b, p;
      if (c.cord1) {
        std::int32_t g[3];
        for (int k = 0; k < 3; ++k) {
          g[k] = node_index(c.g[k]);
          if (g[k] < 0) fail(std::string_view(text).substr(c.offset), "CORD1" + std::string(1, c.type) + " " + std::to_string(c.id) + ": grid " + std::to_string(c.g[k]) + " is not defined");
        }
        if (!grid_global(g[0], a) || !grid_global(g[1], b) || !grid_global(g[2], p)) continue;
      } else {
        const fe::CoordSystem* r;
        if (c.rid != 0 && !coord_index.count(c.rid))
          fail(std::string_view(text).substr(c.offset), "CORD2" + std::string(1, c.type) + " " + std::to_string(c.id) + ": reference system RID " + std::to_string(c.rid) + " is not defined");
        if (!system_of(c.rid, r)) continue;
        a = r ? r->to_global(c.a) : c.a;
        b = r ? r->to_global(c.b) : c.b;
        p = r ? r->to_global(c.c) : c.c;
      }
      const glm::dvec3 z = b - a, xz = p - a;
      const glm::dvec3 y = glm::cross(z, xz);
      if (glm::length(z) <= 0 || glm::length(y) <= 1e-12 * glm::length(z) * glm::length(xz))
        fail(std::string_view(text).substr(c.offset), "coordinate system " + std::to_string(c.id) + ": expected three non-collinear points");
      fe::CoordSystem& cs = resolved[i];
      cs.id = c.id;
      cs.type = c.type;
      cs.origin = a;
      const glm::dvec3 ez = glm::normalize(z), ey = glm::normalize(y), ex = glm::cross(ey, ez);
      cs.axes = glm::dmat3(ex, ey, ez);
      c.done = progress = true;
    }
  }
  for (const auto& c : coords)
    if (!c.done) fail(std::string_view(text).substr(c.offset), "coordinate system " + std::to_string(c.id) + ": definition is circular (RID or CORD1 grids)");
  for (auto& cs : resolved) model.push_coord_system(cs);

  // GRIDs in local systems -> global.
  if (!cp_nodes.empty()) {
    std::vector<std::int32_t> idx;
    std::vector<glm::dvec3> pos;
    idx.reserve(cp_nodes.size());
    pos.reserve(cp_nodes.size());
    for (auto [n, off] : cp_nodes) {
      const fe::CoordSystem* cs;
      system_of(model.node_cp(n), cs);
      if (!cs) fail(std::string_view(text).substr(off), "GRID " + std::to_string(model.node_id(n)) + ": coordinate system CP " + std::to_string(model.node_cp(n)) + " is not defined");
      idx.push_back(n);
      pos.push_back(cs->to_global(model.node_position(n)));
    }
    model.apply_node_moves(idx, pos);
  }

  // Shells: parts and node indices.
  std::int64_t last_pid = INT64_MIN;
  std::int32_t last_part = -1;
  for (std::size_t s = 0; s < shells.size(); ++s) {
    const auto& r = shells[s];
    if (r.pid != last_pid) {
      auto it = part_of_pid.find(r.pid);
      if (it == part_of_pid.end()) {
        fe::Part p;
        p.id = r.pid;
        it = part_of_pid.emplace(r.pid, model.push_part(std::move(p))).first;
      }
      last_pid = r.pid;
      last_part = it->second;
    }
    std::array<std::int32_t, 4> c{-1, -1, -1, -1}, m{-1, -1, -1, -1};
    const std::string& type = shell_types[r.type];
    const int nc = type[1] == 'T' ? 3 : 4;
    for (int k = 0; k < nc; ++k) {
      c[k] = node_index(r.g[k]);
      if (c[k] < 0)
        fail(std::string_view(text).substr(records[r.record].begin),
             type + " " + std::to_string(r.id) + ": node " + std::to_string(r.g[k]) + " (G" + std::to_string(k + 1) + ") is not defined by any GRID");
      if (r.has_mid && midsides[r.mid][k] > 0) {
        m[k] = node_index(midsides[r.mid][k]);
        if (m[k] < 0)
          fail(std::string_view(text).substr(records[r.record].begin),
               type + " " + std::to_string(r.id) + ": midside node " + std::to_string(midsides[r.mid][k]) + " is not defined by any GRID");
      }
    }
    model.push_shell(r.id, last_part, c, type, m);
  }
  adopt_includes(deck, *src);
  model.finish_read(std::move(src));
  return model;
}

}  // namespace tessera::io::fe_detail
