#pragma once
// What a reader keeps of the original deck so a writer can reproduce every card it did not touch
// byte for byte (thesis §2.1.2: the FE model is edited and written back to the solver deck).
#include <cstdint>
#include <string>
#include <vector>

namespace tessera::fe {

enum class DeckFormat : std::uint8_t { none, nastran, lsdyna, abaqus };

/// One card (Nastran), one data line (LS-DYNA, Abaqus) or a run of untouched text.
enum class RecordKind : std::uint8_t {
  verbatim,  // kept as is: comments, case control, materials, loads, solids, unknown cards...
  node,      // a GRID / *NODE line / Abaqus node line; `entity` = node index at read time
  shell,     // a shell element card or line; `entity` = shell index at read time
};

struct SourceRecord {
  std::uint64_t begin = 0;   // byte offset into DeckSource::text
  std::uint32_t length = 0;  // bytes, including the trailing newline(s) and continuation lines
  RecordKind kind = RecordKind::verbatim;
  std::int32_t entity = -1;  // node or shell index at read time, -1 for verbatim
  std::uint8_t style = 0;    // layout of the line for regeneration (LS-DYNA: 0 I8, 1 I10 '%', 2 long '+', 3 comma)
};

/// Where an INCLUDEd file's text lies in DeckSource::text, so a writer can put it back into its own
/// file and the include statement back into the including one.
struct IncludeSpan {
  std::uint64_t begin = 0, end = 0;  // [begin, end) of DeckSource::text
  std::int32_t parent = -1;          // enclosing span, -1 = the main file
  std::string statement;             // the include line(s) as they stood, newline included
  std::string name;                  // the file name as written (relative to the including file)
  std::string source;                // the file it was read from
  std::uint64_t original_size = 0;   // bytes of that file
  bool added_newline = false;        // it lacked a final newline and the reader added one
};

/// The whole deck as read (INCLUDEd files inlined in place of the INCLUDE statement) and the
/// records that cover it in order. Shared read-only between copies of a model.
struct DeckSource {
  DeckFormat format = DeckFormat::none;
  std::string text;
  std::vector<SourceRecord> records;
  std::vector<IncludeSpan> includes;  // in statement order; a parent before its children
  std::string path;                   // the main file as read ("" when parsed from memory)
  bool large_field = false;  // Nastran: GRIDs were mostly large field (new GRIDs follow suit)
  bool long_format = false;  // LS-DYNA: long (20 wide) fields
};

}  // namespace tessera::fe
