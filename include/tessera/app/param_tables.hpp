#pragma once
// Every field table of the program in one list: `tessera params` prints them, the docs table
// (docs/parameters.md) is generated from them, and the parameter round-trip test walks them.
#include <span>

#include "tessera/core/params.hpp"

namespace tessera::app {

std::span<const FieldList* const> all_param_tables();
const FieldList* find_param_table(std::string_view name);

/// docs/parameters.md between its generated-table markers: one section per table.
std::string param_tables_markdown();

}  // namespace tessera::app
