#include "tessera/io/mol/structure.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

#include <zlib.h>

#include "structure_parsers.hpp"
#include "tessera/core/status.hpp"
#include "tessera/mol/structure/bonds.hpp"
#include "tessera/mol/structure/secondary_structure.hpp"

namespace tessera::io {
namespace {

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool is_gz(const std::filesystem::path& p) { return lower(p.extension().string()) == ".gz"; }

std::string read_all(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path))
    throw Error(StatusCode::io_error, path.string() + ": no such file");
  if (is_gz(path)) {
    gzFile f = gzopen(path.string().c_str(), "rb");
    if (!f) throw Error(StatusCode::io_error, path.string() + ": cannot open");
    std::string out;
    char buf[1 << 16];
    int n;
    while ((n = gzread(f, buf, sizeof buf)) > 0) out.append(buf, std::size_t(n));
    int err = 0;
    const char* msg = gzerror(f, &err);
    const bool bad = n < 0 || (err != Z_OK && err != Z_STREAM_END);
    std::string why = bad ? msg : "";
    gzclose(f);
    if (bad) throw Error(StatusCode::io_error, path.string() + ": gzip error: " + why);
    return out;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(StatusCode::io_error, path.string() + ": cannot open");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw Error(StatusCode::io_error, path.string() + ": read error");
  return std::move(ss).str();
}

void finish(mol::Molecule& m, const StructureReadParams& params, Progress& progress) {
  if (m.has_coordinates && params.detect_bonds) mol::detect_bonds(m, {}, progress);
  if (m.has_coordinates && params.compute_secondary && m.ss_source == mol::SecondarySource::none)
    mol::assign_secondary_structure(m, {}, progress);
  m.validate();
}

}  // namespace

StructureFormat structure_format_from_path(const std::filesystem::path& path) {
  std::filesystem::path p = path;
  if (is_gz(p)) p = p.stem();
  const std::string ext = lower(p.extension().string());
  if (ext == ".pdb" || ext == ".ent") return StructureFormat::pdb;
  if (ext == ".cif" || ext == ".mmcif") return StructureFormat::mmcif;
  if (ext == ".pqr") return StructureFormat::pqr;
  if (ext == ".gro") return StructureFormat::gro;
  if (ext == ".psf") return StructureFormat::psf;
  return StructureFormat::unknown;
}

mol::Molecule read_structure_text(std::string_view text, StructureFormat format, const std::string& name,
                                  const StructureReadParams& params) {
  mol::Molecule m;
  switch (format) {
    case StructureFormat::pdb: m = detail::parse_pdb(text, name); break;
    case StructureFormat::mmcif: m = detail::parse_mmcif(text, name); break;
    case StructureFormat::pqr: m = detail::parse_pqr(text, name); break;
    case StructureFormat::gro: m = detail::parse_gro(text, name); break;
    case StructureFormat::psf: m = detail::parse_psf(text, name); break;
    case StructureFormat::unknown:
      throw Error(StatusCode::unsupported, name + ": unknown structure format");
  }
  finish(m, params, Progress::none());
  return m;
}

mol::Molecule read_structure(const std::filesystem::path& path, const StructureReadParams& params, Progress& progress) {
  const StructureFormat fmt = structure_format_from_path(path);
  if (fmt == StructureFormat::unknown)
    throw Error(StatusCode::unsupported,
                path.string() + ": unknown structure extension (expected .pdb .ent .cif .mmcif .pqr .gro .psf, optionally .gz)");
  progress.set_stage("reading " + path.filename().string());
  const std::string text = read_all(path);
  progress.check();
  const std::string name = path.filename().string();
  mol::Molecule m;
  switch (fmt) {
    case StructureFormat::pdb: m = detail::parse_pdb(text, name); break;
    case StructureFormat::mmcif: m = detail::parse_mmcif(text, name); break;
    case StructureFormat::pqr: m = detail::parse_pqr(text, name); break;
    case StructureFormat::gro: m = detail::parse_gro(text, name); break;
    case StructureFormat::psf: m = detail::parse_psf(text, name); break;
    case StructureFormat::unknown: break;
  }
  progress.check();
  finish(m, params, progress);
  return m;
}

}  // namespace tessera::io
