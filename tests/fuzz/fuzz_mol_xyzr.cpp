// libFuzzer target: the xyzr reader, and the reduced surface and SES on what it reads (a few dozen
// spheres at most, anywhere, any radius): degenerate sets (coincident, co-spherical, collinear,
// nested atoms) must give a Status, never a crash, a hang or a NaN in the area.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "tessera/core/status.hpp"
#include "tessera/io/mol/xyzr.hpp"
#include "tessera/mol/surface/reduced_surface.hpp"
#include "tessera/mol/surface/ses.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<glm::dvec4> atoms;
  try {
    atoms = tessera::io::read_xyzr_text(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.xyzr");
  } catch (const tessera::Error&) {
    return 0;
  }
  if (atoms.size() > 48) atoms.resize(48);
  for (auto& a : atoms) {  // keep the geometry to a molecule's scale: the grid is sized by it
    for (int k = 0; k < 3; ++k) a[k] = std::fmod(a[k], 1e3);
    a.w = std::fmod(a.w, 5.0);
  }
  const auto rs = tessera::mol::build_reduced_surface(atoms, {.probe_radius = 1.4, .max_threads = 1});
  if (!rs.status.ok()) return 0;
  const auto ses = tessera::mol::build_ses(rs, {.max_threads = 1});
  if (ses.status.ok() && !std::isfinite(ses.area)) std::abort();
  return 0;
}
