// tessera fe convert IN OUT: any FE deck or mesh format to any other (by extension).
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "tessera/fe/topology/topology.hpp"
#include "tessera/io/atomic_file.hpp"
#include "tessera/io/fe/fe_io.hpp"
#include "tessera/io/input_file.hpp"

namespace tessera::cli {

void register_fe_convert(CLI::App& fe, CommandContext& ctx) {
  auto* cmd = fe.add_subcommand("convert", "Convert an FE deck or mesh (Nastran, LS-DYNA, Abaqus, OBJ, OFF, PLY, STL)");
  struct Opts {
    std::string in, out, format;
    bool json = false, renumber = false, drop_nonfinite = false;
  };
  auto opts = std::make_shared<Opts>();
  cmd->add_option("input", opts->in, "input deck or mesh")->required();
  cmd->add_option("output", opts->out, "output file; format from its extension")->required();
  cmd->add_option("--to", opts->format, "output format: nastran, lsdyna, abaqus, obj, off, ply, stl (default: by extension)");
  cmd->add_flag("--json", opts->json, "print a JSON summary on stdout");
  cmd->add_flag("--renumber-duplicates", opts->renumber, "give repeated node/element ids new ids instead of failing (the deck is then generated)");
  cmd->add_flag("--drop-nonfinite", opts->drop_nonfinite, "drop nodes with NaN/inf coordinates and the shells using them instead of failing");
  cmd->callback([opts, &ctx] {
    io::FeFormat to = io::FeFormat::unknown;
    if (!opts->format.empty()) {
      for (auto f : {io::FeFormat::nastran, io::FeFormat::lsdyna, io::FeFormat::abaqus, io::FeFormat::obj, io::FeFormat::off,
                     io::FeFormat::ply, io::FeFormat::stl})
        if (opts->format == io::to_string(f)) to = f;
      if (to == io::FeFormat::unknown) {
        std::cerr << "fe convert: unknown format \"" << opts->format << "\"\n";
        ctx.exit_code = 2;
        return;
      }
    } else if (io::fe_format_from_extension(opts->out) == io::FeFormat::unknown) {
      std::cerr << "fe convert: cannot tell the output format from \"" << opts->out << "\" (use --to)\n";
      ctx.exit_code = 2;
      return;
    }
    io::FeReadResult read;
    io::FeWriteResult written;
    try {
      read = io::read_fe_file(opts->in, {.renumber_duplicates = opts->renumber, .drop_nonfinite = opts->drop_nonfinite});
      for (const auto& w : read.warnings) std::cerr << "tessera: warning: " << w << "\n";
      io::refuse_overwriting_input(opts->out, io::fe_input_files(read.model, opts->in));
      written = io::write_fe_model(read.model, opts->out, to);
    } catch (...) {
      std::cerr << "tessera: error: " << io::user_message(std::current_exception(), opts->in) << "\n";
      ctx.exit_code = 1;
      return;
    }
    const fe::FeModel& model = read.model;
    auto names = [](const std::vector<std::filesystem::path>& v) {
      std::vector<std::string> s;
      for (const auto& p : v) s.push_back(p.string());
      return s;
    };
    if (opts->json) {
      nlohmann::json j{{"input", opts->in}, {"output", opts->out}, {"nodes", model.node_count()},
                       {"shells", model.shell_count()}, {"parts", model.part_count()}, {"written", names(written.written)},
                       {"unchanged", names(written.unchanged)}, {"inlined", names(written.inlined)}};
      std::cout << j.dump(2) << "\n";
    } else {
      std::cout << model.node_count() << " nodes, " << model.shell_count() << " shells, " << model.part_count() << " parts -> "
                << opts->out << "\n";
      if (written.written.size() > 1) std::cout << "  with " << written.written.size() - 1 << " included file(s) written beside it\n";
    }
    for (const auto& p : written.inlined)
      std::cerr << "fe convert: warning: " << p.string() << " is included by absolute path and was not overwritten; its text is inlined\n";
    ctx.exit_code = 0;
  });
}

}  // namespace tessera::cli
