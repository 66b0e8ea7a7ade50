#include "tessera/app/process_group.hpp"

namespace tessera::cli {
namespace {
ProcessGroup* g_group = nullptr;  // set once by main before any command runs
}  // namespace

ProcessGroup* process_group() { return g_group; }
void set_process_group(ProcessGroup* group) { g_group = group; }

}  // namespace tessera::cli
