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

/// Repairs a reader may make instead of refusing a file (CLI: --renumber-duplicates,
/// --drop-nonfinite). A repaired model is rebuilt from its entities: it keeps nodes, shells, parts,
/// coordinate systems and sets, but no longer the original cards (a deck written from it is
/// generated, not copied byte for byte); a warning says so.
struct FeReadParams {
  bool renumber_duplicates = false;  // a repeated node or element id gets max id + 1, ...; else an error naming both places
  bool drop_nonfinite = false;       // nodes with NaN/inf coordinates are dropped with the shells using them; else an error naming the node
};

struct FeReadResult {
  fe::FeModel model;
  std::vector<std::string> warnings;  // each "file:line:col: what" (missing ENDDATA / *END, repairs made)
};

/// Reads a deck or mesh. Throws ParseError (file:line:col: what was expected) on malformed input,
/// including "no FE data found" for a file without nodes or elements (empty, binary, CR-only line
/// endings), duplicate ids and non-finite coordinates (unless `params` repairs them); throws
/// Error(io_error) when a file cannot be read (not a regular file, too big, ...). Never throws a
/// library exception.
FeReadResult read_fe_file(const std::filesystem::path& path, const FeReadParams& params = {}, Progress& progress = Progress::none());
/// Same as read_fe_file(path).model; warnings are dropped.
fe::FeModel read_fe_model(const std::filesystem::path& path, Progress& progress = Progress::none());
/// Parses deck or mesh bytes already in memory (`name` is used in messages and to resolve INCLUDEs).
FeReadResult parse_fe_text(std::string text, FeFormat format, const std::filesystem::path& name, const FeReadParams& params = {});
fe::FeModel parse_fe_model(std::string text, FeFormat format, const std::filesystem::path& name = "input");
/// Files read for `model` (the main file and every INCLUDEd one), e.g. to refuse writing over one.
std::vector<std::filesystem::path> fe_input_files(const fe::FeModel& model, const std::filesystem::path& path);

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
