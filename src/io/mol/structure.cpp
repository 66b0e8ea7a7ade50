#include "tessera/io/mol/structure.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

#include <zlib.h>

#include "structure_parsers.hpp"
#include "tessera/core/status.hpp"
#include "tessera/io/input_file.hpp"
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
  if (!is_gz(path)) return read_input_file(path);
  check_input_file(path);  // before gzopen: a FIFO would block it
  gzFile f = gzopen(path.string().c_str(), "rb");
  if (!f) throw Error(StatusCode::io_error, path.string() + ": cannot open");
  std::string out;
  char buf[1 << 16];
  int n;
  while ((n = gzread(f, buf, sizeof buf)) > 0) {
    out.append(buf, std::size_t(n));
    if (out.size() > max_text_input_bytes) {
      gzclose(f);
      throw Error(StatusCode::io_error, path.string() + ": decompresses to more than the limit of " +
                                            std::to_string(max_text_input_bytes) + " bytes");
    }
  }
  int err = 0;
  const char* msg = gzerror(f, &err);
  const bool bad = n < 0 || (err != Z_OK && err != Z_STREAM_END);
  std::string why = bad ? msg : "";
  gzclose(f);
  if (bad) throw Error(StatusCode::io_error, path.string() + ": gzip error: " + why);
  return out;
}

mol::Molecule parse(std::string_view text, StructureFormat format, const std::string& name,
                    detail::NonfiniteAtoms& nonfinite) {
  switch (format) {
    case StructureFormat::pdb: return detail::parse_pdb(text, name, nonfinite);
    case StructureFormat::mmcif: return detail::parse_mmcif(text, name, nonfinite);
    case StructureFormat::pqr: return detail::parse_pqr(text, name, nonfinite);
    case StructureFormat::gro: return detail::parse_gro(text, name, nonfinite);
    case StructureFormat::psf: return detail::parse_psf(text, name);
    case StructureFormat::unknown: break;
  }
  throw Error(StatusCode::unsupported, name + ": unknown structure format");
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
  detail::NonfiniteAtoms nonfinite{params.drop_nonfinite};
  mol::Molecule m = parse(text, format, name, nonfinite);
  finish(m, params, Progress::none());
  return m;
}

StructureReadResult read_structure_checked(const std::filesystem::path& path, const StructureReadParams& params,
                                           Progress& progress) {
  const StructureFormat fmt = structure_format_from_path(path);
  if (fmt == StructureFormat::unknown)
    throw Error(StatusCode::unsupported,
                path.string() + ": unknown structure extension (expected .pdb .ent .cif .mmcif .pqr .gro .psf, optionally .gz)");
  progress.set_stage("reading " + path.filename().string());
  const std::string text = read_all(path);
  progress.check();
  detail::NonfiniteAtoms nonfinite{params.drop_nonfinite};
  StructureReadResult r;
  r.molecule = parse(text, fmt, path.filename().string(), nonfinite);
  r.dropped_nonfinite_count = nonfinite.dropped_count;
  r.first_dropped = nonfinite.first;
  progress.check();
  finish(r.molecule, params, progress);
  return r;
}

mol::Molecule read_structure(const std::filesystem::path& path, const StructureReadParams& params, Progress& progress) {
  return read_structure_checked(path, params, progress).molecule;
}

}  // namespace tessera::io
