// The entries that find the feature lines themselves (fe/features), over the shells relaxed.
#include "tessera/fe/relax/relax.hpp"
#include "tessera/fe/relax/relax_local.hpp"

namespace tessera::fe {

namespace {

// Detects the features of the shells `params` relaxes, then runs the entry that takes them;
// a failed detection is the result's status.
template <class Result, class Params, class Run>
Result with_features(const FeModel& model, const Params& params, Progress& progress, Run run) {
  FeatureParams fp;
  fp.crease_angle = params.crease_angle;
  fp.only_shells = params.only_shells;
  const FeatureResult features = detect_features(model, fp, progress);
  if (!features.status.ok()) {
    Result r;
    r.status = features.status;
    return r;
  }
  return run(features);
}

}  // namespace

RelaxResult relax(const FeModel& model, const RelaxParams& params, Progress& progress) {
  return with_features<RelaxResult>(model, params, progress,
                                    [&](const FeatureResult& f) { return relax(model, f, params, progress); });
}

RelaxLocalResult relax_local(const FeModel& model, const RelaxLocalParams& params, Progress& progress) {
  return with_features<RelaxLocalResult>(model, params, progress,
                                         [&](const FeatureResult& f) { return relax_local(model, f, params, progress); });
}

}  // namespace tessera::fe
