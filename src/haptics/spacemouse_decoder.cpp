// 3Dconnexion report layouts: ID 1 = translation x,y,z, ID 2 = rotation x,y,z (int16 LE each,
// ±350); 13-byte devices send both in one ID 1 report; ID 3 = button bitmask.
#include "tessera/haptics/spacemouse.hpp"

namespace tessera::haptics {
namespace {

int le16(std::span<const std::uint8_t> b, std::size_t at) {
  return std::int16_t(std::uint16_t(b[at] | (b[at + 1] << 8)));
}

glm::ivec3 axes(std::span<const std::uint8_t> b, std::size_t at) { return {le16(b, at), le16(b, at + 2), le16(b, at + 4)}; }

std::string length_fault(int id, std::size_t got, const char* expected) {
  return "report " + std::to_string(id) + ": " + std::to_string(got) + " bytes, expected " + expected;
}

}  // namespace

SpaceMouseReport decode_spacemouse_report(std::span<const std::uint8_t> bytes, SpaceMouseLayout layout) {
  SpaceMouseReport r;
  if (bytes.empty()) {
    r.fault = "empty report";
    return r;
  }
  const int id = bytes[0];
  const std::size_t n = bytes.size();
  const bool combined = layout == SpaceMouseLayout::combined13;
  if (id == 1 && combined) {
    if (n != 13) return r.fault = length_fault(id, n, "13 (ID, translation, rotation)"), r;
    r.has_translation = r.has_rotation = true;
    r.translation = axes(bytes, 1);
    r.rotation = axes(bytes, 7);
  } else if (id == 1 || (id == 2 && !combined)) {
    if (n != 7) return r.fault = length_fault(id, n, id == 1 ? "7 (ID, translation x y z)" : "7 (ID, rotation x y z)"), r;
    (id == 1 ? r.has_translation : r.has_rotation) = true;
    (id == 1 ? r.translation : r.rotation) = axes(bytes, 1);
  } else if (id == 3) {
    // Button reports are 2..N bytes depending on the model; the first 32 buttons are kept.
    if (n < 2 || n > 13) return r.fault = length_fault(id, n, "2 to 13 (ID, button bitmask)"), r;
    r.has_buttons = true;
    for (std::size_t i = 1; i < n && i <= 4; ++i) r.buttons |= std::uint32_t(bytes[i]) << (8 * (i - 1));
  } else {
    r.fault = "unknown report ID " + std::to_string(id) + " (" + std::to_string(n) + " bytes), expected " +
              (combined ? "1 or 3" : "1, 2 or 3");
  }
  return r;
}

}  // namespace tessera::haptics
