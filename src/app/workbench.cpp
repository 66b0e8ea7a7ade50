#include "tessera/app/workbench.hpp"

#include <algorithm>

#include "tessera/app/dti_document.hpp"
#include "tessera/app/molecule_document.hpp"
#include "tessera/core/status.hpp"
#include "tessera/io/dti/dti_formats.hpp"
#include "tessera/io/session_file.hpp"
#include "tessera/io/traj/open_trajectory.hpp"

namespace tessera::app {

namespace fs = std::filesystem;
using nlohmann::json;

const char* to_string(WorkspaceKind w) { return w == WorkspaceKind::fe ? "fe" : "mol"; }

Workbench::Workbench() = default;
Workbench::~Workbench() { jobs.cancel_all(); }

Document& Workbench::open(const fs::path& path, std::optional<WorkspaceKind> into) {
  if (is_trajectory_file(path)) return attach_trajectory(path);
  if (io::dti::is_track_file(path)) return attach_tracks(path);
  return add_document(open_document(path), into);
}

Document& Workbench::add_document(std::unique_ptr<Document> doc, std::optional<WorkspaceKind> into) {
  // DTI volumes share the molecular viewer (docs/dti.md: world mm, impostor passes).
  const bool molecule = std::string(doc->kind()) == "molecule" || std::string(doc->kind()) == "dti";
  WorkspaceKind ws = into ? *into : (molecule ? WorkspaceKind::mol : WorkspaceKind::fe);
  if (ws == WorkspaceKind::fe && molecule)
    throw Error(StatusCode::invalid_input, doc->path.string() + ": structures and tensor volumes open in the molecular workspace");
  auto& w = workspace(ws);
  w.documents.push_back(std::move(doc));
  w.current = w.documents.size() - 1;
  active_ = ws;
  fit_view();  // a second file is framed with the first
  const fs::path abs = w.documents.back()->path;
  recent_files.erase(std::remove(recent_files.begin(), recent_files.end(), abs), recent_files.end());
  recent_files.insert(recent_files.begin(), abs);
  if (recent_files.size() > 10) recent_files.resize(10);
  log.info("opened " + abs.string() + ": " + w.documents.back()->summary());
  return *w.documents.back();
}

void Workbench::close(WorkspaceKind ws, std::size_t index) {
  auto& w = workspace(ws);
  if (index >= w.documents.size()) return;
  // Jobs may hold the document (RMSF, quality): stop them before it goes.
  jobs.cancel_all();
  jobs.wait_all();
  w.documents.erase(w.documents.begin() + std::ptrdiff_t(index));
  if (w.current > index || w.current >= w.documents.size()) w.current = w.current > 0 ? w.current - 1 : 0;
}

Document* Workbench::active_document() {
  auto& w = active();
  if (w.documents.empty()) return nullptr;
  return w.documents[std::min(w.current, w.documents.size() - 1)].get();
}

void Workbench::set_current(WorkspaceKind ws, std::size_t index) {
  auto& w = workspace(ws);
  if (index < w.documents.size()) w.current = index;
}

void Workbench::set_active(WorkspaceKind k) {
  active_ = k;
  if (!active().camera_fitted && !active().documents.empty()) fit_view();
}

// [SECTION] trajectories

TrajectoryFit Workbench::trajectory_fit(std::size_t atom_count) {
  TrajectoryFit fit;
  fit.atom_count = atom_count;
  std::string others;
  const auto& docs = mol_.documents;
  for (std::size_t i = 0; i < docs.size(); ++i) {
    auto* m = dynamic_cast<MoleculeDocument*>(docs[i].get());
    if (!m) continue;
    if (m->molecule().atom_count() == atom_count) fit.molecules.push_back(i);
    else others += (others.empty() ? "" : ", ") + m->path.filename().string() + ": " + std::to_string(m->molecule().atom_count());
  }
  if (fit.molecules.empty())
    fit.message = "trajectory has " + std::to_string(atom_count) + " atoms; " +
                  (others.empty() ? std::string("no structure is open (open its structure first)")
                                  : "no open structure has that many (" + others + ")");
  return fit;
}

MoleculeDocument& Workbench::attach_trajectory(const fs::path& path, MoleculeDocument* target) {
  return attach_trajectory(path, io::open_trajectory(path), target);
}

MoleculeDocument& Workbench::attach_trajectory(const fs::path& path, std::unique_ptr<mol::TrajectoryReader> reader,
                                               MoleculeDocument* target) {
  const std::size_t atoms = reader->atom_count();
  std::size_t index = 0;
  if (target) {
    auto it = std::find_if(mol_.documents.begin(), mol_.documents.end(), [&](auto& d) { return d.get() == target; });
    if (it == mol_.documents.end()) throw Error(StatusCode::invalid_input, path.string() + ": the structure to attach it to was closed");
    index = std::size_t(it - mol_.documents.begin());
    if (target->molecule().atom_count() != atoms)
      throw Error(StatusCode::invalid_input, path.string() + ": trajectory has " + std::to_string(atoms) + " atoms, " +
                                                 target->path.filename().string() + " " + std::to_string(target->molecule().atom_count()));
  } else {
    auto fit = trajectory_fit(atoms);
    if (fit.molecules.empty()) throw Error(StatusCode::invalid_input, path.string() + ": " + fit.message);
    index = std::find(fit.molecules.begin(), fit.molecules.end(), mol_.current) != fit.molecules.end() ? mol_.current : fit.molecules.front();
    target = static_cast<MoleculeDocument*>(mol_.documents[index].get());
  }
  const std::size_t frames = reader->frame_count();
  target->attach_trajectory(path, std::move(reader));
  mol_.current = index;
  set_active(WorkspaceKind::mol);
  log.info(path.string() + ": " + std::to_string(frames) + " frames, attached to " + target->path.filename().string());
  return *target;
}

DtiDocument& Workbench::attach_tracks(const fs::path& path) { return attach_tracks(path, read_tracks(path)); }

DtiDocument& Workbench::attach_tracks(const fs::path& path, dti::Tracks tracks) {
  auto& docs = mol_.documents;
  DtiDocument* target = mol_.current < docs.size() ? dynamic_cast<DtiDocument*>(docs[mol_.current].get()) : nullptr;
  for (std::size_t i = 0; !target && i < docs.size(); ++i) target = dynamic_cast<DtiDocument*>(docs[i].get());
  if (!target) throw Error(StatusCode::invalid_input, path.string() + ": tracks; open their tensor volume (or DWI) first, then attach them");
  target->attach_tracks(path, std::move(tracks));
  set_active(WorkspaceKind::mol);
  log.info(path.string() + ": " + std::to_string(target->tracks()->track_count()) + " tracks, attached to " + target->path.filename().string());
  return *target;
}

Bounds Workbench::bounds() const { return bounds(active_); }

Bounds Workbench::bounds(WorkspaceKind k) const {
  Bounds b;
  for (const auto& d : workspace(k).documents)
    if (d->visible) b.add(d->bounds());
  return b;
}

void Workbench::fit_view() {
  Camera& c = camera();
  const double fov = c.fov_y_deg;
  c.fit(bounds());
  c.fov_y_deg = fov;
  active().camera_fitted = true;
}

void Workbench::render(const render::Renderer& renderer, const render::Framebuffer& target) {
  // Near/far follow the scene even when the session fixed the camera.
  Bounds b = bounds();
  Camera& cam = camera();
  if (!b.empty()) cam.scene_radius = std::max(b.radius(), glm::length(cam.target - b.center()) + b.radius());
  auto frame = renderer.begin(target, cam, background);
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
constexpr const char* kPathKeys[] = {"trajectory", "reference", "tracks"};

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
  cam.update(camera_json(camera()));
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
    if (ws->camera_fitted) w["camera"] = camera_json(ws->camera);  // the top-level camera is the active one's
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
  const WorkspaceKind active_kind = active == "mol" ? WorkspaceKind::mol : WorkspaceKind::fe;
  // The top-level camera is the active workspace's; the other keeps its own when saved with one.
  for (Workspace* ws : {&fe, &mol}) {
    const char* key = to_string(ws->kind);
    const json* c = ws->kind == active_kind ? (s.contains("camera") && s["camera"].is_object() ? &s["camera"] : nullptr)
                    : s.contains(key) && s[key].contains("camera") && s[key]["camera"].is_object() ? &s[key]["camera"] : nullptr;
    if (c) apply_camera(ws->camera, *c);
    ws->camera_fitted = c != nullptr;
  }
  const bool has_cam = s.contains("camera") && s["camera"].is_object();
  jobs.cancel_all();
  fe_ = std::move(fe);
  mol_ = std::move(mol);
  active_ = active_kind;
  if (s.contains("viewport")) {
    viewport_width = s["viewport"].value("width", viewport_width);
    viewport_height = s["viewport"].value("height", viewport_height);
  }
  if (s.contains("background")) {
    auto b = s["background"].get<std::vector<int>>();
    if (b.size() >= 3) background = pack_rgba(std::uint8_t(b[0]), std::uint8_t(b[1]), std::uint8_t(b[2]));
  }
  // A camera with "fit": true (or none at all) frames the scene from the stored direction.
  if (!has_cam || s["camera"].value("fit", false)) fit_view();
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
