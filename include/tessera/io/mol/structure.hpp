#pragma once
// Structure readers: PDB/ENT and mmCIF (through gemmi), PQR, GRO, PSF, each optionally gzipped.
// Multi-model PDB yields the first model; Molecule::model_count says how many there are.
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

#include "tessera/core/progress.hpp"
#include "tessera/mol/structure/molecule.hpp"

namespace tessera::io {

enum class StructureFormat { unknown, pdb, mmcif, pqr, gro, psf };

/// From the extension (".pdb", ".ent", ".cif", ".mmcif", ".pqr", ".gro", ".psf", each with ".gz").
StructureFormat structure_format_from_path(const std::filesystem::path& path);

struct StructureReadParams {
  bool detect_bonds = true;          // add distance-based bonds to those from CONECT
  bool compute_secondary = true;     // DSSP when the file has no HELIX/SHEET or _struct_conf
  bool drop_nonfinite = false;       // leave out atoms with a NaN/inf coordinate (counted in the
                                     // result) instead of the error naming the first of them
};

struct StructureReadResult {
  mol::Molecule molecule;
  std::size_t dropped_nonfinite_count = 0;  // atoms left out by drop_nonfinite
  std::string first_dropped;                // "file:line:col: atom 17 CA ALA A 3" of the first, empty when none
};

/// Throws tessera::Error(io_error) when unreadable (not a regular file, over the size limit of
/// io/input_file.hpp), tessera::ParseError on malformed content (file:line:col, also for an atom
/// whose coordinate is not finite unless drop_nonfinite), tessera::Error(unsupported) for an
/// unknown extension.
StructureReadResult read_structure_checked(const std::filesystem::path& path, const StructureReadParams& params = {},
                                           Progress& progress = Progress::none());
/// read_structure_checked(...).molecule.
mol::Molecule read_structure(const std::filesystem::path& path, const StructureReadParams& params = {},
                             Progress& progress = Progress::none());

/// Parse text already in memory; name is used in error messages.
mol::Molecule read_structure_text(std::string_view text, StructureFormat format,
                                  const std::string& name = "<memory>",
                                  const StructureReadParams& params = {});

}  // namespace tessera::io
