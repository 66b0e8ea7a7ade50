// Abaqus input reader and writer: *NODE, *ELEMENT (shell and membrane types become shells, the
// ELSET names their part), *ELSET/*NSET as selections, *SHELL SECTION thickness, *PART/*INSTANCE
// for flat models (one instance per part, no transforms), *INCLUDE. Other text is kept verbatim.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <map>
#include <unordered_map>

#include "formats.hpp"
#include "tessera/io/input_file.hpp"

namespace tessera::io::fe_detail {
namespace {

std::string upper(std::string_view s) {
  std::string u;
  for (char c : s) u.push_back(c >= 'a' && c <= 'z' ? char(c - 32) : c);
  return u;
}

/// Keyword line "*ELEMENT, TYPE=S4R, ELSET=A" -> name "*ELEMENT" and upper-case keys -> values.
std::string keyword(std::string_view l, std::map<std::string, std::string>& params) {
  params.clear();
  std::size_t s = l.find(',');
  std::string name = upper(trim(l.substr(0, s)));
  while (s != std::string_view::npos) {
    std::size_t e = l.find(',', s + 1);
    std::string_view kv = trim(l.substr(s + 1, e == std::string_view::npos ? std::string_view::npos : e - s - 1));
    auto eq = kv.find('=');
    std::string key = upper(trim(kv.substr(0, eq)));
    std::string val = eq == std::string_view::npos ? "" : std::string(trim(kv.substr(eq + 1)));
    if (!val.empty() && val.front() == '"' && val.back() == '"' && val.size() >= 2) val = val.substr(1, val.size() - 2);
    params[key] = val;
    s = e;
  }
  return name;
}

int shell_nodes(const std::string& type, int& midside) {
  midside = 0;
  static const char* tri[] = {"S3", "S3R", "S3RS", "STRI3", "M3D3", "SFM3D3", "R3D3", "DS3"};
  static const char* quad[] = {"S4", "S4R", "S4RS", "S4R5", "M3D4", "M3D4R", "SFM3D4", "SFM3D4R", "R3D4", "DS4"};
  static const char* tri6[] = {"STRI65", "S6", "M3D6", "DS6"};
  static const char* quad8[] = {"S8R", "S8R5", "M3D8", "M3D8R", "S8", "DS8"};
  for (auto t : tri) if (type == t) return 3;
  for (auto t : quad) if (type == t) return 4;
  for (auto t : tri6) if (type == t) { midside = 3; return 3; }
  for (auto t : quad8) if (type == t) { midside = 4; return 4; }
  return 0;
}

struct RawShell { std::int64_t id; std::int64_t n[8]; int nc, nm; std::int32_t part; std::uint16_t type; std::uint64_t offset; };
struct RawSet { std::string name; bool elements; std::vector<std::int64_t> ids; };

}  // namespace

std::string abaqus_include(std::string_view line, std::string_view, bool& uses_next) {
  uses_next = false;
  if (!iequals_prefix(trim(line), "*INCLUDE")) return {};
  std::map<std::string, std::string> p;
  keyword(trim(line), p);
  auto it = p.find("INPUT");
  return it == p.end() ? std::string() : it->second;
}

fe::FeModel read_abaqus(DeckText deck, ReadContext& ctx) {
  auto src = std::make_shared<fe::DeckSource>();
  src->format = fe::DeckFormat::abaqus;
  src->text = std::move(deck.text);
  deck.text_ref = &src->text;
  const std::string& t = src->text;
  auto fail = [&](std::string_view at, const std::string& what) { throw ParseError(deck.locate(std::uint64_t(at.data() - t.data())), what); };

  fe::FeModel model;
  auto& records = src->records;
  auto add = [&](std::uint64_t b, std::uint64_t e, fe::RecordKind k, std::int32_t ent) {
    if (e <= b) return;
    if (k == fe::RecordKind::verbatim && !records.empty() && records.back().kind == k && records.back().begin + records.back().length == b &&
        records.back().length + (e - b) < (1u << 31)) {
      records.back().length += std::uint32_t(e - b);
      return;
    }
    records.push_back({b, std::uint32_t(e - b), k, ent, 0});
  };
  std::vector<RawShell> shells;
  std::vector<RawSet> sets;
  std::vector<std::string> types;
  std::unordered_map<std::string, std::int32_t> part_of_name;
  std::map<std::string, double> section_thickness;
  std::vector<std::uint64_t> node_offsets;
  enum class Block { none, node, shell, other_element, set, section, ignore } block = Block::none;
  std::map<std::string, std::string> params;
  std::string part_scope;
  int nc = 0, nm = 0;
  std::int32_t cur_part = -1;
  std::uint16_t cur_type = 0;
  bool generate = false, section_pending = false;
  std::string section_elset;
  std::vector<std::string_view> f;
  std::int64_t tagged_pid = 0;
  std::uint64_t generated = 0;  // ids made by GENERATE so far (bounded: a line can ask for 10 million)

  std::size_t pos = 0;
  while (pos < t.size()) {
    const char* nl = static_cast<const char*>(std::memchr(t.data() + pos, '\n', t.size() - pos));
    std::size_t next = nl ? std::size_t(nl - t.data()) + 1 : t.size();
    std::string_view l(t.data() + pos, (nl ? std::size_t(nl - t.data()) : t.size()) - pos);
    const std::size_t begin = pos;
    // Data lines ending in ',' continue on the next line.
    if (!l.starts_with("*") && (block == Block::shell || block == Block::other_element)) {
      while (!trim(l).empty() && trim(l).back() == ',' && next < t.size()) {
        const char* nl2 = static_cast<const char*>(std::memchr(t.data() + next, '\n', t.size() - next));
        const std::size_t e2 = nl2 ? std::size_t(nl2 - t.data()) : t.size();
        l = std::string_view(t.data() + pos, e2 - pos);
        next = nl2 ? e2 + 1 : e2;
      }
    }
    pos = next;
    const std::string_view tl = trim(l);
    if (tl.empty() || tl.starts_with("**")) {
      // Our own writer notes the PID of each part so it survives a trip through Abaqus.
      if (tl.starts_with("** tessera part id=")) parse_int(tl.substr(19), tagged_pid);
      add(begin, next, fe::RecordKind::verbatim, -1);
      continue;
    }
    if (tl[0] == '*') {
      add(begin, next, fe::RecordKind::verbatim, -1);
      if (!printable_ascii(tl)) fail(tl, "expected a keyword, got \"" + shorten_for_message(tl) + "\"");
      const std::string kw = keyword(tl, params);
      const std::int64_t pid_tag = tagged_pid;
      tagged_pid = 0;
      block = Block::ignore;
      if (kw == "*NODE") block = Block::node;
      else if (kw == "*ELEMENT") {
        const std::string type = upper(params["TYPE"]);
        nc = shell_nodes(type, nm);
        block = nc ? Block::shell : Block::other_element;
        if (nc) {
          std::string name = params.count("ELSET") ? params["ELSET"] : (part_scope.empty() ? "SHELLS" : part_scope);
          auto it = part_of_name.find(upper(name));
          if (it == part_of_name.end()) {
            fe::Part p;
            p.id = pid_tag > 0 && model.find_part(pid_tag) < 0 ? pid_tag : model.max_part_id() + 1;
            p.name = name;
            p.property = "*ELEMENT";
            it = part_of_name.emplace(upper(name), model.push_part(std::move(p))).first;
          }
          cur_part = it->second;
          auto ti = std::find(types.begin(), types.end(), type);
          cur_type = std::uint16_t(ti - types.begin());
          if (ti == types.end()) types.push_back(type);
        }
      } else if (kw == "*ELSET" || kw == "*NSET") {
        block = Block::set;
        sets.push_back({params[kw == "*ELSET" ? "ELSET" : "NSET"], kw == "*ELSET", {}});
        generate = params.count("GENERATE") > 0;
      } else if (kw == "*SHELL SECTION" || kw == "*MEMBRANE SECTION") {
        block = Block::section;
        section_elset = upper(params["ELSET"]);
        section_pending = true;
      } else if (kw == "*PART") {
        part_scope = params["NAME"];
      } else if (kw == "*END PART") {
        part_scope.clear();
      }
      continue;
    }
    // Data line.
    f.clear();
    for (std::size_t s = 0; s <= l.size();) {
      std::size_t e = l.find(',', s);
      if (e == std::string_view::npos) e = l.size();
      if (!(e == l.size() && trim(l.substr(s)).empty() && !f.empty())) f.push_back(l.substr(s, e - s));
      s = e + 1;
    }
    std::int64_t v;
    switch (block) {
      case Block::node: {
        if (!parse_int(f[0], v) || v <= 0) fail(f[0], "*NODE: expected a positive node number, got \"" + std::string(trim(f[0])) + "\"");
        glm::dvec3 p(0.0);
        for (int k = 0; k < 3 && std::size_t(k + 1) < f.size(); ++k) {
          double x;
          if (trim(f[k + 1]).empty()) continue;
          if (!parse_real(f[k + 1], x) && is_nonfinite_number(f[k + 1])) x = nonfinite_coordinate(deck, ctx, f[k + 1].data(), "*NODE " + std::to_string(v), k == 0 ? "X" : k == 1 ? "Y" : "Z", f[k + 1]);
          else if (!parse_real(f[k + 1], x)) fail(f[k + 1], "*NODE " + std::to_string(v) + ": expected a real coordinate, got \"" + std::string(trim(f[k + 1])) + "\"");
          p[k] = x;
        }
        node_offsets.push_back(begin);
        add(begin, next, fe::RecordKind::node, model.push_node(v, p));
        break;
      }
      case Block::shell: {
        RawShell s{};
        if (!parse_int(f[0], s.id) || s.id <= 0) fail(f[0], "*ELEMENT: expected a positive element number, got \"" + std::string(trim(f[0])) + "\"");
        if (f.size() < std::size_t(1 + nc)) fail(l, "*ELEMENT " + std::to_string(s.id) + ": expected " + std::to_string(nc + nm) + " node numbers, got " + std::to_string(f.size() - 1));
        for (int k = 0; k < nc + nm && std::size_t(k + 1) < f.size(); ++k)
          if (!parse_int(f[k + 1], s.n[k]) || s.n[k] <= 0) fail(f[k + 1], "*ELEMENT " + std::to_string(s.id) + ": expected a node number, got \"" + std::string(trim(f[k + 1])) + "\"");
        s.nc = nc; s.nm = nm; s.part = cur_part; s.type = cur_type; s.offset = begin;
        add(begin, next, fe::RecordKind::shell, std::int32_t(shells.size()));
        shells.push_back(s);
        break;
      }
      case Block::other_element:
        if (parse_int(f[0], v)) model.note_element_id(v);
        add(begin, next, fe::RecordKind::verbatim, -1);
        break;
      case Block::set: {
        std::vector<std::int64_t> vals;
        for (auto x : f) {
          if (trim(x).empty()) continue;
          if (parse_int(x, v)) vals.push_back(v);  // set names inside sets are not expanded
        }
        if (generate && vals.size() >= 2) {
          const std::int64_t step = vals.size() > 2 && vals[2] > 0 ? vals[2] : 1;
          const long double count = ((long double)vals[1] - (long double)vals[0]) / (long double)step;
          if (vals[1] < vals[0] || count > 1e7L) fail(l, "*ELSET/*NSET GENERATE: expected first <= last and at most 10 million ids");
          generated += std::uint64_t(count) + 1;
          if (generated > std::max<std::uint64_t>(std::uint64_t(1e7), 64 * t.size()))
            fail(l, "*ELSET/*NSET GENERATE: sets expand to more than " + std::to_string(std::max<std::uint64_t>(std::uint64_t(1e7), 64 * t.size())) +
                        " ids, far more than the deck defines");
          for (std::int64_t k = 0; k <= std::int64_t(count); ++k) sets.back().ids.push_back(vals[0] + k * step);
        } else {
          sets.back().ids.insert(sets.back().ids.end(), vals.begin(), vals.end());
        }
        add(begin, next, fe::RecordKind::verbatim, -1);
        break;
      }
      case Block::section: {
        double th;
        if (section_pending && parse_real(f[0], th)) section_thickness[section_elset] = th;
        section_pending = false;
        add(begin, next, fe::RecordKind::verbatim, -1);
        break;
      }
      default:
        add(begin, next, fe::RecordKind::verbatim, -1);
    }
  }

  handle_duplicate_nodes_and_shells(deck, ctx, model, node_offsets, shells, "node number", "element number", "*ELEMENT");
  const NodeIndexById node_index(model);
  for (const auto& s : shells) {
    std::array<std::int32_t, 4> c{-1, -1, -1, -1}, mid{-1, -1, -1, -1};
    for (int k = 0; k < s.nc + s.nm; ++k) {
      const auto n = node_index(s.n[k]);
      if (n < 0) fail(std::string_view(t).substr(s.offset), "*ELEMENT " + std::to_string(s.id) + ": node " + std::to_string(s.n[k]) + " is not defined by *NODE");
      (k < s.nc ? c[k] : mid[k - s.nc]) = n;
    }
    model.push_shell(s.id, s.part, c, types[s.type], mid);
  }
  for (auto& [name, th] : section_thickness) {
    auto it = part_of_name.find(name);
    if (it != part_of_name.end()) model.part(it->second).thickness = th;
  }
  for (const auto& rs : sets) {
    fe::EntitySet sel;
    sel.name = rs.name;
    for (auto id : rs.ids) {
      const auto i = rs.elements ? model.find_shell(id) : model.find_node(id);
      if (i >= 0) (rs.elements ? sel.shells : sel.nodes).push_back(i);
    }
    model.entity_sets().push_back(std::move(sel));
  }
  adopt_includes(deck, *src);
  model.finish_read(std::move(src));
  return model;
}

// ---- writer ----

namespace {

void node_line(std::string& out, const fe::FeModel& m, std::size_t n) {
  const glm::dvec3 p = m.node_position(n);
  char b[128];
  std::snprintf(b, sizeof b, "%lld, %.15g, %.15g, %.15g\n", static_cast<long long>(m.node_id(n)), p.x, p.y, p.z);
  out += b;
}

void shell_block(std::string& out, const fe::FeModel& m, bool only_new) {
  // One *ELEMENT block per (part, corner count).
  for (std::size_t p = 0; p < m.part_count(); ++p)
    for (int nc : {3, 4}) {
      bool header = false;
      for (std::size_t s = 0; s < m.shell_count(); ++s) {
        if (std::size_t(m.shell_part(s)) != p || m.shell_corner_count(s) != nc || (only_new && m.shell_origin(s) >= 0)) continue;
        if (!header) {
          const auto& part = m.part(p);
          out += "** tessera part id=" + std::to_string(part.id) + "\n";
          out += std::string("*ELEMENT, TYPE=") + (nc == 3 ? "S3R" : "S4R") + ", ELSET=" +
                 (part.name.empty() ? "PART_" + std::to_string(part.id) : part.name) + "\n";
          header = true;
        }
        out += std::to_string(m.shell_id(s));
        const auto c = m.shell_corners(s);
        for (int k = 0; k < nc; ++k) out += ", " + std::to_string(m.node_id(c[k]));
        out += "\n";
      }
    }
}

void emit_new(std::string& out, const fe::FeModel& m) {
  if (m.node_count() > m.source_node_count()) {
    out += "*NODE\n";
    for (std::size_t n = m.source_node_count(); n < m.node_count(); ++n) node_line(out, m, n);
  }
  shell_block(out, m, true);
}

}  // namespace

std::string write_abaqus(const fe::FeModel& m, std::vector<std::uint64_t>* record_out) {
  std::string out;
  const auto& src = m.source();
  if (!src || src->format != fe::DeckFormat::abaqus) {
    out += "*HEADING\nwritten by tessera\n*NODE\n";
    for (std::size_t n = 0; n < m.node_count(); ++n) node_line(out, m, n);
    shell_block(out, m, false);
    for (std::size_t p = 0; p < m.part_count(); ++p)
      if (m.part(p).thickness > 0) {
        char b[64];
        std::snprintf(b, sizeof b, "%.10g\n", m.part(p).thickness);
        out += "*SHELL SECTION, ELSET=" + (m.part(p).name.empty() ? "PART_" + std::to_string(m.part(p).id) : m.part(p).name) + ", MATERIAL=NONE\n" + b;
      }
    return out;
  }
  const WritePlan plan = make_write_plan(m);
  out.reserve(src->text.size() + 1024);
  const std::int64_t after = std::max(plan.last_node_record, plan.last_shell_record);
  write_records(
      m, plan, std::string::npos, out, record_out,
      [&](const fe::SourceRecord& r, std::string_view) { node_line(out, m, r.entity); },
      [&](std::int32_t, const fe::SourceRecord&, std::string_view raw) { out.append(raw); },
      [&] { emit_new(out, m); },
      [&](std::size_t i) {
        if (std::int64_t(i) != after) return false;
        emit_new(out, m);
        return true;
      });
  return out;
}

}  // namespace tessera::io::fe_detail
