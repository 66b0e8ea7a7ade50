#include "tessera/app/atom_representation.hpp"

namespace tessera::app {

const char* to_string(AtomStyle s) {
  switch (s) {
    case AtomStyle::spacefill: return "spacefill";
    case AtomStyle::sas: return "sas";
    case AtomStyle::stick: return "stick";
    case AtomStyle::ball_and_stick: return "ball_and_stick";
    case AtomStyle::lines: return "lines";
  }
  return "spacefill";
}

}  // namespace tessera::app
