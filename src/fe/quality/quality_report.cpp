#include "tessera/fe/quality/quality_report.hpp"

#include <cmath>
#include <limits>

namespace tessera::fe {

Histogram empty_histogram(Metric metric) {
  auto bins = [](double lo, double hi, int n) { return Histogram{lo, hi, std::vector<int>(n, 0), 0, 0}; };
  switch (metric) {
    case Metric::distortion:
    case Metric::aspect:
    case Metric::skew: return bins(0.0, 1.0, 20);
    case Metric::edge_ratio: return bins(1.0, 5.0, 16);
    case Metric::min_angle: return bins(0.0, 90.0, 18);
    case Metric::max_angle: return bins(60.0, 180.0, 24);
    case Metric::warping: return bins(0.0, 90.0, 18);
    case Metric::taper: return bins(0.0, 2.0, 20);
    case Metric::scaled_jacobian: return bins(-1.0, 1.0, 20);
  }
  return bins(0.0, 1.0, 1);
}

bool higher_is_worse(Metric m) {
  return m == Metric::edge_ratio || m == Metric::max_angle || m == Metric::warping || m == Metric::skew ||
         m == Metric::taper;
}

namespace {

struct Accumulator {
  CriterionStats stats;
  double sum = 0;
  bool higher_worse = false;
  double bins_per_unit = 0;  // histogram bins per metric unit

  explicit Accumulator(Metric m) : higher_worse(higher_is_worse(m)) {
    stats.metric = m;
    stats.histogram = empty_histogram(m);
    stats.worst = stats.min = stats.max = stats.mean = std::numeric_limits<double>::quiet_NaN();
    bins_per_unit = double(stats.histogram.counts.size()) / (stats.histogram.hi - stats.histogram.lo);
  }
  void add(double v, std::int32_t shell, bool hard, bool target) {
    CriterionStats& s = stats;
    s.hard_failing_count += hard;  // before the NaN test: non-finite corners fail without a value
    s.target_failing_count += target;
    if (std::isnan(v)) return;
    if (s.element_count == 0) {
      s.min = s.max = s.worst = v;
      s.worst_shell = shell;
    } else {
      s.min = std::min(s.min, v);
      s.max = std::max(s.max, v);
      if (higher_worse ? v > s.worst : v < s.worst) {
        s.worst = v;
        s.worst_shell = shell;
      }
    }
    ++s.element_count;
    sum += v;
    Histogram& h = s.histogram;
    if (v < h.lo) ++h.below;
    else if (v > h.hi) ++h.above;
    else {
      const int n = int(h.counts.size());
      const int bin = int((v - h.lo) * bins_per_unit);
      ++h.counts[std::min(bin, n - 1)];
    }
  }
  // Adds another accumulator of the same metric (a part into the whole model).
  void merge(const Accumulator& o) {
    CriterionStats& s = stats;
    const CriterionStats& t = o.stats;
    s.hard_failing_count += t.hard_failing_count;
    s.target_failing_count += t.target_failing_count;
    if (t.element_count) {
      if (s.element_count == 0) {
        s.min = t.min, s.max = t.max, s.worst = t.worst, s.worst_shell = t.worst_shell;
      } else {
        s.min = std::min(s.min, t.min);
        s.max = std::max(s.max, t.max);
        // On a tie the lower shell index, as one pass over the shells in order would keep.
        if ((higher_worse ? t.worst > s.worst : t.worst < s.worst) || (t.worst == s.worst && t.worst_shell < s.worst_shell))
          s.worst = t.worst, s.worst_shell = t.worst_shell;
      }
    }
    s.element_count += t.element_count;
    sum += o.sum;
    for (std::size_t b = 0; b < s.histogram.counts.size(); ++b) s.histogram.counts[b] += t.histogram.counts[b];
    s.histogram.below += t.histogram.below;
    s.histogram.above += t.histogram.above;
  }
  CriterionStats finish() {
    if (stats.element_count) stats.mean = sum / stats.element_count;
    return stats;
  }
};

struct Group {
  std::vector<Accumulator> acc;
  int shells = 0, quads = 0, trias = 0, hard = 0, target = 0;
  Group() {
    for (Metric m : all_metrics) acc.emplace_back(m);
  }
  void add(const QualityField& f, std::size_t s, bool quad) {
    ++shells;
    (quad ? quads : trias)++;
    hard += f.hard_fail[s] != 0;
    target += f.target_fail[s] != 0;
    for (Metric m : all_metrics)
      acc[int(m)].add(f.values[int(m)][s], std::int32_t(s), f.hard_fail[s] & metric_bit(m),
                      f.target_fail[s] & metric_bit(m));
  }
  void merge(const Group& o) {
    shells += o.shells, quads += o.quads, trias += o.trias, hard += o.hard, target += o.target;
    for (int m = 0; m < metric_count; ++m) acc[m].merge(o.acc[m]);
  }
  std::array<CriterionStats, metric_count> finish() {
    std::array<CriterionStats, metric_count> out;
    for (int m = 0; m < metric_count; ++m) out[m] = acc[m].finish();
    return out;
  }
};

}  // namespace

QualityReport build_quality_report(const FeModel& model, const QualityResult& quality) {
  QualityReport r;
  r.profile = quality.profile;
  const QualityField& f = quality.field;
  Group all;
  std::vector<Group> parts(model.part_count());
  Group no_part;  // shells whose part index is out of range count in the whole model only
  for (std::size_t s = 0; s < f.size(); ++s) {
    const bool quad = model.shell_corner_count(s) == 4;
    const std::int32_t p = model.shell_part(s);
    (p >= 0 && std::size_t(p) < parts.size() ? parts[std::size_t(p)] : no_part).add(f, s, quad);
  }
  // The whole model is the sum of its parts: each shell is added once, not twice.
  for (const Group& g : parts) all.merge(g);
  all.merge(no_part);
  r.shell_count = all.shells;
  r.quad_count = all.quads;
  r.tria_count = all.trias;
  r.hard_failing_element_count = all.hard;
  r.target_failing_element_count = all.target;
  r.criteria = all.finish();
  for (std::size_t p = 0; p < parts.size(); ++p) {
    PartQuality pq;
    pq.part = std::int32_t(p);
    pq.part_id = model.part(p).id;
    pq.name = model.part(p).name;
    pq.shell_count = parts[p].shells;
    pq.quad_count = parts[p].quads;
    pq.tria_count = parts[p].trias;
    pq.hard_failing_element_count = parts[p].hard;
    pq.criteria = parts[p].finish();
    r.parts.push_back(std::move(pq));
  }
  return r;
}

}  // namespace tessera::fe
