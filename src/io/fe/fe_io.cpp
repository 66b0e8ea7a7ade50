// Format detection and dispatch for FE decks and meshes.
#include <algorithm>
#include <cctype>
#include <cstring>
#include <cerrno>
#include <cmath>
#include <cstdio>

#include "formats.hpp"
#include "tessera/io/atomic_file.hpp"
#include "tessera/io/fe/fe_io.hpp"
#include "tessera/io/input_file.hpp"

namespace tessera::io {

const char* to_string(FeFormat f) {
  switch (f) {
    case FeFormat::nastran: return "nastran";
    case FeFormat::lsdyna: return "lsdyna";
    case FeFormat::abaqus: return "abaqus";
    case FeFormat::obj: return "obj";
    case FeFormat::off: return "off";
    case FeFormat::ply: return "ply";
    case FeFormat::stl: return "stl";
    default: return "unknown";
  }
}

FeFormat fe_format_from_extension(const std::filesystem::path& path) {
  std::string e = path.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (e == ".bdf" || e == ".nas" || e == ".fem" || e == ".blk" || e == ".bulk") return FeFormat::nastran;
  if (e == ".k" || e == ".key" || e == ".dyn" || e == ".kw") return FeFormat::lsdyna;
  if (e == ".inp") return FeFormat::abaqus;
  if (e == ".obj") return FeFormat::obj;
  if (e == ".off") return FeFormat::off;
  if (e == ".ply") return FeFormat::ply;
  if (e == ".stl") return FeFormat::stl;
  return FeFormat::unknown;  // .dat is used by Nastran and others: sniff
}

namespace {

FeFormat sniff(std::string_view head) {
  using fe_detail::iequals_prefix;
  using fe_detail::trim;
  if (head.starts_with("solid") || head.size() >= 84) {
    if (head.starts_with("solid") && head.find("facet") != std::string_view::npos) return FeFormat::stl;
  }
  if (head.starts_with("ply")) return FeFormat::ply;
  if (head.starts_with("OFF") || head.starts_with("COFF") || head.starts_with("NOFF")) return FeFormat::off;
  std::size_t pos = 0;
  int nastran_votes = 0;
  while (pos < head.size()) {
    std::size_t e = head.find('\n', pos);
    if (e == std::string_view::npos) e = head.size();
    std::string_view l = trim(head.substr(pos, e - pos));
    pos = e + 1;
    if (l.empty() || l[0] == '$' || l[0] == '#') continue;
    if (l.starts_with("**")) continue;  // Abaqus comment
    if (iequals_prefix(l, "*KEYWORD") || iequals_prefix(l, "*NODE\n") || iequals_prefix(l, "*ELEMENT_") || iequals_prefix(l, "*PART\n"))
      return FeFormat::lsdyna;
    if (iequals_prefix(l, "*HEADING") || iequals_prefix(l, "*ELEMENT,") || iequals_prefix(l, "*NODE,") || iequals_prefix(l, "*PREPRINT") ||
        iequals_prefix(l, "*PART,") || iequals_prefix(l, "*ELSET") || iequals_prefix(l, "*NSET"))
      return FeFormat::abaqus;
    if (l[0] == '*') {
      if (l.find(',') != std::string_view::npos) return FeFormat::abaqus;
      if (iequals_prefix(l, "*NODE") || iequals_prefix(l, "*ELEMENT")) return l.size() > 5 && l[5] == '_' ? FeFormat::lsdyna : FeFormat::lsdyna;
    }
    if (iequals_prefix(l, "BEGIN BULK") || iequals_prefix(l, "CEND") || iequals_prefix(l, "SOL ") || iequals_prefix(l, "GRID") ||
        iequals_prefix(l, "CQUAD4") || iequals_prefix(l, "CTRIA3") || iequals_prefix(l, "ID ") || iequals_prefix(l, "NASTRAN") ||
        iequals_prefix(l, "INIT ") || iequals_prefix(l, "TIME "))
      return FeFormat::nastran;
    if (l.starts_with("v ") || l.starts_with("f ") || l.starts_with("vn ") || l.starts_with("o ") || l.starts_with("g ") || l.starts_with("mtllib"))
      return FeFormat::obj;
    if (++nastran_votes > 200) break;
  }
  return FeFormat::unknown;
}

}  // namespace

FeFormat detect_fe_format(const std::filesystem::path& path) {
  const FeFormat by_ext = fe_format_from_extension(path);
  if (by_ext != FeFormat::unknown) return by_ext;
  const std::uint64_t size = check_input_file(path);  // never opens a FIFO or device
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw Error(StatusCode::io_error, path.string() + ": cannot open: " + std::strerror(errno));
  std::string head(std::size_t(std::min<std::uint64_t>(size, 16384)), '\0');
  head.resize(std::fread(head.data(), 1, head.size(), f));
  std::fclose(f);
  FeFormat fmt = sniff(head);
  if (fmt == FeFormat::unknown && head.size() >= 84) {
    std::uint32_t n;
    std::memcpy(&n, head.data() + 80, 4);
    if (size == 84 + 50ull * n) fmt = FeFormat::stl;
  }
  return fmt;
}

namespace {

bool is_mesh(FeFormat f) { return f == FeFormat::obj || f == FeFormat::off || f == FeFormat::ply || f == FeFormat::stl; }

[[noreturn]] void no_fe_data(const std::string& text, const std::filesystem::path& name, FeFormat format) {
  std::string why = describe_text_shape(text_shape(text));
  if (why.empty())
    why = is_mesh(format) ? std::string("the mesh has no vertices") : std::string("no node or element cards were recognised");
  throw ParseError(SourceLocation{name.filename().string(), 0, 0}, std::string("no FE data found (") + why + ")");
}

/// The model again from its entities with repaired ids and without non-finite nodes; it no longer
/// refers to the original text (fe_io.hpp, FeReadParams).
fe::FeModel rebuild(const fe::FeModel& m, const fe_detail::ReadContext& ctx, std::vector<std::string>& warnings, const std::string& where) {
  std::vector<std::int64_t> node_id(m.node_count()), shell_id(m.shell_count());
  for (std::size_t i = 0; i < m.node_count(); ++i) node_id[i] = m.node_id(i);
  for (std::size_t s = 0; s < m.shell_count(); ++s) shell_id[s] = m.shell_id(s);
  std::int64_t next_node = m.max_node_id(), next_shell = m.max_element_id();
  for (std::size_t s = 0; s < m.shell_count(); ++s) next_shell = std::max(next_shell, m.shell_id(s));
  for (auto n : ctx.renumber_nodes) node_id[std::size_t(n)] = ++next_node;
  for (auto s : ctx.renumber_shells) shell_id[std::size_t(s)] = ++next_shell;
  std::vector<std::int32_t> node_new(m.node_count(), -1);
  fe::FeModel out;
  out.reserve(m.node_count(), m.shell_count());
  for (const auto& cs : m.coord_systems()) out.push_coord_system(cs);
  for (std::size_t p = 0; p < m.part_count(); ++p) out.push_part(m.part(p));
  std::size_t dropped_nodes = 0, dropped_shells = 0;
  for (std::size_t i = 0; i < m.node_count(); ++i) {
    const glm::dvec3 x = m.node_position(i);
    if (!std::isfinite(x.x) || !std::isfinite(x.y) || !std::isfinite(x.z)) { ++dropped_nodes; continue; }
    node_new[i] = out.push_node(node_id[i], x, m.node_cp(i), m.node_cd(i));
  }
  std::vector<std::int32_t> shell_new(m.shell_count(), -1);
  for (std::size_t s = 0; s < m.shell_count(); ++s) {
    auto c = m.shell_corners(s), mid = m.shell_midside(s);
    bool ok = true;
    for (int k = 0; k < 4; ++k) {
      if (c[k] >= 0) { c[k] = node_new[std::size_t(c[k])]; ok = ok && c[k] >= 0; }
      if (mid[k] >= 0) { mid[k] = node_new[std::size_t(mid[k])]; ok = ok && mid[k] >= 0; }
    }
    if (!ok) { ++dropped_shells; continue; }
    shell_new[s] = out.push_shell(shell_id[s], m.shell_part(s), c, m.shell_type(s), mid);
  }
  for (const auto& set : m.entity_sets()) {
    fe::EntitySet e;
    e.name = set.name;
    e.parts = set.parts;
    for (auto n : set.nodes) if (node_new[std::size_t(n)] >= 0) e.nodes.push_back(node_new[std::size_t(n)]);
    for (auto s : set.shells) if (shell_new[std::size_t(s)] >= 0) e.shells.push_back(shell_new[std::size_t(s)]);
    out.entity_sets().push_back(std::move(e));
  }
  out.finish_read(nullptr);
  std::string what;
  auto add = [&](std::size_t n, const std::string& text) { if (n) what += (what.empty() ? "" : ", ") + std::to_string(n) + " " + text; };
  add(ctx.renumber_nodes.size(), "node(s) with a repeated id renumbered");
  add(ctx.renumber_shells.size(), "shell(s) with a repeated id renumbered");
  add(ctx.dropped_elements, "other element card(s) with a repeated id dropped");
  add(dropped_nodes, "node(s) with non-finite coordinates dropped");
  add(dropped_shells, "shell(s) using them dropped");
  const bool had_source = m.source() != nullptr;
  warnings.push_back(where + ": " + what + (had_source ? "; the deck will be written as generated cards (other cards are not kept)" : ""));
  return out;
}

}  // namespace

FeReadResult parse_fe_text(std::string text, FeFormat format, const std::filesystem::path& name, const FeReadParams& params) {
  using namespace fe_detail;
  if (format == FeFormat::unknown) format = sniff(std::string_view(text).substr(0, 16384));
  ReadContext ctx;
  ctx.params = params;
  const std::string display = name.filename().string();
  FeReadResult r;
  // Formats without an end marker or counts (Abaqus, OBJ): a last line without its line end is the
  // one sign of a cut.
  if ((format == FeFormat::abaqus || format == FeFormat::obj) && !text.empty() && text.back() != '\n' && text.back() != '\r') {
    const auto lines = std::count(text.begin(), text.end(), '\n') + 1;
    ctx.warnings.push_back(display + ":" + std::to_string(lines) + ":1: the file ends in the middle of a line (cut short?)");
  }
  try {
    if (is_mesh(format)) {
      r.model = read_mesh(text, format, display, ctx);
      if (r.model.node_count() == 0) no_fe_data(text, name, format);
    } else {
      if (format == FeFormat::unknown)
        throw ParseError(SourceLocation{display, 1, 1}, "unrecognised FE format (expected a Nastran, LS-DYNA or Abaqus deck)");
      // The text moves into the model; keep what the "no data" message needs.
      const TextShape shape = text.size() < (std::size_t(1) << 20) ? text_shape(text) : TextShape{};
      const std::string head = text.substr(0, std::min<std::size_t>(text.size(), 65536));
      try {
        switch (format) {
          case FeFormat::nastran: r.model = read_nastran(make_deck_text(std::move(text), name, nastran_include), ctx); break;
          case FeFormat::lsdyna: r.model = read_lsdyna(make_deck_text(std::move(text), name, lsdyna_include), ctx); break;
          default: r.model = read_abaqus(make_deck_text(std::move(text), name, abaqus_include), ctx); break;
        }
      } catch (const ParseError& e) {
        // Binary data or NUL bytes fail on their first lines: say what the file is, not which byte broke.
        if (const std::string why = describe_text_shape(text_shape(head)); !why.empty() && e.where().line <= 2)
          throw ParseError(SourceLocation{display, 0, 0}, "no FE data found (" + why + ")");
        throw;
      }
      if (r.model.node_count() == 0 && r.model.shell_count() == 0) {
        std::string why = describe_text_shape(shape);
        if (why.empty()) why = describe_text_shape(text_shape(head));
        if (why.empty()) why = std::string("no node or element cards were recognised as ") + to_string(format);
        throw ParseError(SourceLocation{display, 0, 0}, "no FE data found (" + why + ")");
      }
    }
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw Error(StatusCode::parse_error, user_message(e, name.string()));
  }
  r.warnings = std::move(ctx.warnings);
  if (ctx.needs_rebuild()) r.model = rebuild(r.model, ctx, r.warnings, display);
  return r;
}

fe::FeModel parse_fe_model(std::string text, FeFormat format, const std::filesystem::path& name) {
  return parse_fe_text(std::move(text), format, name).model;
}

FeReadResult read_fe_file(const std::filesystem::path& path, const FeReadParams& params, Progress& progress) {
  const FeFormat f = detect_fe_format(path);
  progress.check();
  if (f == FeFormat::unknown) {
    check_input_file(path);
    throw ParseError(SourceLocation{path.filename().string(), 1, 1},
                     "unrecognised FE format (expected a Nastran, LS-DYNA, Abaqus deck or an OBJ/OFF/PLY/STL mesh)");
  }
  std::string text;
  try {
    text = fe_detail::read_whole_file(path);
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw Error(StatusCode::io_error, user_message(e, path.string()));
  }
  FeReadResult r = parse_fe_text(std::move(text), f, path, params);
  progress.report(1.0);
  return r;
}

fe::FeModel read_fe_model(const std::filesystem::path& path, Progress& progress) { return read_fe_file(path, {}, progress).model; }

std::vector<std::filesystem::path> fe_input_files(const fe::FeModel& model, const std::filesystem::path& path) {
  std::vector<std::filesystem::path> files{path};
  if (model.source())
    for (const auto& inc : model.source()->includes) files.emplace_back(inc.source);
  return files;
}

std::string format_fe_model(const fe::FeModel& model, FeFormat format) {
  switch (format) {
    case FeFormat::nastran: return fe_detail::write_nastran(model);
    case FeFormat::lsdyna: return fe_detail::write_lsdyna(model);
    case FeFormat::abaqus: return fe_detail::write_abaqus(model);
    default: throw Error(StatusCode::unsupported, std::string("format_fe_model: cannot write ") + to_string(format) + " to a string");
  }
}

FeWriteResult write_fe_model(const fe::FeModel& model, const std::filesystem::path& path, FeFormat format) {
  if (format == FeFormat::unknown) format = fe_format_from_extension(path);
  if (format == FeFormat::unknown && model.source()) {
    switch (model.source()->format) {
      case fe::DeckFormat::nastran: format = FeFormat::nastran; break;
      case fe::DeckFormat::lsdyna: format = FeFormat::lsdyna; break;
      case fe::DeckFormat::abaqus: format = FeFormat::abaqus; break;
      default: break;
    }
  }
  switch (format) {
    case FeFormat::nastran: case FeFormat::lsdyna: case FeFormat::abaqus: {
      const auto& src = model.source();
      const bool same = src && ((format == FeFormat::nastran && src->format == fe::DeckFormat::nastran) ||
                                (format == FeFormat::lsdyna && src->format == fe::DeckFormat::lsdyna) ||
                                (format == FeFormat::abaqus && src->format == fe::DeckFormat::abaqus));
      if (same && !src->includes.empty())
        return fe_detail::write_deck_files(model, path, format == FeFormat::nastran  ? fe_detail::write_nastran
                                                        : format == FeFormat::lsdyna ? fe_detail::write_lsdyna
                                                                                     : fe_detail::write_abaqus);
      write_file_atomic(path, format_fe_model(model, format));
      return {{path}, {}, {}};
    }
    case FeFormat::obj: case FeFormat::off: case FeFormat::ply: case FeFormat::stl:
      fe_detail::write_openmesh(model, path, format);
      return {{path}, {}, {}};
    default:
      throw Error(StatusCode::unsupported, "cannot tell the FE format to write from \"" + path.string() + "\"");
  }
}

}  // namespace tessera::io
