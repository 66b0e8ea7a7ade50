// Writing a deck that INCLUDEs other files back as the same set of files: the main file keeps its
// include statements, each included file gets its own text, and a file whose text did not change
// is not touched (its bytes and mtime stay).
#include <algorithm>
#include <map>
#include <system_error>

#include "formats.hpp"
#include "tessera/io/atomic_file.hpp"

namespace tessera::io::fe_detail {

std::vector<DeckFile> split_deck_files(const fe::DeckSource& src, const std::string& out, const std::vector<std::uint64_t>& record_out,
                                       const std::vector<bool>& inlined) {
  // A text offset maps to the output offset of the first record at or after it; records never
  // straddle a file edge once adopt_includes has cut them, so this is exact.
  auto out_pos = [&](std::uint64_t text_offset) {
    auto it = std::lower_bound(src.records.begin(), src.records.end(), text_offset,
                               [](const fe::SourceRecord& r, std::uint64_t o) { return r.begin < o; });
    return record_out[std::size_t(it - src.records.begin())];
  };
  struct Event {
    std::uint64_t pos;
    bool open;
    std::int32_t span;
  };
  std::vector<Event> events;
  for (std::size_t k = 0; k < src.includes.size(); ++k) {
    events.push_back({out_pos(src.includes[k].begin), true, std::int32_t(k)});
    events.push_back({out_pos(src.includes[k].end), false, std::int32_t(k)});
  }
  // At one position: closes before opens; opens parent first, closes child first.
  std::stable_sort(events.begin(), events.end(), [](const Event& a, const Event& b) {
    if (a.pos != b.pos) return a.pos < b.pos;
    if (a.open != b.open) return !a.open;
    return a.open ? a.span < b.span : a.span > b.span;
  });
  std::vector<DeckFile> files(src.includes.size() + 1);
  files[0].span = -1;
  for (std::size_t k = 0; k < src.includes.size(); ++k) files[k + 1].span = std::int32_t(k);
  std::vector<std::size_t> stack{0};
  std::uint64_t cursor = 0;
  for (const Event& e : events) {
    files[stack.back()].text.append(out, cursor, e.pos - cursor);
    cursor = e.pos;
    if (e.open) {
      if (inlined[std::size_t(e.span)]) {
        stack.push_back(stack.back());
      } else {
        files[stack.back()].text += src.includes[std::size_t(e.span)].statement;
        stack.push_back(std::size_t(e.span) + 1);
      }
    } else if (stack.size() > 1) {
      stack.pop_back();
    }
  }
  files[stack.back()].text.append(out, cursor, std::string::npos);
  for (std::size_t k = 0; k < src.includes.size(); ++k) {
    const auto& s = src.includes[k];
    auto& t = files[k + 1].text;
    if (s.added_newline && t.size() == s.original_size + 1 && t.back() == '\n') t.pop_back();
  }
  return files;
}

namespace {

bool same_content(const std::filesystem::path& p, const std::string& text) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(p, ec) || std::filesystem::file_size(p, ec) != text.size()) return false;
  try {
    return read_whole_file(p) == text;
  } catch (const Error&) {
    return false;
  }
}

bool same_file(const std::filesystem::path& a, const std::filesystem::path& b) {
  std::error_code ea, eb;
  const auto ca = std::filesystem::weakly_canonical(a, ea), cb = std::filesystem::weakly_canonical(b, eb);
  if (ea || eb) return std::filesystem::absolute(a, ea).lexically_normal() == std::filesystem::absolute(b, eb).lexically_normal();
  return ca == cb;
}

}  // namespace

FeWriteResult write_deck_files(const fe::FeModel& model, const std::filesystem::path& path,
                               std::string (*writer)(const fe::FeModel&, std::vector<std::uint64_t>*)) {
  FeWriteResult result;
  const auto& src = *model.source();
  std::vector<std::uint64_t> record_out;
  const std::string out = writer(model, &record_out);
  const std::size_t n = src.includes.size();
  const bool in_place = !src.path.empty() && same_file(path, src.path);
  std::vector<bool> inlined(n, false);
  std::vector<std::filesystem::path> target(n);
  for (std::size_t k = 0; k < n; ++k) {  // parents come first
    const auto& s = src.includes[k];
    std::filesystem::path p(s.name);
    if (p.is_relative()) p = (s.parent < 0 ? path.parent_path() : target[std::size_t(s.parent)].parent_path()) / p;
    target[k] = p;
  }
  // Decide which included files cannot be written as files of their own: an absolute path outside
  // an in-place save (writing there would change a file of the original deck), or a second
  // inclusion of one file whose two copies now differ.
  for (std::size_t pass = 0; pass <= n; ++pass) {  // each pass that changes something inlines one more
    const auto files = split_deck_files(src, out, record_out, inlined);
    bool changed = false;
    std::map<std::filesystem::path, std::string> seen;
    for (std::size_t k = 0; k < n; ++k) {
      if (inlined[k]) continue;
      const auto& text = files[k + 1].text;
      const bool absolute = std::filesystem::path(src.includes[k].name).is_absolute();
      auto [it, fresh] = seen.emplace(target[k].lexically_normal(), text);
      if ((!fresh && it->second != text) || (absolute && !in_place && !same_content(target[k], text))) {
        inlined[k] = true;
        changed = true;
      }
    }
    // A statement moved into another file would resolve against that file's folder: what an
    // inlined file includes is inlined with it.
    for (std::size_t k = 0; k < n; ++k)
      if (src.includes[k].parent >= 0 && inlined[std::size_t(src.includes[k].parent)]) inlined[k] = true;
    if (!changed) break;
  }
  const auto files = split_deck_files(src, out, record_out, inlined);
  // Children before parents, the main file last: a reader never sees a statement whose file is
  // not written yet.
  for (std::size_t k = n; k-- > 0;) {
    if (inlined[k]) { result.inlined.push_back(target[k]); continue; }
    if (same_content(target[k], files[k + 1].text)) { result.unchanged.push_back(target[k]); continue; }
    std::error_code ec;
    std::filesystem::create_directories(target[k].parent_path(), ec);
    write_file_atomic(target[k], files[k + 1].text);
    result.written.push_back(target[k]);
  }
  write_file_atomic(path, files[0].text);
  result.written.push_back(path);
  return result;
}

}  // namespace tessera::io::fe_detail
