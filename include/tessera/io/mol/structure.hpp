#pragma once
// Structure readers: PDB/ENT and mmCIF (through gemmi), PQR, GRO, PSF, each optionally gzipped.
// Multi-model PDB yields the first model; Molecule::model_count says how many there are.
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
};

/// Throws tessera::Error(io_error) when unreadable, tessera::ParseError on malformed content,
/// tessera::Error(unsupported) for an unknown extension.
mol::Molecule read_structure(const std::filesystem::path& path, const StructureReadParams& params = {},
                             Progress& progress = Progress::none());

/// Parse text already in memory; name is used in error messages.
mol::Molecule read_structure_text(std::string_view text, StructureFormat format,
                                  const std::string& name = "<memory>",
                                  const StructureReadParams& params = {});

}  // namespace tessera::io
