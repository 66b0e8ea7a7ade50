#include "io/traj/frame_index.hpp"

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <sstream>

#include "io/traj/binary_file.hpp"
#include "tessera/io/atomic_file.hpp"

namespace tessera::io::traj {
namespace {

constexpr char kMagic[8] = {'T', 'S', 'R', 'I', 'D', 'X', '0', '1'};

template <class T>
void put(std::ostream& os, const T& v) {
  os.write(reinterpret_cast<const char*>(&v), sizeof v);
}
template <class T>
bool get(std::istream& is, T& v) {
  return bool(is.read(reinterpret_cast<char*>(&v), sizeof v));
}

}  // namespace

std::filesystem::path index_cache_path(const BinaryFile& file, const std::filesystem::path& dir,
                                       const char* format_tag) {
  std::filesystem::path base = dir;
  if (base.empty()) {
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) base = xdg;
    else if (const char* home = std::getenv("HOME"); home && *home) base = std::filesystem::path(home) / ".cache";
    else return {};
    base /= "tessera/traj-index";
  }
  std::error_code ec;
  auto abs = std::filesystem::absolute(file.path(), ec);
  std::size_t h = std::hash<std::string>{}((ec ? file.path() : abs).string());
  std::ostringstream name;
  name << file.name() << '.' << std::hex << h << '.' << format_tag << ".tessera-index";
  return base / name.str();
}

std::optional<FrameIndex> load_index(const std::filesystem::path& cache, const BinaryFile& file) {
  if (cache.empty()) return std::nullopt;
  std::ifstream is(cache, std::ios::binary);
  if (!is) return std::nullopt;
  char magic[8];
  std::uint64_t size = 0, frames = 0, msg_len = 0;
  std::int64_t mtime = 0;
  std::uint8_t damaged = 0;
  FrameIndex index;
  if (!is.read(magic, 8) || std::memcmp(magic, kMagic, 8) != 0) return std::nullopt;
  if (!get(is, size) || !get(is, mtime) || size != file.size() || mtime != file.mtime_ns()) return std::nullopt;
  if (!get(is, index.atom_count) || !get(is, frames) || frames > size) return std::nullopt;
  index.offsets.resize(frames + 1);
  if (!is.read(reinterpret_cast<char*>(index.offsets.data()), std::streamsize(8 * (frames + 1)))) return std::nullopt;
  std::uint64_t bad_frame = 0;
  if (!get(is, damaged) || !get(is, bad_frame) || !get(is, index.damage.byte_offset) || !get(is, msg_len) ||
      msg_len > 65536)
    return std::nullopt;
  index.damage.damaged = damaged != 0;
  index.damage.first_bad_frame = bad_frame;
  index.damage.message.resize(msg_len);
  if (msg_len && !is.read(index.damage.message.data(), std::streamsize(msg_len))) return std::nullopt;
  for (std::size_t i = 0; i < frames; ++i)
    if (index.offsets[i] > index.offsets[i + 1] || index.offsets[i + 1] > size) return std::nullopt;
  return index;
}

void save_index(const std::filesystem::path& cache, const BinaryFile& file, const FrameIndex& index) {
  if (cache.empty()) return;
  try {
    std::filesystem::create_directories(cache.parent_path());
    write_file_atomic(cache, [&](std::ostream& os) {
      os.write(kMagic, 8);
      put(os, file.size());
      put(os, file.mtime_ns());
      put(os, index.atom_count);
      put(os, std::uint64_t(index.frame_count()));
      os.write(reinterpret_cast<const char*>(index.offsets.data()), std::streamsize(8 * index.offsets.size()));
      put(os, std::uint8_t(index.damage.damaged));
      put(os, std::uint64_t(index.damage.first_bad_frame));
      put(os, index.damage.byte_offset);
      put(os, std::uint64_t(index.damage.message.size()));
      os.write(index.damage.message.data(), std::streamsize(index.damage.message.size()));
    });
  } catch (...) {
    // A cache we cannot write costs one more scan next time, nothing else.
  }
}

}  // namespace tessera::io::traj
