// The entries that find the feature lines themselves (fe/features), over the shells relaxed.
#include "tessera/fe/relax/relax.hpp"
#include "tessera/fe/relax/relax_local.hpp"

namespace tessera::fe {

namespace {

Status features_for(const FeModel& model, double crease_angle, std::span<const std::int32_t> only_shells, Progress& progress,
                    FeatureResult& out) {
  FeatureParams fp;
  fp.crease_angle = crease_angle;
  fp.only_shells = only_shells;
  out = detect_features(model, fp, progress);
  return out.status;
}

}  // namespace

RelaxResult relax(const FeModel& model, const RelaxParams& params, Progress& progress) {
  FeatureResult features;
  if (Status s = features_for(model, params.crease_angle, params.only_shells, progress, features); !s.ok()) {
    RelaxResult r;
    r.status = s;
    return r;
  }
  return relax(model, features, params, progress);
}

RelaxLocalResult relax_local(const FeModel& model, const RelaxLocalParams& params, Progress& progress) {
  FeatureResult features;
  if (Status s = features_for(model, params.crease_angle, params.only_shells, progress, features); !s.ok()) {
    RelaxLocalResult r;
    r.status = s;
    return r;
  }
  return relax_local(model, features, params, progress);
}

}  // namespace tessera::fe
