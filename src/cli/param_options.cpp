#include "param_options.hpp"

#include "tessera/core/status.hpp"

namespace tessera::cli {
namespace {

const char* type_name(FieldKind kind) {
  switch (kind) {
    case FieldKind::flag: return "BOOL";
    case FieldKind::integer: return "INT";
    case FieldKind::real: return "NUMBER";
    case FieldKind::text: return "TEXT";
    case FieldKind::choice: return "NAME";
    case FieldKind::color: return "COLOUR";
    case FieldKind::optional_real: return "NUMBER|none";
    case FieldKind::integer_list: return "INT,...";
  }
  return "VALUE";
}

}  // namespace

std::string cli_flag(const FieldInfo& f) {
  std::string s = "--";
  for (const char* c = f.key; *c; ++c) s += *c == '_' ? '-' : *c;
  return s;
}

void add_field_options(CLI::App& command, const FieldList& table, void* object) {
  for (const FieldInfo& field : table.fields()) {
    const FieldInfo* f = &field;  // tables are static: the pointer outlives the parse
    const bool alias_is_flag = f->cli_alias && f->kind == FieldKind::flag;
    std::string names = cli_flag(*f);
    if (f->cli_alias && !alias_is_flag) names += std::string(",") + f->cli_alias;
    std::string help = f->help;
    if (*f->unit) help += std::string(" [") + f->unit + "]";
    if (const std::string r = describe_range(*f); !r.empty()) help += " (" + r + ")";
    CLI::Option* opt = command.add_option_function<std::string>(
        names,
        [f, object](const std::string& text) {
          try {
            FieldValue v = parse_value(*f, text);
            check_value(*f, v);
            f->set(object, v);
          } catch (const Error& e) {
            throw CLI::ValidationError(cli_flag(*f), e.what());
          }
        },
        help);
    opt->type_name(type_name(f->kind));
    opt->default_str(format_value(*f, table.default_value(*f)));
    if (alias_is_flag) {
      const bool negate = f->cli_alias[0] == '!';
      const std::string flag = negate ? f->cli_alias + 1 : f->cli_alias;
      command.add_flag_callback(flag, [f, object, negate] { f->set(object, FieldValue(!negate)); },
                                "same as " + cli_flag(*f) + (negate ? " false" : " true"));
    }
  }
}

}  // namespace tessera::cli
