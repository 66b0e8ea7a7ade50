// tessera params [--markdown] / tessera params TABLE [--FIELD VALUE ...]: the field tables of the
// program. Without a table, their names (or all of them as the Markdown of docs/parameters.md);
// with one, the session JSON of its defaults with the given flags applied — the same binding the
// subcommands use, so a script can see what a flag does to the parameters.
#include <cstdio>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "param_options.hpp"
#include "tessera/app/param_tables.hpp"
#include "tessera/io/params_json.hpp"

namespace tessera::cli {

void register_params_command(CLI::App& app, CommandContext& ctx) {
  auto* cmd = app.add_subcommand("params", "Parameter tables: names, defaults, ranges, units (see docs/parameters.md)");
  auto markdown = std::make_shared<bool>(false);
  cmd->add_flag("--markdown", *markdown, "Print every table as Markdown (the generated part of docs/parameters.md)");
  cmd->callback([cmd, markdown, &ctx] {
    if (!cmd->get_subcommands().empty()) return;
    if (*markdown) {
      std::cout << app::param_tables_markdown();
    } else {
      for (const FieldList* t : app::all_param_tables()) std::printf("%-22s %s\n", t->name().c_str(), t->title().c_str());
    }
    ctx.exit_code = 0;
  });
  for (const FieldList* table : app::all_param_tables()) {
    auto object = table->make_default();
    auto* sub = cmd->add_subcommand(table->name(), table->title() + ": print its session JSON after the flags");
    add_field_options(*sub, *table, object.get());
    sub->callback([table, object, &ctx] {
      nlohmann::json j = nlohmann::json::object();
      io::write_fields(*table, object.get(), j);
      std::cout << j.dump(2) << "\n";
      ctx.exit_code = 0;
    });
  }
}

}  // namespace tessera::cli
