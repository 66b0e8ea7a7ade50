// Nastran writer: cards tessera did not change are copied byte for byte; changed GRIDs and shells
// are regenerated from their original fields (so PS, SEID, THETA, ZOFFS... survive), new ones are
// added after the last GRID / shell card. GRIDs are written large field for full precision.
#include <cstdio>

#include "formats.hpp"
#include "nastran_fields.hpp"

namespace tessera::io::fe_detail {
namespace {

std::string real16(double v) {
  char b[40];
  for (int prec = 9; prec >= 1; --prec) {
    int n = std::snprintf(b, sizeof b, "%.*E", prec, v);
    if (n <= 16) return b;
  }
  return "0.0";
}

std::string trimmed(std::string_view s) { return std::string(trim(s)); }

/// Emits a card in small field when every field fits 8 columns, else large field.
void emit_card(std::string& out, std::string_view name, std::vector<std::string> fields) {
  while (!fields.empty() && fields.back().empty()) fields.pop_back();
  bool large = false;
  for (const auto& f : fields) large = large || f.size() > 8;
  char buf[32];
  if (!large) {
    std::snprintf(buf, sizeof buf, "%-8.8s", std::string(name).c_str());
    out += buf;
    for (std::size_t i = 0; i < fields.size(); ++i) {
      if (i > 0 && i % 8 == 0) out += "\n+       ";
      std::snprintf(buf, sizeof buf, "%8s", fields[i].c_str());
      out += buf;
    }
  } else {
    std::snprintf(buf, sizeof buf, "%-8.8s", (std::string(name) + "*").c_str());
    out += buf;
    for (std::size_t i = 0; i < fields.size(); ++i) {
      if (i > 0 && i % 4 == 0) out += "\n*       ";
      std::snprintf(buf, sizeof buf, "%16s", fields[i].c_str());
      out += buf;
    }
  }
  out += '\n';
}

std::vector<std::string> original_fields(const fe::FeModel& m, const fe::SourceRecord& r) {
  std::string_view t(m.source()->text.data() + r.begin, r.length);
  CardScanner scan(t);
  Card c;
  std::vector<std::string> f;
  while (scan.next(c))
    if (c.kind == CardKind::card) {
      for (std::size_t i = 1; i < c.fields.size(); ++i) f.push_back(trimmed(c.fields[i]));
      break;
    }
  return f;
}

void set(std::vector<std::string>& f, std::size_t logical, std::string v) {
  if (f.size() < logical) f.resize(logical);
  f[logical - 1] = std::move(v);
}

void emit_grid(std::string& out, const fe::FeModel& m, std::size_t n, std::vector<std::string> f) {
  const glm::dvec3 x = local_position(m, n);
  set(f, 1, std::to_string(m.node_id(n)));
  set(f, 2, m.node_cp(n) ? std::to_string(m.node_cp(n)) : "");
  set(f, 3, real16(x.x)); set(f, 4, real16(x.y)); set(f, 5, real16(x.z));
  if (m.node_cd(n)) set(f, 6, std::to_string(m.node_cd(n)));
  emit_card(out, "GRID", std::move(f));
}

void emit_shell(std::string& out, const fe::FeModel& m, std::size_t s, std::vector<std::string> f) {
  std::string type = m.shell_type(s);
  const int nc = m.shell_corner_count(s);
  const bool nastran_type = type == "CQUAD4" || type == "CTRIA3" || type == "CQUADR" || type == "CTRIAR" ||
                            type == "CQUAD8" || type == "CTRIA6";
  const int type_nc = type.size() > 1 && type[1] == 'T' ? 3 : 4;
  if (!nastran_type || type_nc != nc) { type = nc == 3 ? "CTRIA3" : "CQUAD4"; f.clear(); }
  const auto c = m.shell_corners(s);
  set(f, 1, std::to_string(m.shell_id(s)));
  set(f, 2, std::to_string(m.part(m.shell_part(s)).id));
  for (int k = 0; k < nc; ++k) set(f, 3 + k, std::to_string(m.node_id(c[k])));
  if (type == "CQUAD8" || type == "CTRIA6") {
    const auto mid = m.shell_midside(s);
    for (int k = 0; k < nc; ++k) set(f, 3 + nc + k, mid[k] >= 0 ? std::to_string(m.node_id(mid[k])) : "");
  }
  emit_card(out, type, std::move(f));
}

void emit_part(std::string& out, const fe::Part& p) {
  if (!p.name.empty()) out += "$ tessera part: " + p.name + "\n";
  char t[32];
  std::snprintf(t, sizeof t, "%.6g", p.thickness);
  emit_card(out, "PSHELL", {std::to_string(p.id), p.material_id ? std::to_string(p.material_id) : "",
                            p.thickness > 0 ? std::string(t).find('.') == std::string::npos ? std::string(t) + "." : std::string(t) : ""});
}

void emit_new(std::string& out, const fe::FeModel& m, bool nodes, bool parts, bool shells) {
  if (parts)
    for (std::size_t p = m.source_part_count(); p < m.part_count(); ++p) emit_part(out, m.part(p));
  if (nodes)
    for (std::size_t n = m.source_node_count(); n < m.node_count(); ++n) emit_grid(out, m, n, {});
  if (shells)
    for (std::size_t s = 0; s < m.shell_count(); ++s)
      if (m.shell_origin(s) < 0) emit_shell(out, m, s, {});
}

}  // namespace

std::string write_nastran(const fe::FeModel& m, std::vector<std::uint64_t>* record_out) {
  std::string out;
  const auto& src = m.source();
  if (!src || src->format != fe::DeckFormat::nastran) {
    out += "$ written by tessera\nBEGIN BULK\n";
    for (std::size_t p = 0; p < m.part_count(); ++p) emit_part(out, m.part(p));
    for (std::size_t n = 0; n < m.node_count(); ++n) emit_grid(out, m, n, {});
    for (std::size_t s = 0; s < m.shell_count(); ++s) emit_shell(out, m, s, {});
    out += "ENDDATA\n";
    return out;
  }
  out.reserve(src->text.size() + 1024);
  const WritePlan plan = make_write_plan(m);
  const std::string& text = src->text;
  // Where new entities go when the deck had no GRID/shell cards: before ENDDATA.
  std::int64_t after = plan.last_shell_record >= 0 ? plan.last_shell_record : plan.last_node_record;
  std::size_t enddata = std::string::npos;
  if (after < 0) {
    for (std::size_t i = text.find("ENDDATA"); i != std::string::npos; i = text.find("ENDDATA", i + 1))
      if ((i == 0 || text[i - 1] == '\n') && plan.in_main(i)) { enddata = i; break; }
  }
  write_records(
      m, plan, enddata, out, record_out,
      [&](const fe::SourceRecord& r, std::string_view) { emit_grid(out, m, r.entity, original_fields(m, r)); },
      [&](std::int32_t s, const fe::SourceRecord& r, std::string_view raw) {
        if (!m.shell_modified(s)) out.append(raw);
        else emit_shell(out, m, s, original_fields(m, r));
      },
      [&] { emit_new(out, m, true, true, true); },
      // Nodes after the last GRID, parts and shells after the last shell card (all after the one
      // that is there when the other is not).
      [&](std::size_t i) {
        if (std::int64_t(i) == plan.last_node_record) emit_new(out, m, true, plan.last_shell_record < 0, plan.last_shell_record < 0);
        if (std::int64_t(i) == plan.last_shell_record) emit_new(out, m, plan.last_node_record < 0, true, true);
        return std::int64_t(i) == std::max(plan.last_node_record, plan.last_shell_record);
      });
  return out;
}

}  // namespace tessera::io::fe_detail
