#pragma once
// Solvent pathlines of a molecule with a trajectory (thesis §3.6.2, docs/pathlines.md "In the
// workbench"). Extraction (mol::extract_pathlines: one pass over the whole trajectory on a reader
// of the layer's own) is the only slow step: it runs as a job, driven once per frame by
// update_pathlines (gui), or synchronously in build() where nothing drives jobs (headless renders,
// tests). Smoothing and clustering are fast and run synchronously whenever their parameters move.
// Direct mode draws every kept path as a tube (Fig. 3.28), clustered mode the clusters and the
// weighted Bézier edges between them (Figs. 3.30–3.32) over the smoothed paths.
#include <array>
#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tessera/app/layer.hpp"
#include "tessera/app/pathlines_representation.hpp"
#include "tessera/core/job_runner.hpp"
#include "tessera/core/progress.hpp"
#include "tessera/core/status.hpp"
#include "tessera/mol/solvent/pathline_clusters.hpp"
#include "tessera/mol/solvent/pathlines.hpp"

namespace tessera::app {

class MoleculeDocument;

/// An extraction ready for JobRunner::submit: the work (any thread) and its completion (which
/// also answers a job cancelled before it started).
struct PathlineExtractionJob {
  JobRunner::Work work;
  JobRunner::Done done;
};

/// What the last extraction, smoothing and clustering gave, for the panel and tests.
struct PathlinesStats {
  std::size_t frames = 0, path_count = 0, molecule_count = 0, entries = 0, exits = 0;
  double mean_residence_ps = 0.0;
  double extract_ms = 0.0;        // the last extraction's pass, wall clock (on its job thread)
  std::size_t extractions = 0;    // extractions adopted (tests: re-clustering does not re-extract)
  std::size_t slow_clusters = 0, helper_clusters = 0, edges = 0, dropped_edges = 0;
  double cluster_ms = 0.0;        // the last re-clustering (smoothing included), wall clock
  double smooth_ms = 0.0;         // the last smoothing of direct mode
  std::size_t clusterings = 0;    // runs of cluster_pathlines
  std::size_t straightened_edges = 0;  // edges whose fitted curve failed plausible_bezier, drawn straight
  Status status;                  // of the last extraction (or why it could not start)
  std::vector<std::string> warnings;
};

/// False for a curve with non-finite control points or inner ones far beyond its ends (more than
/// 4 chords + 4 Å): the layer draws those edges straight and counts them (PathlinesStats).
bool plausible_bezier(const std::array<glm::dvec3, 4>& bezier);

class PathlinesLayer final : public Layer {
 public:
  explicit PathlinesLayer(MoleculeDocument& doc);
  ~PathlinesLayer() override;
  std::string label() const override;
  /// The keys of the three tables (representation, pathlines, pathline_clusters), flat.
  nlohmann::json settings() const override;
  void apply_settings(const nlohmann::json& s) override;  // a new ROI or extraction key asks for an extraction

  PathlinesRepresentation& representation() { return rep_; }
  const PathlinesRepresentation& representation() const { return rep_; }
  mol::PathlineParams& extraction_params() { return extract_params_; }
  mol::PathlineClusterParams& cluster_params() { return cluster_params_; }

  // ---- extraction (the job) ----
  /// Parses `spec` (mol::parse_roi) and keeps it; throws Error naming what is wrong, the old ROI kept.
  void set_roi(const std::string& spec);
  /// Asks for an extraction with the ROI and extraction parameters as they are now.
  void request_extraction() { requested_ = true; }
  bool extraction_requested() const { return requested_; }
  /// True when the ROI or extraction parameters differ from those of the paths held.
  bool extraction_stale() const;
  /// Takes the request: the work to run on a job thread (a reader of its own, the player's frame
  /// transform). Throws Error when it cannot start (no trajectory, no ROI, a bad ROI).
  PathlineExtractionJob take_extraction_work();
  /// The job running that work, so the panel shows its progress and can cancel it.
  void set_job(JobRunner* runner, int id);
  bool extracting() const { return task_ != nullptr; }
  std::optional<JobInfo> job_info() const;
  void cancel_extraction();
  /// UI thread: adopts a finished extraction (true when new paths came; a cancelled one keeps the old).
  bool poll_extraction();
  /// The whole extraction now, on this thread.
  void extract_now(Progress& progress = Progress::none());

  /// Null before the first extraction.
  const mol::PathlineResult* pathlines() const { return result_.get(); }
  /// Every kept visit of every molecule, in molecule order (what is drawn, one tube each).
  const std::vector<const mol::Pathline*>& paths() const { return paths_; }
  /// The clustering for the parameters as they are now (run again only when they moved).
  const mol::PathlineClusterResult& require_clusters();
  /// Direct mode's paths, smoothed with cluster_params().smooth_half_width.
  const std::vector<std::vector<glm::vec3>>& require_smoothed();
  const PathlinesStats& stats() const { return stats_; }

  /// Moves the direction ramp on by dt_s seconds at representation().ramp_fps.
  void advance_animation(double dt_s);
  double animation_frames() const { return ramp_offset_frames_; }

 protected:
  std::uint64_t source_revision() const override;
  void build(LayerBatches& out) override;

 private:
  struct Task;
  std::string extraction_key() const;
  void adopt(std::shared_ptr<const mol::PathlineResult> result, double ms, std::string key);
  void add_tubes(LayerBatches& out, const std::vector<std::vector<glm::vec3>>& paths, float radius) const;
  void add_clusters(LayerBatches& out, const mol::PathlineClusterResult& c) const;

  MoleculeDocument& doc_;
  PathlinesRepresentation rep_;
  mol::PathlineParams extract_params_;
  mol::PathlineClusterParams cluster_params_;
  bool requested_ = false;
  std::shared_ptr<Task> task_;                      // the extraction in flight
  JobRunner* runner_ = nullptr;
  int job_ = 0;
  std::shared_ptr<const mol::PathlineResult> result_;
  std::string result_key_;                          // extraction_key() of result_
  std::uint64_t result_serial_ = 0;
  std::vector<const mol::Pathline*> paths_;
  mol::PathlineClusterResult clusters_;
  std::string clusters_key_;                        // result serial + cluster parameters of clusters_
  std::vector<std::vector<glm::vec3>> smoothed_;
  std::string smoothed_key_;
  double ramp_offset_frames_ = 0.0;
  std::uint64_t animation_revision_ = 0;
  PathlinesStats stats_;
};

}  // namespace tessera::app
