#pragma once
// FE deck and mesh I/O: Nastran bulk data (.bdf .dat .nas .fem), LS-DYNA keyword (.k .key .dyn),
// Abaqus (.inp), and OBJ / OFF / PLY / STL through OpenMesh (their faces become one part).
// Decks read and written back reproduce every card tessera did not change byte for byte.
#include <filesystem>
#include <string>
#include <vector>

#include "tessera/core/progress.hpp"
#include "tessera/core/status.hpp"
#include "tessera/fe/model/model.hpp"

namespace tessera::io {

enum class FeFormat { unknown, nastran, lsdyna, abaqus, obj, off, ply, stl };

const char* to_string(FeFormat format);
/// By extension, then by content (first non-comment lines) when the extension is unknown or
/// ambiguous. Returns unknown when neither tells.
FeFormat detect_fe_format(const std::filesystem::path& path);
FeFormat fe_format_from_extension(const std::filesystem::path& path);

/// Reads a deck or mesh; throws ParseError (file:line:col: what was expected) on malformed input
/// and Error(io_error) when a file cannot be read.
fe::FeModel read_fe_model(const std::filesystem::path& path, Progress& progress = Progress::none());
/// Parses deck text already in memory (`name` is used in messages and to resolve INCLUDEs).
fe::FeModel parse_fe_model(std::string text, FeFormat format, const std::filesystem::path& name = "input");

/// What write_fe_model did with each file.
struct FeWriteResult {
  std::vector<std::filesystem::path> written;    // the main file last
  std::vector<std::filesystem::path> unchanged;  // included files whose text did not change
  std::vector<std::filesystem::path> inlined;    // included files spliced into their parent instead
};

/// Writes atomically, format by extension (`format` overrides). Writing to the model's own deck
/// format reproduces untouched cards byte for byte; other formats are generated. A deck read with
/// INCLUDEs is written back as the same files: the statements stay, included files are written
/// beside `path` at the names the statements give, and files whose text is unchanged are not
/// rewritten. An absolute include outside an in-place save, or one file included twice whose two
/// copies now differ, is spliced into its parent instead (reported in `inlined`).
FeWriteResult write_fe_model(const fe::FeModel& model, const std::filesystem::path& path, FeFormat format = FeFormat::unknown);
/// Same, into one string with included files spliced in (deck formats only: nastran, lsdyna,
/// abaqus, obj, off).
std::string format_fe_model(const fe::FeModel& model, FeFormat format);

}  // namespace tessera::io
