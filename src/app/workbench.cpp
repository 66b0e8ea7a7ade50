#include "tessera/app/workbench.hpp"

#include <algorithm>

#include "tessera/core/status.hpp"
#include "tessera/io/session_file.hpp"

namespace tessera::app {

namespace fs = std::filesystem;
using nlohmann::json;

const char* to_string(WorkspaceKind w) { return w == WorkspaceKind::fe ? "fe" : "mol"; }

Workbench::Workbench() = default;
Workbench::~Workbench() { jobs.cancel_all(); }

Document& Workbench::open(const fs::path& path, std::optional<WorkspaceKind> into) {
  auto doc = open_document(path);
  WorkspaceKind ws = into ? *into : (std::string(doc->kind()) == "molecule" ? WorkspaceKind::mol : WorkspaceKind::fe);
  if (ws == WorkspaceKind::fe && std::string(doc->kind()) == "molecule")
    throw Error(StatusCode::invalid_input, path.string() + ": structures open in the molecular workspace");
  auto& list = workspace(ws).documents;
  list.push_back(std::move(doc));
  active_ = ws;
  auto abs = fs::absolute(path);
  recent_files.erase(std::remove(recent_files.begin(), recent_files.end(), abs), recent_files.end());
  recent_files.insert(recent_files.begin(), abs);
  if (recent_files.size() > 10) recent_files.resize(10);
  log.info("opened " + path.string() + ": " + list.back()->summary());
  return *list.back();
}

void Workbench::close(WorkspaceKind ws, std::size_t index) {
  auto& list = workspace(ws).documents;
  if (index >= list.size()) return;
  // Jobs may hold the document (RMSF, quality): stop them before it goes.
  jobs.cancel_all();
  jobs.wait_all();
  list.erase(list.begin() + std::ptrdiff_t(index));
}

Bounds Workbench::bounds() const {
  Bounds b;
  const Workspace& ws = active_ == WorkspaceKind::fe ? fe_ : mol_;
  for (const auto& d : ws.documents)
    if (d->visible) b.add(d->bounds());
  return b;
}

void Workbench::fit_view() { camera.fit(bounds()); }

void Workbench::render(const render::Renderer& renderer, const render::Framebuffer& target) {
  // Near/far follow the scene even when the session fixed the camera.
  Bounds b = bounds();
  if (!b.empty()) camera.scene_radius = std::max(b.radius(), glm::length(camera.target - b.center()) + b.radius());
  auto frame = renderer.begin(target, camera, background);
  for (auto& d : active().documents) d->draw(renderer, frame);
}

void Workbench::release_gpu() {
  for (auto* ws : {&fe_, &mol_})
    for (auto& d : ws->documents) d->release_gpu();
}

// [SECTION] session

namespace {

json camera_json(const Camera& c) {
  return {{"target", {c.target.x, c.target.y, c.target.z}},
          {"distance", c.distance},
          {"rotation", {c.rotation.w, c.rotation.x, c.rotation.y, c.rotation.z}},
          {"fov_y_deg", c.fov_y_deg},
          {"projection", c.projection == Projection::orthographic ? "orthographic" : "perspective"}};
}

void apply_camera(Camera& c, const json& j) {
  auto vec = [&](const char* key, std::size_t n) {
    if (!j.contains(key)) return std::vector<double>{};
    auto v = j.at(key).get<std::vector<double>>();
    if (v.size() != n) throw Error(StatusCode::invalid_input, std::string("session: camera \"") + key + "\" needs " + std::to_string(n) + " numbers");
    return v;
  };
  if (auto t = vec("target", 3); !t.empty()) c.target = {t[0], t[1], t[2]};
  if (auto q = vec("rotation", 4); !q.empty()) c.rotation = glm::normalize(glm::dquat(q[0], q[1], q[2], q[3]));
  c.distance = j.value("distance", c.distance);
  c.fov_y_deg = j.value("fov_y_deg", c.fov_y_deg);
  std::string p = j.value("projection", "perspective");
  if (p != "perspective" && p != "orthographic")
    throw Error(StatusCode::invalid_input, "session: camera \"projection\" must be perspective or orthographic");
  c.projection = p == "orthographic" ? Projection::orthographic : Projection::perspective;
  if (j.contains("view")) {
    std::string v = j["view"];
    static const std::pair<const char*, StandardView> views[] = {
        {"front", StandardView::front}, {"back", StandardView::back}, {"left", StandardView::left}, {"right", StandardView::right},
        {"top", StandardView::top}, {"bottom", StandardView::bottom}, {"iso", StandardView::iso}};
    auto it = std::find_if(std::begin(views), std::end(views), [&](auto& e) { return v == e.first; });
    if (it == std::end(views)) throw Error(StatusCode::invalid_input, "session: unknown camera view \"" + v + "\"");
    c.set_view(it->second);
  }
}

// Document settings that hold file paths (written relative to the session file).
constexpr const char* kPathKeys[] = {"trajectory"};

std::string relative_path(const fs::path& p, const fs::path& base) {
  std::error_code ec;
  auto rel = fs::relative(p, base, ec);
  return (ec || rel.empty() ? p : rel).generic_string();
}

}  // namespace

json Workbench::session_json(const fs::path& dir) const {
  json s = loaded_;
  s["workspace"] = to_string(active_);
  s["viewport"] = {{"width", viewport_width}, {"height", viewport_height}};
  json cam = s.contains("camera") && s["camera"].is_object() ? s["camera"] : json::object();
  cam.erase("view");   // the rotation now says it
  cam.erase("fit");
  cam.update(camera_json(camera));
  s["camera"] = cam;
  s["background"] = {red(background), green(background), blue(background)};
  for (const Workspace* ws : {&fe_, &mol_}) {
    json docs = json::array();
    for (const auto& d : ws->documents) {
      json e = d->extra;  // unknown keys of this entry survive
      e["path"] = relative_path(d->path, dir);
      e["kind"] = d->kind();
      e["visible"] = d->visible;
      e.update(d->settings());
      for (const char* key : kPathKeys)
        if (e.contains(key) && e[key].is_string()) e[key] = relative_path(e[key].get<std::string>(), dir);
      docs.push_back(e);
    }
    json w = s.contains(to_string(ws->kind)) && s[to_string(ws->kind)].is_object() ? s[to_string(ws->kind)] : json::object();
    w["documents"] = docs;
    s[to_string(ws->kind)] = w;
  }
  return s;
}

void Workbench::apply_session_json(const json& s, const fs::path& dir) {
  // Build everything first so a bad entry leaves the current state untouched.
  Workspace fe{WorkspaceKind::fe, {}}, mol{WorkspaceKind::mol, {}};
  for (Workspace* ws : {&fe, &mol}) {
    const char* key = to_string(ws->kind);
    if (!s.contains(key)) continue;
    const json& w = s[key];
    if (!w.is_object() || (w.contains("documents") && !w["documents"].is_array()))
      throw Error(StatusCode::invalid_input, std::string("session: \"") + key + "\" must be an object with a \"documents\" array");
    for (const json& e : w.value("documents", json::array())) {
      if (!e.is_object() || !e.contains("path") || !e["path"].is_string())
        throw Error(StatusCode::invalid_input, std::string("session: every ") + key + " document needs a \"path\" string");
      fs::path p = e["path"].get<std::string>();
      if (p.is_relative()) p = dir / p;
      auto doc = open_document(p);
      doc->extra = e;
      doc->visible = e.value("visible", true);
      json settings = e;
      for (const char* key : kPathKeys)  // paths in settings are relative to the session too
        if (settings.contains(key) && settings[key].is_string() && fs::path(settings[key].get<std::string>()).is_relative())
          settings[key] = (dir / settings[key].get<std::string>()).string();
      doc->apply_settings(settings);
      ws->documents.push_back(std::move(doc));
    }
  }
  std::string active = s.value("workspace", "fe");
  if (active != "fe" && active != "mol") throw Error(StatusCode::invalid_input, "session: \"workspace\" must be \"fe\" or \"mol\"");
  Camera cam;
  const bool has_cam = s.contains("camera") && s["camera"].is_object();
  if (has_cam) apply_camera(cam, s["camera"]);
  jobs.cancel_all();
  fe_ = std::move(fe);
  mol_ = std::move(mol);
  active_ = active == "mol" ? WorkspaceKind::mol : WorkspaceKind::fe;
  camera = cam;
  if (s.contains("viewport")) {
    viewport_width = s["viewport"].value("width", viewport_width);
    viewport_height = s["viewport"].value("height", viewport_height);
  }
  if (s.contains("background")) {
    auto b = s["background"].get<std::vector<int>>();
    if (b.size() >= 3) background = pack_rgba(std::uint8_t(b[0]), std::uint8_t(b[1]), std::uint8_t(b[2]));
  }
  // A camera with "fit": true (or none at all) frames the scene from the stored direction.
  if (!has_cam || s["camera"].value("fit", false)) {
    double fov = camera.fov_y_deg;
    camera.fit(bounds());
    camera.fov_y_deg = fov;
  }
  undo.clear();
  loaded_ = s;
}

void Workbench::load_session(const fs::path& path) {
  json s = io::read_session_file(path);
  try {
    apply_session_json(s, fs::absolute(path).parent_path());
  } catch (const json::exception& e) {
    throw Error(StatusCode::invalid_input, path.string() + ": " + e.what());
  } catch (const ParseError&) {
    throw;
  } catch (const Error& e) {
    std::string m = e.what();
    throw Error(e.code(), m.rfind(path.string(), 0) == 0 ? m : path.string() + ": " + m);
  }
  session_path = path;
}

void Workbench::save_session(const fs::path& path) {
  io::write_session_file(path, session_json(fs::absolute(path).parent_path()));
  session_path = path;
  log.info("saved session " + path.string());
}

}  // namespace tessera::app
