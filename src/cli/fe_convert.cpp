// tessera fe convert IN OUT: any FE deck or mesh format to any other (by extension).
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "tessera/fe/topology/topology.hpp"
#include "tessera/io/fe/fe_io.hpp"

namespace tessera::cli {

void register_fe_convert(CLI::App& fe, CommandContext& ctx) {
  auto* cmd = fe.add_subcommand("convert", "Convert an FE deck or mesh (Nastran, LS-DYNA, Abaqus, OBJ, OFF, PLY, STL)");
  struct Opts {
    std::string in, out, format;
    bool json = false;
  };
  auto opts = std::make_shared<Opts>();
  cmd->add_option("input", opts->in, "input deck or mesh")->required();
  cmd->add_option("output", opts->out, "output file; format from its extension")->required();
  cmd->add_option("--to", opts->format, "output format: nastran, lsdyna, abaqus, obj, off, ply, stl (default: by extension)");
  cmd->add_flag("--json", opts->json, "print a JSON summary on stdout");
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
    const fe::FeModel model = io::read_fe_model(opts->in);
    const io::FeWriteResult written = io::write_fe_model(model, opts->out, to);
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
