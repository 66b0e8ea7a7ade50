// tessera haptics devices | replay: what hidapi sees (family, caps), and a recorded report stream
// decoded as the SpaceMouse backend reads it. `haptics track` is registered from haptics_track.cpp.
#include <cstdio>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "tessera/core/status.hpp"
#include "tessera/haptics/hid_enumerate.hpp"
#include "tessera/haptics/report_stream.hpp"
#include "tessera/haptics/spacemouse.hpp"

namespace tessera::cli {
namespace {

using nlohmann::json;
namespace h = tessera::haptics;

std::string hex4(unsigned v) {
  char b[8];
  std::snprintf(b, sizeof b, "%04x", v & 0xFFFF);
  return b;
}

json caps_json(const h::DeviceCaps& c) {
  return {{"has_force", c.has_force}, {"has_orientation", c.has_orientation}, {"has_led", c.has_led},
          {"button_count", c.button_count}, {"max_force_n", c.max_force_n},
          {"workspace_min_mm", {c.workspace_min_mm.x, c.workspace_min_mm.y, c.workspace_min_mm.z}},
          {"workspace_max_mm", {c.workspace_max_mm.x, c.workspace_max_mm.y, c.workspace_max_mm.z}}};
}

void list_devices(bool as_json) {
  const auto devices = h::enumerate_hid_devices();
  json out = json::array();
  for (const auto& d : devices) {
    json j = {{"path", d.path}, {"vendor_id", hex4(d.vendor_id)}, {"product_id", hex4(d.product_id)},
              {"usage_page", hex4(d.usage_page)}, {"usage", hex4(d.usage)}, {"interface", d.interface_number},
              {"manufacturer", d.manufacturer}, {"product", d.product}, {"serial", d.serial},
              {"family", d.family ? h::to_string(*d.family) : nullptr}};
    if (d.family) {
      j["caps"] = caps_json(h::default_caps(*d.family));
      if (auto layout = h::spacemouse_layout(d.vendor_id, d.product_id))
        j["report_layout"] = *layout == h::SpaceMouseLayout::split7 ? "7-byte" : "13-byte";
    }
    out.push_back(std::move(j));
  }
  if (as_json) {
    std::cout << out.dump(2) << "\n";
    return;
  }
  if (devices.empty()) std::cout << "no HID devices (or no permission to see them)\n";
  for (const auto& d : devices)
    std::cout << hex4(d.vendor_id) << ":" << hex4(d.product_id) << "  page " << hex4(d.usage_page) << " usage "
              << hex4(d.usage) << "  " << (d.family ? h::to_string(*d.family) : "-") << "  " << d.product << "  "
              << d.path << "\n";
}

json event_json(std::uint64_t t, const char* kind, const glm::ivec3& v) {
  return {{"time_us", t}, {"kind", kind}, {"values", {v.x, v.y, v.z}}};
}

void replay(const std::string& file, const std::string& device, bool as_json) {
  const auto layout = device == "spacemouse13" ? h::SpaceMouseLayout::combined13 : h::SpaceMouseLayout::split7;
  const h::ReportStream stream = h::load_report_stream(file);
  json events = json::array();
  for (const auto& r : stream.reports) {
    const h::SpaceMouseReport d = h::decode_spacemouse_report(r.bytes, layout);
    if (!d.ok()) events.push_back({{"time_us", r.time_us}, {"kind", "fault"}, {"message", d.fault}});
    if (d.has_translation) events.push_back(event_json(r.time_us, "translation", d.translation));
    if (d.has_rotation) events.push_back(event_json(r.time_us, "rotation", d.rotation));
    if (d.has_buttons) events.push_back({{"time_us", r.time_us}, {"kind", "buttons"}, {"values", {d.buttons}}});
  }
  if (as_json) {
    std::cout << events.dump(2) << "\n";
    return;
  }
  for (const auto& e : events) {
    std::cout << e["time_us"].get<std::uint64_t>() << "  " << e["kind"].get<std::string>();
    if (e.contains("message")) std::cout << "  " << e["message"].get<std::string>();
    else
      for (const auto& v : e["values"]) std::cout << "  " << v.dump();
    std::cout << "\n";
  }
}

}  // namespace

void register_haptics_commands(CLI::App& haptics, CommandContext& ctx) {
  auto* devices = haptics.add_subcommand("devices", "List the HID devices hidapi sees, with family and caps");
  auto devices_json = std::make_shared<bool>(false);
  devices->add_flag("--json", *devices_json, "JSON array (empty when there are none)");
  devices->callback([devices_json] { list_devices(*devices_json); });

  auto* rep = haptics.add_subcommand("replay", "Decode a recorded HID report stream (t_us hex bytes per line)");
  struct ReplayArgs {
    std::string file, device = "spacemouse";
    bool json = false;
  };
  auto a = std::make_shared<ReplayArgs>();
  rep->add_option("reports", a->file, "Report stream, e.g. data/hid/spacenavigator_reports.txt")->required()->check(CLI::ExistingFile);
  rep->add_option("--device", a->device, "Report layout: spacemouse (7-byte reports) or spacemouse13 (13-byte)")
      ->check(CLI::IsMember({"spacemouse", "spacemouse13"}));
  rep->add_flag("--json", a->json, "JSON array of events");
  rep->callback([a] { replay(a->file, a->device, a->json); });

  register_haptics_track(haptics, ctx);
}

}  // namespace tessera::cli
