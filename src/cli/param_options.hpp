#pragma once
// A field table (core/params.hpp) as CLI11 options of a subcommand: `--key-with-dashes VALUE` per
// field, parsed and range-checked by the table (a bad value is a usage error naming the flag),
// `--help` showing the meaning, unit, range and the struct's default.
#include <CLI/CLI.hpp>
#include <string>

#include "tessera/core/params.hpp"

namespace tessera::cli {

/// "--reference-frame" for key "reference_frame".
std::string cli_flag(const FieldInfo& field);

/// Options write straight into `object`, which must outlive the parse.
void add_field_options(CLI::App& command, const FieldList& table, void* object);

template <class S>
void add_field_options(CLI::App& command, const FieldTable<S>& table, S& object) {
  add_field_options(command, static_cast<const FieldList&>(table), &object);
}

}  // namespace tessera::cli
