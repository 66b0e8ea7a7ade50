// The pathlines layer: settings, the extraction job and its hand-over, smoothing and clustering
// on demand (pathlines_layer_build.cpp turns them into tubes and spheres).
#include "tessera/app/layers/pathlines_layer.hpp"

#include <chrono>
#include <cstring>
#include <thread>

#include "tessera/app/molecule_document.hpp"
#include "tessera/io/atomic_file.hpp"
#include "tessera/io/params_json.hpp"
#include "tessera/mol/solvent/pathline_smoothing.hpp"
#include "tessera/mol/solvent/roi.hpp"
#include "tessera/mol/traj/read_ahead.hpp"

namespace tessera::app {

using nlohmann::json;

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

mol::Roi parse(const std::string& spec) {
  return mol::parse_roi(spec, [](const std::string& path) { return io::read_file(path); });
}

// Frames as the player shows them (make-whole, alignment), so the paths sit where the drawn
// protein is. The cell is not rotated with an alignment: unwrapping then works on the aligned
// positions (docs/pathlines.md).
class TransformedReader final : public mol::TrajectoryReader {
 public:
  TransformedReader(std::unique_ptr<mol::TrajectoryReader> inner, std::function<void(mol::Frame&)> transform)
      : inner_(std::move(inner)), transform_(std::move(transform)) {
    damage_ = inner_->damage();
  }
  std::size_t frame_count() const override { return inner_->frame_count(); }
  std::size_t atom_count() const override { return inner_->atom_count(); }
  const char* format() const override { return inner_->format(); }
  void read_frame(std::size_t i, mol::Frame& out) override {
    inner_->read_frame(i, out);
    if (transform_) transform_(out);
  }

 private:
  std::unique_ptr<mol::TrajectoryReader> inner_;
  std::function<void(mol::Frame&)> transform_;
};

}  // namespace

/// One extraction in flight: everything it reads was copied on the UI thread, and it shares
/// nothing with the layer but this record (a removed layer leaves it to finish alone).
struct PathlinesLayer::Task {
  std::shared_ptr<const mol::Molecule> molecule;
  std::unique_ptr<mol::TrajectoryReader> reader;
  std::optional<mol::Roi> roi;
  mol::PathlineParams params;
  std::string key;
  std::shared_ptr<const mol::PathlineResult> result;  // written by the job before `done`
  double ms = 0.0;
  std::atomic<bool> done{false};
};

PathlinesLayer::PathlinesLayer(MoleculeDocument& doc) : Layer("pathlines"), doc_(doc) {}

PathlinesLayer::~PathlinesLayer() { cancel_extraction(); }

std::string PathlinesLayer::label() const {
  std::string s = "pathlines: ";
  s.append(rep_.roi.empty() ? "no ROI" : rep_.roi);
  if (extracting()) s.append(" (extracting)");
  return s;
}

json PathlinesLayer::settings() const {
  PathlinesRepresentation r = rep_;
  r.visible = visible();
  json j = io::write_fields(pathlines_representation_fields, r);
  io::write_fields(mol::pathline_fields, extract_params_, j);
  io::write_fields(mol::pathline_cluster_fields, cluster_params_, j);
  j["type"] = "pathlines";
  return j;
}

void PathlinesLayer::apply_settings(const json& j) {
  if (!j.is_object()) throw Error(StatusCode::invalid_input, "session: every representation must be an object");
  PathlinesRepresentation r = rep_;
  r.visible = visible();
  mol::PathlineParams p = extract_params_;
  mol::PathlineClusterParams c = cluster_params_;
  io::read_fields(pathlines_representation_fields, j, r, "session: pathlines");
  io::read_fields(mol::pathline_fields, j, p, "session: pathlines");
  io::read_fields(mol::pathline_cluster_fields, j, c, "session: pathlines");  // all read before any is kept
  if (!r.roi.empty()) {
    try {
      (void)parse(r.roi);
    } catch (const Error& e) {
      std::string m = "session: pathlines: \"roi\": ";
      m.append(e.what());
      throw Error(StatusCode::invalid_input, m);
    }
  }
  rep_ = std::move(r);
  extract_params_ = p;
  cluster_params_ = c;
  set_visible(rep_.visible);
  if (!rep_.roi.empty() && extraction_stale()) request_extraction();
  touch();
}

void PathlinesLayer::set_roi(const std::string& spec) {
  if (!spec.empty()) (void)parse(spec);  // throws with what was expected
  rep_.roi = spec;
  touch();
}

std::string PathlinesLayer::extraction_key() const {
  json k = io::write_fields(mol::pathline_fields, extract_params_);
  k["roi"] = rep_.roi;
  return k.dump();
}

bool PathlinesLayer::extraction_stale() const { return extraction_key() != result_key_; }

PathlineExtractionJob PathlinesLayer::take_extraction_work() {
  requested_ = false;
  const TrajectoryPlayer* player = doc_.player();
  if (!player) throw Error(StatusCode::invalid_input, "pathlines need a trajectory (attach one to the structure)");
  if (rep_.roi.empty()) throw Error(StatusCode::invalid_input, "pathlines: no region of interest set");
  auto task = std::make_shared<Task>();
  task->molecule = doc_.shared_molecule();
  task->roi = parse(rep_.roi);
  task->params = extract_params_;
  task->key = extraction_key();
  // Decoding is most of the pass: a reader per core, read ahead (as `tessera mol pathlines`).
  const unsigned threads = std::max(1u, std::min(4u, std::thread::hardware_concurrency()));
  std::vector<std::unique_ptr<mol::TrajectoryReader>> readers;
  for (unsigned t = 0; t < threads; ++t) readers.push_back(player->open_reader());
  std::unique_ptr<mol::TrajectoryReader> reader;
  if (threads > 1) reader = std::make_unique<mol::ReadAheadReader>(std::move(readers), 4 * threads);
  else reader = std::move(readers.front());
  if (player->frame_transform()) reader = std::make_unique<TransformedReader>(std::move(reader), player->frame_transform());
  task->reader = std::move(reader);
  task_ = task;
  PathlineExtractionJob job;
  job.done = [task](const Status& s) {
    if (!task->result && s.code == StatusCode::cancelled) {  // cancelled while queued: the work never ran
      auto r = std::make_shared<mol::PathlineResult>();
      r->status = s;
      task->result = std::move(r);
    }
    task->done.store(true, std::memory_order_release);
  };
  job.work = [task](Progress& progress) {
    struct Done {  // whatever happens, the layer may take the task back
      Task& t;
      ~Done() { t.done.store(true, std::memory_order_release); }
    } done{*task};
    progress.set_stage("pathlines");
    const auto t0 = Clock::now();
    auto r = std::make_shared<mol::PathlineResult>(
        mol::extract_pathlines(*task->molecule, *task->reader, *task->roi, task->params, progress));
    task->ms = ms_since(t0);
    task->reader.reset();
    const bool cancelled = r->status.code == StatusCode::cancelled;
    task->result = std::move(r);
    if (cancelled) throw Cancelled();
  };
  return job;
}

void PathlinesLayer::set_job(JobRunner* runner, int id) {
  runner_ = runner;
  job_ = id;
}

std::optional<JobInfo> PathlinesLayer::job_info() const {
  if (!runner_ || !job_ || !task_) return std::nullopt;
  for (const JobInfo& j : runner_->jobs())
    if (j.id == job_) return j;
  return std::nullopt;
}

void PathlinesLayer::cancel_extraction() {
  if (runner_ && job_ && task_) runner_->cancel(job_);
}

bool PathlinesLayer::poll_extraction() {
  if (!task_ || !task_->done.load(std::memory_order_acquire)) return false;
  auto task = std::move(task_);
  task_.reset();
  job_ = 0;
  if (!task->result) {  // it threw before a result (a reader that failed to open a frame index)
    stats_.status = Status::error(StatusCode::internal, "pathlines: the extraction ended without a result");
    return false;
  }
  if (task->result->status.code == StatusCode::cancelled) {
    stats_.status = task->result->status;
    return false;
  }
  adopt(task->result, task->ms, task->key);
  return true;
}

void PathlinesLayer::extract_now(Progress& progress) {
  auto job = take_extraction_work();
  try {
    job.work(progress);
  } catch (const Cancelled&) {
  }
  poll_extraction();
}

void PathlinesLayer::adopt(std::shared_ptr<const mol::PathlineResult> result, double ms, std::string key) {
  result_ = std::move(result);
  result_key_ = std::move(key);
  ++result_serial_;
  paths_.clear();
  for (const auto& m : result_->molecules)
    for (const auto& v : m.visits) paths_.push_back(&v);
  stats_.frames = result_->frames;
  stats_.path_count = result_->path_count;
  stats_.molecule_count = result_->molecule_count;
  stats_.entries = result_->entries;
  stats_.exits = result_->exits;
  stats_.mean_residence_ps = result_->mean_residence_ps;
  stats_.extract_ms = ms;
  stats_.status = result_->status;
  stats_.warnings = result_->warnings;
  ++stats_.extractions;
}

const mol::PathlineClusterResult& PathlinesLayer::require_clusters() {
  json k = io::write_fields(mol::pathline_cluster_fields, cluster_params_);
  k["paths"] = result_serial_;
  const std::string key = k.dump();
  if (key == clusters_key_) return clusters_;
  clusters_key_ = key;
  std::vector<mol::PathlineInput> in;
  in.reserve(paths_.size());
  for (const mol::Pathline* p : paths_) in.push_back({.positions = p->positions, .first_frame = p->path_first_frame});
  const double dt = result_ && result_->frame_dt_ps > 0 ? result_->frame_dt_ps : 1.0;  // one frame: no speeds to speak of
  const auto t0 = Clock::now();
  clusters_ = mol::cluster_pathlines(in, dt, cluster_params_);
  stats_.cluster_ms = ms_since(t0);
  ++stats_.clusterings;
  stats_.slow_clusters = stats_.helper_clusters = 0;
  for (const auto& c : clusters_.clusters) ++(c.helper ? stats_.helper_clusters : stats_.slow_clusters);
  stats_.edges = clusters_.edges.size();
  stats_.straightened_edges = 0;
  for (const auto& e : clusters_.edges) stats_.straightened_edges += !plausible_bezier(e.bezier);
  stats_.dropped_edges = clusters_.dropped_edges;
  return clusters_;
}

const std::vector<std::vector<glm::vec3>>& PathlinesLayer::require_smoothed() {
  const std::string key = std::to_string(result_serial_) + "/" + std::to_string(cluster_params_.smooth_half_width);
  if (key == smoothed_key_) return smoothed_;
  smoothed_key_ = key;
  const auto t0 = Clock::now();
  smoothed_.assign(paths_.size(), {});
  std::vector<glm::dvec3> d;
  for (std::size_t k = 0; k < paths_.size(); ++k) {
    const auto& p = paths_[k]->positions;
    d.assign(p.begin(), p.end());
    const auto s = mol::smooth_pathline(d, cluster_params_.smooth_half_width);
    smoothed_[k].assign(s.begin(), s.end());
  }
  stats_.smooth_ms = ms_since(t0);
  return smoothed_;
}

void PathlinesLayer::advance_animation(double dt_s) {
  if (rep_.ramp_fps <= 0 || !rep_.color_direction || !visible() || paths_.empty()) return;
  ramp_offset_frames_ += dt_s * rep_.ramp_fps;
  if (ramp_offset_frames_ > 1e6) ramp_offset_frames_ = 0;  // the ramp repeats: only its fraction counts
  ++animation_revision_;
}

std::uint64_t PathlinesLayer::source_revision() const {
  const glm::dvec3 o = doc_.origin();
  std::uint64_t bits[3];
  std::memcpy(bits, &o, sizeof bits);
  const std::uint64_t own = combine_revisions(result_serial_, animation_revision_);
  return combine_revisions(combine_revisions(own, bits[0]), bits[1] ^ (bits[2] << 1));
}

}  // namespace tessera::app
