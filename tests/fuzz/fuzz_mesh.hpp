#pragma once
// One libFuzzer body for the mesh readers: parse; when that succeeds the model must be consistent
// (every corner a valid node). Any exception other than tessera::Error, a sanitizer report or a
// timeout is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "tessera/io/fe/fe_io.hpp"

inline int fuzz_mesh(const std::uint8_t* data, std::size_t size, tessera::io::FeFormat format, const char* name) {
  using namespace tessera;
  try {
    const auto r = io::parse_fe_text(std::string(reinterpret_cast<const char*>(data), size), format, name);
    for (std::size_t s = 0; s < r.model.shell_count(); ++s)
      for (int k = 0; k < r.model.shell_corner_count(s); ++k)
        if (r.model.shell_corners(s)[k] < 0 || std::size_t(r.model.shell_corners(s)[k]) >= r.model.node_count()) __builtin_trap();
  } catch (const Error&) {
  }
  return 0;
}
