// The haptics layer: settings, the drawn stylus and contact point, and the stylus's contact when
// no device runs (haptics_layer_servo.cpp has the running side).
#include "tessera/app/layers/haptics_layer.hpp"

#include <cmath>
#include <cstring>

#include "tessera/app/molecule_document.hpp"
#include "tessera/io/params_json.hpp"
#include "tessera/mol/haptics/ses_surface.hpp"
#include "tessera/mol/haptics/sphere_union_surface.hpp"
#include "tessera/mol/selection/selection.hpp"

namespace tessera::app {

using nlohmann::json;

const char* to_string(HapticSurface s) { return s == HapticSurface::vdw ? "vdw" : "ses"; }
const char* to_string(HapticProperty p) {
  switch (p) {
    case HapticProperty::none: return "none";
    case HapticProperty::charge: return "charge";
    case HapticProperty::b_factor: return "b_factor";
    case HapticProperty::per_atom: return "per_atom";
  }
  return "?";
}

HapticsLayer::HapticsLayer(MoleculeDocument& doc) : Layer("haptics"), doc_(doc) {
  // The mouse holds the virtual stylus firmly where it points: a stiffer, damped grip that does not
  // drift after the stylus (haptics track models a relaxed hand instead).
  hand_.follow_time_s = 0.0;
  hand_.hand_stiffness_n_per_mm = 0.2;
  hand_.hand_damping_n_s_per_mm = 0.004;
}

HapticsLayer::~HapticsLayer() { stop(); }

std::string HapticsLayer::label() const {
  return std::string("haptics: ") + haptics::to_string(coupling_.mode) + (running() ? " (running)" : "");
}

json HapticsLayer::settings() const {
  HapticsRepresentation r = rep_;
  r.visible = visible();
  json j = io::write_fields(haptics_representation_fields, r);
  j["type"] = "haptics";
  j["coupling"] = io::write_fields(haptics::haptic_coupling_fields, coupling_);
  j["tracking"] = io::write_fields(mol::haptic_tracking_fields, tracking_);
  j["contact"] = io::write_fields(mol::haptics::haptic_contact_fields, contact_);
  j["charge"] = io::write_fields(mol::haptics::haptic_charge_fields, charge_);
  j["virtual_hand"] = io::write_fields(haptics::virtual_hand_fields, hand_);
  if (stylus_set_ || running()) {
    const glm::dvec3 s = stylus();
    j["stylus"] = {s.x, s.y, s.z};
  }
  return j;
}

void HapticsLayer::apply_settings(const json& j) {
  if (!j.is_object()) throw Error(StatusCode::invalid_input, "session: every representation must be an object");
  HapticsRepresentation r = rep_;
  r.visible = visible();
  auto coupling = coupling_;
  auto tracking = tracking_;
  auto contact = contact_;
  auto charge = charge_;
  auto hand = hand_;
  json flat = j;
  for (const char* k : {"coupling", "tracking", "contact", "charge", "virtual_hand", "stylus"}) flat.erase(k);
  io::read_fields(haptics_representation_fields, flat, r, "session: haptics");
  auto nested = [&](const char* key, auto& table, auto& object) {
    if (!j.contains(key)) return;
    if (!j[key].is_object()) throw Error(StatusCode::invalid_input, std::string("session: haptics: \"") + key + "\" must be an object");
    io::read_fields(table, j[key], object, std::string("session: haptics.") + key);
  };
  nested("coupling", haptics::haptic_coupling_fields, coupling);
  nested("tracking", mol::haptic_tracking_fields, tracking);
  nested("contact", mol::haptics::haptic_contact_fields, contact);
  nested("charge", mol::haptics::haptic_charge_fields, charge);
  nested("virtual_hand", haptics::virtual_hand_fields, hand);
  std::optional<glm::dvec3> stylus;
  if (j.contains("stylus")) {
    const json& s = j["stylus"];
    if (!s.is_array() || s.size() != 3 || !s[0].is_number() || !s[1].is_number() || !s[2].is_number())
      throw Error(StatusCode::invalid_input, "session: haptics: \"stylus\" must be [x, y, z] in Å");
    stylus = glm::dvec3(s[0].get<double>(), s[1].get<double>(), s[2].get<double>());
    if (!std::isfinite(stylus->x + stylus->y + stylus->z))
      throw Error(StatusCode::invalid_input, "session: haptics: \"stylus\" must be finite");
  }
  if (r.selection != "all" && !r.selection.empty()) mol::Selection check(r.selection);  // report bad selections at load
  rep_ = std::move(r);
  coupling_ = coupling;
  tracking_ = tracking;
  contact_ = contact;
  charge_ = charge;
  hand_ = hand;
  if (stylus) {
    stylus_ = *stylus;
    stylus_set_ = true;
  }
  set_visible(rep_.visible);
  touch();
}

std::vector<glm::dvec4> HapticsLayer::touch_atoms(std::vector<std::uint32_t>& index) const {
  const auto& m = doc_.molecule();
  const auto pos = doc_.positions();
  index = doc_.require_selection(rep_.selection.empty() ? "all" : rep_.selection);
  std::vector<glm::dvec4> atoms(index.size());
  for (std::size_t k = 0; k < index.size(); ++k) atoms[k] = glm::dvec4(glm::dvec3(pos[index[k]]), m.radius[index[k]]);
  return atoms;
}

std::uint64_t HapticsLayer::surface_key() const {
  std::uint64_t bits[2];
  std::memcpy(&bits[0], &rep_.probe_radius, 8);
  bits[1] = std::hash<std::string>{}(rep_.selection) ^ (std::uint64_t(rep_.surface) << 1) ^ (std::uint64_t(rep_.property) << 3);
  return combine_revisions(combine_revisions(doc_.revision(), settings_revision()), bits[0] ^ bits[1]);
}

HapticsLayer::ContactInputs HapticsLayer::contact_inputs() const {
  ContactInputs in;
  in.atoms = touch_atoms(in.index);
  in.ses = rep_.surface == HapticSurface::ses;
  in.probe_radius = rep_.probe_radius;
  in.contact = contact_;
  in.contact.proxy_radius = rep_.stylus_radius;  // the proxy is the stylus sphere's centre: it rests on the surface
  in.charge = charge_;
  const auto& m = doc_.molecule();
  const std::size_t n = in.index.size();
  in.elements.resize(n);
  in.charges.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    in.elements[k] = m.element[in.index[k]];
    in.charges[k] = m.charge[in.index[k]];
  }
  if (rep_.property != HapticProperty::none) {
    std::vector<double> values(n, 0.0);
    for (std::size_t k = 0; k < n; ++k) {
      const std::uint32_t i = in.index[k];
      if (rep_.property == HapticProperty::charge) values[k] = m.charge[i];
      else if (rep_.property == HapticProperty::b_factor) values[k] = m.b_factor[i];
      else values[k] = i < doc_.per_atom_values().size() ? doc_.per_atom_values()[i] : 0.0;
    }
    in.law = mol::haptics::PropertyForceLaw(values, rep_.property_lo, rep_.property_hi, rep_.channel, rep_.property_gain);
  }
  return in;
}

std::shared_ptr<mol::haptics::ProxyContact> HapticsLayer::build_contact(const ContactInputs& in) {
  struct Bundle {
    std::unique_ptr<mol::haptics::ContactSurface> surface;
    std::optional<mol::haptics::ProxyContact> contact;
  };
  auto b = std::make_shared<Bundle>();
  if (in.ses) b->surface = std::make_unique<mol::haptics::SesSurface>(in.atoms, in.probe_radius);
  else b->surface = std::make_unique<mol::haptics::SphereUnionSurface>(in.atoms);
  b->contact.emplace(*b->surface, in.contact, in.charge);
  b->contact->set_atom_elements(in.elements);
  b->contact->set_atom_charges(in.charges);
  if (in.law) b->contact->add_property_law(*in.law);
  return std::shared_ptr<mol::haptics::ProxyContact>(b, &*b->contact);
}

void HapticsLayer::headless_contact() {
  const std::uint64_t key = combine_revisions(surface_key(), std::hash<double>{}(stylus_.x + 3.1 * stylus_.y + 7.3 * stylus_.z));
  if (key == headless_key_) return;
  headless_key_ = key;
  headless_contact_ = false;
  headless_proxy_ = stylus_;
  if (!stylus_set_ || coupling_.mode != haptics::HapticMode::feel) return;
  const ContactInputs inputs = contact_inputs();
  const std::vector<std::uint32_t>& index = inputs.index;
  auto solver = build_contact(inputs);
  // Bring the proxy in from outside along the line from the molecule's centre, as a hand would
  // approach: the solver moves from where it was, so it stops on the near side.
  const Bounds b = doc_.bounds();
  glm::dvec3 dir = stylus_ - (b.empty() ? glm::dvec3(0.0) : b.center());
  dir = glm::length(dir) > 1e-9 ? glm::normalize(dir) : glm::dvec3(0, 0, 1);
  const glm::dvec3 start = stylus_ + dir * (glm::length(b.size()) + 10.0);
  solver->reset(start);
  mol::haptics::ContactSample cs;
  const int steps = 400;
  for (int i = 1; i <= steps + 50; ++i) cs = solver->step(start + (stylus_ - start) * std::min(1.0, double(i) / steps));
  headless_proxy_ = cs.proxy;
  headless_normal_ = cs.normal;
  headless_contact_ = cs.in_contact;
  status_.contact_atom = cs.atom < index.size() ? index[cs.atom] : mol::haptics::no_atom;
  status_.in_contact = cs.in_contact;
  status_.proxy = cs.proxy;
  status_.normal = cs.normal;
  status_.stylus = stylus_;
}

void HapticsLayer::set_stylus(const glm::dvec3& scene) {
  if (running() && virtual_) {
    virtual_->set_hand(map_.to_device(scene));
    return;
  }
  stylus_ = scene;
  stylus_set_ = true;
  touch();
}

void HapticsLayer::set_button(bool down) {
  if (virtual_) virtual_->set_buttons(down ? 1u : 0u);
}

std::uint64_t HapticsLayer::source_revision() const { return combine_revisions(doc_.revision(), revision_); }

void HapticsLayer::build(LayerBatches& out) {
  if (!running()) headless_contact();
  const glm::dvec3 o = doc_.origin();
  const glm::dvec3 stylus = running() ? status_.stylus : stylus_;
  if (!running() && !stylus_set_) return;  // nothing placed yet
  SphereData s;
  s.origin = o;
  // In contact the stylus is drawn where the surface holds it (the proxy: a sphere resting on the
  // surface), with the contact point where it touches; the device itself is inside, out of view.
  const bool contact = running() ? status_.in_contact : headless_contact_;
  const glm::dvec3 proxy = running() ? status_.proxy : headless_proxy_;
  const glm::dvec3 normal = running() ? status_.normal : headless_normal_;
  s.center_radius.push_back(glm::vec4(glm::vec3((contact ? proxy : stylus) - o), float(rep_.stylus_radius)));
  s.colors.push_back(rep_.stylus_color);
  if (contact) {
    const glm::dvec3 touch = proxy - normal * rep_.stylus_radius;
    s.center_radius.push_back(glm::vec4(glm::vec3(touch - o), float(0.75 * rep_.stylus_radius)));
    s.colors.push_back(rep_.contact_color);
  }
  if (running() && status_.grabbed) {
    LineData l;
    l.origin = o;
    l.add(glm::vec3(stylus - o), glm::vec3(status_.target - o), rep_.contact_color, 2.0f);
    out.lines.push_back(std::move(l));
    s.center_radius.push_back(glm::vec4(glm::vec3(status_.target - o), float(0.3 * rep_.stylus_radius)));
    s.colors.push_back(rep_.contact_color);
  }
  out.spheres.push_back(std::move(s));
}

}  // namespace tessera::app
