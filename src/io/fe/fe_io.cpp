// Format detection and dispatch for FE decks and meshes.
#include <algorithm>
#include <cctype>
#include <cstring>
#include <fstream>

#include "formats.hpp"
#include "tessera/io/atomic_file.hpp"
#include "tessera/io/fe/fe_io.hpp"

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
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(StatusCode::io_error, "cannot open \"" + path.string() + "\"");
  std::string head(16384, '\0');
  in.read(head.data(), std::streamsize(head.size()));
  head.resize(std::size_t(in.gcount()));
  FeFormat f = sniff(head);
  if (f == FeFormat::unknown && head.size() >= 84) {
    std::uint32_t n;
    std::memcpy(&n, head.data() + 80, 4);
    if (std::filesystem::file_size(path) == 84 + 50ull * n) f = FeFormat::stl;
  }
  return f;
}

fe::FeModel parse_fe_model(std::string text, FeFormat format, const std::filesystem::path& name) {
  using namespace fe_detail;
  if (format == FeFormat::unknown) format = sniff(std::string_view(text).substr(0, 16384));
  switch (format) {
    case FeFormat::nastran: return read_nastran(make_deck_text(std::move(text), name, nastran_include));
    case FeFormat::lsdyna: return read_lsdyna(make_deck_text(std::move(text), name, lsdyna_include));
    case FeFormat::abaqus: return read_abaqus(make_deck_text(std::move(text), name, abaqus_include));
    default: throw ParseError(SourceLocation{name.filename().string(), 1, 1}, "unrecognised FE format (expected a Nastran, LS-DYNA or Abaqus deck)");
  }
}

fe::FeModel read_fe_model(const std::filesystem::path& path, Progress& progress) {
  const FeFormat f = detect_fe_format(path);
  progress.check();
  fe::FeModel m;
  switch (f) {
    case FeFormat::obj: case FeFormat::off: case FeFormat::ply: case FeFormat::stl:
      m = fe_detail::read_openmesh(path, f);
      break;
    case FeFormat::unknown:
      throw ParseError(SourceLocation{path.filename().string(), 1, 1},
                       "unrecognised FE format (expected a Nastran, LS-DYNA, Abaqus deck or an OBJ/OFF/PLY/STL mesh)");
    default:
      m = parse_fe_model(fe_detail::read_whole_file(path), f, path);
  }
  progress.report(1.0);
  return m;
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
