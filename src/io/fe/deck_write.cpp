// Helpers shared by the deck writers.
#include "formats.hpp"

namespace tessera::io::fe_detail {

glm::dvec3 local_position(const fe::FeModel& model, std::size_t n) {
  const fe::CoordSystem* cs = model.find_coord_system(model.node_cp(n));
  return cs ? cs->to_local(model.node_position(n)) : model.node_position(n);
}

WritePlan make_write_plan(const fe::FeModel& model) {
  WritePlan plan;
  const auto& src = model.source();
  if (!src) return plan;
  std::int32_t max_origin = -1;
  for (std::size_t s = 0; s < model.shell_count(); ++s) max_origin = std::max(max_origin, model.shell_origin(s));
  std::size_t read_shells = 0;
  for (const auto& s : src->includes)
    if (s.parent < 0) plan.included.emplace_back(s.begin, s.end);
  for (std::size_t i = 0; i < src->records.size(); ++i) {
    const auto& r = src->records[i];
    if (r.kind == fe::RecordKind::shell) read_shells = std::max<std::size_t>(read_shells, r.entity + 1);
    if (r.kind == fe::RecordKind::verbatim || !plan.in_main(r.begin)) continue;
    if (r.kind == fe::RecordKind::node) plan.last_node_record = std::int64_t(i);
    if (r.kind == fe::RecordKind::shell) plan.last_shell_record = std::int64_t(i);
  }
  plan.shell_now.assign(std::max<std::size_t>(read_shells, std::size_t(max_origin + 1)), -1);
  for (std::size_t s = 0; s < model.shell_count(); ++s)
    if (model.shell_origin(s) >= 0) plan.shell_now[model.shell_origin(s)] = std::int32_t(s);
  return plan;
}

}  // namespace tessera::io::fe_detail
