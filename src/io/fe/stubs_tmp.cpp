// Temporary: formats not implemented yet say so.
#include "formats.hpp"
namespace tessera::io::fe_detail {
namespace { [[noreturn]] void todo(const char* what) { throw Error(StatusCode::unsupported, std::string(what) + " is not implemented yet"); } }
std::string lsdyna_include(std::string_view, std::string_view, bool&) { return {}; }
std::string abaqus_include(std::string_view, std::string_view, bool&) { return {}; }
fe::FeModel read_lsdyna(DeckText) { todo("LS-DYNA reading"); }
fe::FeModel read_abaqus(DeckText) { todo("Abaqus reading"); }
fe::FeModel read_openmesh(const std::filesystem::path&, FeFormat) { todo("mesh reading"); }
std::string write_lsdyna(const fe::FeModel&) { todo("LS-DYNA writing"); }
std::string write_abaqus(const fe::FeModel&) { todo("Abaqus writing"); }
void write_openmesh(const fe::FeModel&, const std::filesystem::path&, FeFormat) { todo("mesh writing"); }
}
