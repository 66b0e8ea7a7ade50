// LS-DYNA keyword reader and writer: *NODE, *ELEMENT_SHELL (n3 == n4 is a triangle), *PART with
// titles, fixed (I8), I10 ('%'), long ('+') and comma layouts, *INCLUDE, *KEYWORD/*END. Everything
// else is kept verbatim; changed nodes are regenerated in the layout of their block.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <unordered_map>

#include "formats.hpp"
#include "tessera/io/input_file.hpp"

namespace tessera::io::fe_detail {

std::string lsdyna_include(std::string_view line, std::string_view next, bool& uses_next) {
  uses_next = false;
  std::string_view l = trim(line);
  if (l.size() != 8 || !iequals_prefix(l, "*INCLUDE")) return {};
  uses_next = true;
  return std::string(trim(next));
}

namespace {

enum Style : std::uint8_t { i8 = 0, i10 = 1, wide = 2, comma = 3 };

/// Splits one data line into fields by the widths of its block, or by commas.
void split(std::string_view l, const int* widths, int n, bool commas, std::vector<std::string_view>& out) {
  out.clear();
  if (commas) {
    std::size_t s = 0;
    while (s <= l.size()) {
      std::size_t e = l.find(',', s);
      if (e == std::string_view::npos) e = l.size();
      out.push_back(l.substr(s, e - s));
      s = e + 1;
    }
    return;
  }
  std::size_t p = 0;
  for (int i = 0; i < n; ++i) {
    out.push_back(p < l.size() ? l.substr(p, std::min<std::size_t>(widths[i], l.size() - p)) : std::string_view(l.data() + std::min(p, l.size()), 0));
    p += widths[i];
  }
}

const int node_w[3][6] = {{8, 16, 16, 16, 8, 8}, {10, 16, 16, 16, 10, 10}, {20, 20, 20, 20, 20, 20}};
const int shell_w[3][10] = {{8, 8, 8, 8, 8, 8, 8, 8, 8, 8}, {10, 10, 10, 10, 10, 10, 10, 10, 10, 10}, {20, 20, 20, 20, 20, 20, 20, 20, 20, 20}};
const int part_w[3][8] = {{10, 10, 10, 10, 10, 10, 10, 10}, {10, 10, 10, 10, 10, 10, 10, 10}, {20, 20, 20, 20, 20, 20, 20, 20}};

struct RawShell { std::int64_t id, pid, n[4]; std::uint64_t offset; };

}  // namespace

fe::FeModel read_lsdyna(DeckText deck, ReadContext& ctx) {
  auto src = std::make_shared<fe::DeckSource>();
  src->format = fe::DeckFormat::lsdyna;
  src->text = std::move(deck.text);
  deck.text_ref = &src->text;
  const std::string& t = src->text;
  auto fail = [&](std::string_view at, const std::string& what) { throw ParseError(deck.locate(std::uint64_t(at.data() - t.data())), what); };

  fe::FeModel model;
  std::vector<RawShell> shells;
  std::unordered_map<std::int64_t, std::int32_t> part_of_pid;
  std::vector<std::uint64_t> node_offsets;
  auto& records = src->records;
  auto add = [&](std::uint64_t b, std::uint64_t e, fe::RecordKind k, std::int32_t ent, std::uint8_t style) {
    if (e <= b) return;
    if (k == fe::RecordKind::verbatim && !records.empty() && records.back().kind == k && records.back().begin + records.back().length == b &&
        records.back().length + (e - b) < (1u << 31)) {
      records.back().length += std::uint32_t(e - b);
      return;
    }
    records.push_back({b, std::uint32_t(e - b), k, ent, style});
  };

  enum class Block { none, node, shell, part, other_element, ignore } block = Block::none;
  Style style = i8;
  bool global_long = false, ended = false, keyword_seen = false;
  std::uint64_t last_keyword = 0;
  int shell_extra = 0;   // option lines after each shell line
  int shell_line = 0;    // position within a multi-line shell record
  int part_card = 0;     // *PART: 0 = title next, 1 = ids next, 2 = done (options)
  bool part_repeats = true;
  std::string part_title;
  std::uint64_t shell_begin = 0;
  std::vector<std::string_view> f;
  std::int64_t v;
  double x;

  std::size_t pos = 0;
  while (pos < t.size()) {
    const char* nl = static_cast<const char*>(std::memchr(t.data() + pos, '\n', t.size() - pos));
    const std::size_t eol = nl ? std::size_t(nl - t.data()) : t.size(), next = nl ? eol + 1 : eol;
    std::string_view l(t.data() + pos, eol - pos);
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    const std::size_t begin = pos;
    pos = next;
    if (ended || l.empty() || l[0] == '$' || trim(l).empty()) {
      // Inside a multi-line shell record the comment belongs to that record's byte range.
      if (!(block == Block::shell && shell_line != 0 && !ended)) add(begin, next, fe::RecordKind::verbatim, -1, 0);
      continue;
    }
    if (l[0] == '*') {
      if (block == Block::shell && shell_line != 0) {  // option lines cut short by a keyword
        add(shell_begin, begin, fe::RecordKind::shell, std::int32_t(shells.size() - 1), 0);
        shell_line = 0;
      }
      add(begin, next, fe::RecordKind::verbatim, -1, 0);
      std::string_view kw = trim(l);
      if (!printable_ascii(kw)) fail(l, "expected a keyword, got \"" + shorten_for_message(kw) + "\"");
      last_keyword = begin;
      std::string up;
      for (char c : kw) up.push_back(c >= 'a' && c <= 'z' ? char(c - 32) : c);
      style = global_long ? wide : i8;
      if (!up.empty() && up.back() == '+') { style = wide; up.pop_back(); }
      else if (!up.empty() && up.back() == '%') { style = i10; up.pop_back(); }
      while (!up.empty() && up.back() == ' ') up.pop_back();
      if (up.starts_with("*KEYWORD")) {
        keyword_seen = true;
        if (up.find("LONG=Y") != std::string::npos || up.find("LONG=S") != std::string::npos) global_long = true;
        block = Block::ignore;
      } else if (up == "*END") {
        ended = true;
      } else if (up == "*NODE") {
        block = Block::node;
      } else if (up.starts_with("*ELEMENT_SHELL")) {
        block = Block::shell;
        const std::string opt = up.substr(14);
        shell_extra = 0;
        if (opt.find("COMPOSITE") != std::string::npos) block = Block::other_element;  // variable layout: kept
        if (opt.find("THICKNESS") != std::string::npos || opt.find("BETA") != std::string::npos || opt.find("MCID") != std::string::npos) ++shell_extra;
        if (opt.find("OFFSET") != std::string::npos) ++shell_extra;
        if (opt.find("DOF") != std::string::npos) ++shell_extra;
        shell_line = 0;
      } else if (up.starts_with("*PART")) {
        block = Block::part;
        part_card = 0;
        part_repeats = up == "*PART";
      } else if (up.starts_with("*ELEMENT")) {
        block = Block::other_element;
      } else {
        block = Block::ignore;
      }
      continue;
    }
    const bool commas = l.find(',') != std::string_view::npos;
    const std::uint8_t st = commas ? std::uint8_t(comma) : std::uint8_t(style);
    const int wi = style == wide ? 2 : style == i10 ? 1 : 0;
    switch (block) {
      case Block::node: {
        split(l, node_w[wi], 6, commas, f);
        if (f.size() < 1 || !parse_int(f[0], v) || v <= 0) fail(f.empty() ? l : f[0], "*NODE: expected a positive node id, got \"" + std::string(trim(f.empty() ? l : f[0])) + "\"");
        glm::dvec3 p(0.0);
        const char* names[] = {"X", "Y", "Z"};
        for (int k = 0; k < 3; ++k) {
          if (std::size_t(k + 1) >= f.size() || trim(f[k + 1]).empty()) continue;
          if (!parse_real(f[k + 1], x) && is_nonfinite_number(f[k + 1])) x = nonfinite_coordinate(deck, ctx, f[k + 1].data(), "*NODE " + std::to_string(v), names[k], f[k + 1]);
          else if (!parse_real(f[k + 1], x)) fail(f[k + 1], "*NODE " + std::to_string(v) + ": expected a real number for " + names[k] + ", got \"" + shorten_for_message(trim(f[k + 1])) + "\"");
          p[k] = x;
        }
        const auto n = model.push_node(v, p);
        node_offsets.push_back(begin);
        add(begin, next, fe::RecordKind::node, n, st);
        break;
      }
      case Block::shell: {
        if (shell_line == 0) {
          split(l, shell_w[wi], 10, commas, f);
          RawShell s{};
          const char* names[] = {"EID", "PID", "N1", "N2", "N3", "N4"};
          for (int k = 0; k < 6; ++k) {
            std::int64_t val = 0;
            if (std::size_t(k) < f.size() && !trim(f[k]).empty() && !parse_int(f[k], val))
              fail(f[k], "*ELEMENT_SHELL: expected an integer for " + std::string(names[k]) + ", got \"" + shorten_for_message(trim(f[k])) + "\"");
            if (k < 3 + 2 && val <= 0 && k != 5) fail(std::size_t(k) < f.size() ? f[k] : l, "*ELEMENT_SHELL: expected a positive id for " + std::string(names[k]));
            if (k == 0) s.id = val; else if (k == 1) s.pid = val; else s.n[k - 2] = val;
          }
          s.offset = begin;
          shells.push_back(s);
          shell_begin = begin;
        }
        if (shell_line == shell_extra) {
          add(shell_begin, next, fe::RecordKind::shell, std::int32_t(shells.size() - 1), st);
          shell_line = 0;
        } else {
          ++shell_line;
        }
        break;
      }
      case Block::part: {
        if (part_card == 0) {
          part_title = std::string(trim(l));
          part_card = 1;
        } else if (part_card == 1) {
          split(l, part_w[wi], 8, commas, f);
          if (f.empty() || !parse_int(f[0], v) || v <= 0) fail(f.empty() ? l : f[0], "*PART \"" + part_title + "\": expected a positive PID, got \"" + std::string(trim(f.empty() ? l : f[0])) + "\"");
          fe::Part p;
          p.id = v;
          p.name = part_title;
          p.property = "*PART";
          if (f.size() > 2 && parse_int(f[2], v)) p.material_id = v;
          if (!part_of_pid.count(p.id)) part_of_pid[p.id] = model.push_part(std::move(p));
          part_card = part_repeats ? 0 : 2;
        }
        add(begin, next, fe::RecordKind::verbatim, -1, 0);
        break;
      }
      case Block::other_element: {
        if (parse_int(commas ? l.substr(0, l.find(',')) : l.substr(0, style == wide ? 20 : style == i10 ? 10 : 8), v)) model.note_element_id(v);
        add(begin, next, fe::RecordKind::verbatim, -1, 0);
        break;
      }
      default:
        add(begin, next, fe::RecordKind::verbatim, -1, 0);
    }
  }
  if (shell_line != 0) add(shell_begin, t.size(), fe::RecordKind::shell, std::int32_t(shells.size() - 1), 0);

  if (keyword_seen && !ended) {
    std::string_view kw = std::string_view(t).substr(last_keyword);
    kw = trim(kw.substr(0, kw.find('\n')));
    ctx.warnings.push_back(deck.locate(last_keyword).str() + ": no *END after the last keyword, " + shorten_for_message(kw) +
                           " (the deck may be cut short)");
  }
  // Resolve nodes and parts.
  handle_duplicate_nodes_and_shells(deck, ctx, model, node_offsets, shells, "node id", "element id", "*ELEMENT_SHELL");
  const NodeIndexById node_index(model);
  for (const auto& s : shells) {
    auto it = part_of_pid.find(s.pid);
    if (it == part_of_pid.end()) {
      fe::Part p;
      p.id = s.pid;
      it = part_of_pid.emplace(s.pid, model.push_part(std::move(p))).first;
    }
    std::array<std::int32_t, 4> c{-1, -1, -1, -1};
    const bool tri = s.n[3] == s.n[2] || s.n[3] == 0;
    for (int k = 0; k < (tri ? 3 : 4); ++k) {
      c[k] = node_index(s.n[k]);
      if (c[k] < 0) fail(std::string_view(t).substr(s.offset), "*ELEMENT_SHELL " + std::to_string(s.id) + ": node " + std::to_string(s.n[k]) + " (N" + std::to_string(k + 1) + ") is not defined by *NODE");
    }
    model.push_shell(s.id, it->second, c, "*ELEMENT_SHELL");
  }
  adopt_includes(deck, *src);
  model.finish_read(std::move(src));
  return model;
}

// ---- writer ----

namespace {

std::string real_w(double v, int w) {
  char b[48];
  for (int prec = w - 7; prec >= 1; --prec) {
    int n = std::snprintf(b, sizeof b, "%*.*e", w, prec, v);
    if (n <= w) return b;
  }
  return std::string(std::size_t(w - 3), ' ') + "0.0";
}
std::string int_w(std::int64_t v, int w) {
  char b[32];
  std::snprintf(b, sizeof b, "%*lld", w, static_cast<long long>(v));
  return b;
}

void node_line(std::string& out, const fe::FeModel& m, std::size_t n, std::uint8_t style, std::string_view original) {
  const glm::dvec3 p = m.node_position(n);
  std::string tc = "0", rc = "0";
  if (!original.empty()) {  // keep the constraint codes
    std::vector<std::string_view> f;
    const int wi = style == wide ? 2 : style == i10 ? 1 : 0;
    split(original.substr(0, original.find('\n')), node_w[wi], 6, style == comma, f);
    if (f.size() > 4 && !trim(f[4]).empty()) tc = std::string(trim(f[4]));
    if (f.size() > 5 && !trim(f[5]).empty()) rc = std::string(trim(f[5]));
  }
  if (style == comma) {
    char b[128];
    std::snprintf(b, sizeof b, "%lld,%.15g,%.15g,%.15g,%s,%s\n", static_cast<long long>(m.node_id(n)), p.x, p.y, p.z, tc.c_str(), rc.c_str());
    out += b;
    return;
  }
  const int* w = node_w[style == wide ? 2 : style == i10 ? 1 : 0];
  std::int64_t tci = 0, rci = 0;
  parse_int(tc, tci);
  parse_int(rc, rci);
  out += int_w(m.node_id(n), w[0]) + real_w(p.x, w[1]) + real_w(p.y, w[2]) + real_w(p.z, w[3]) + int_w(tci, w[4]) + int_w(rci, w[5]) + "\n";
}

void shell_line(std::string& out, const fe::FeModel& m, std::size_t s) {
  const auto c = m.shell_corners(s);
  std::int64_t n[4];
  for (int k = 0; k < 4; ++k) n[k] = m.node_id(c[k < m.shell_corner_count(s) ? k : 2]);
  out += int_w(m.shell_id(s), 8) + int_w(m.part(m.shell_part(s)).id, 8);
  for (int k = 0; k < 4; ++k) out += int_w(n[k], 8);
  out += "\n";
}

void part_block(std::string& out, const fe::Part& p) {
  out += "*PART\n" + (p.name.empty() ? std::string("part ") + std::to_string(p.id) : p.name) + "\n";
  out += int_w(p.id, 10) + int_w(0, 10) + int_w(p.material_id, 10) + "\n";
}

void emit_new(std::string& out, const fe::FeModel& m, bool nodes, bool parts, bool shells) {
  if (parts)
    for (std::size_t p = m.source_part_count(); p < m.part_count(); ++p) part_block(out, m.part(p));
  if (nodes && m.node_count() > m.source_node_count()) {
    out += "*NODE\n";
    for (std::size_t n = m.source_node_count(); n < m.node_count(); ++n) node_line(out, m, n, i8, {});
  }
  bool header = false;
  if (shells)
    for (std::size_t s = 0; s < m.shell_count(); ++s)
      if (m.shell_origin(s) < 0) {
        if (!header) out += "*ELEMENT_SHELL\n";
        header = true;
        shell_line(out, m, s);
      }
}

}  // namespace

std::string write_lsdyna(const fe::FeModel& m, std::vector<std::uint64_t>* record_out) {
  std::string out;
  const auto& src = m.source();
  if (!src || src->format != fe::DeckFormat::lsdyna) {
    out += "*KEYWORD\n$ written by tessera\n";
    for (std::size_t p = 0; p < m.part_count(); ++p) part_block(out, m.part(p));
    out += "*NODE\n";
    for (std::size_t n = 0; n < m.node_count(); ++n) node_line(out, m, n, i8, {});
    out += "*ELEMENT_SHELL\n";
    for (std::size_t s = 0; s < m.shell_count(); ++s) shell_line(out, m, s);
    out += "*END\n";
    return out;
  }
  const WritePlan plan = make_write_plan(m);
  const std::string& t = src->text;
  out.reserve(t.size() + 1024);
  // Where new blocks go: after the last node/shell line, else before *END, else at the end.
  const std::int64_t after = std::max(plan.last_node_record, plan.last_shell_record);
  std::size_t end_kw = std::string::npos;
  if (after < 0)
    for (std::size_t i = t.find("*END"); i != std::string::npos; i = t.find("*END", i + 1))
      if ((i == 0 || t[i - 1] == '\n') && plan.in_main(i) && trim(std::string_view(t).substr(i, t.find('\n', i) - i)).size() == 4) { end_kw = i; break; }
  write_records(
      m, plan, end_kw, out, record_out,
      [&](const fe::SourceRecord& r, std::string_view raw) { node_line(out, m, r.entity, r.style, raw); },
      // Connectivity is never edited in place (replace = remove + add).
      [&](std::int32_t, const fe::SourceRecord&, std::string_view raw) { out.append(raw); },
      [&] { emit_new(out, m, true, true, true); },
      [&](std::size_t i) {
        // A new keyword block may not split a multi-line record; records end at line ends.
        if (std::int64_t(i) != after) return false;
        emit_new(out, m, true, true, true);
        return true;
      });
  return out;
}

}  // namespace tessera::io::fe_detail
