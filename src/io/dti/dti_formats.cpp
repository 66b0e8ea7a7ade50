#include "tessera/io/dti/dti_formats.hpp"

#include "io/dti/dti_common.hpp"
#include "io/dti/nifti_file.hpp"
#include "io/dti/nrrd_file.hpp"

namespace tessera::io::dti {

bool is_tensor_file(const std::filesystem::path& path) {
  const std::string s = dti_detail::format_suffix(path);
  if (s == ".nrrd" || s == ".nhdr") {
    bool tensor = false;
    return dti_detail::looks_like_nrrd(path, &tensor) && tensor;
  }
  if (s == ".nii" || s == ".nii.gz") {
    std::array<std::int64_t, 8> d{};
    return dti_detail::looks_like_nifti(path, &d) && d[0] == 5 && d[5] == 6;
  }
  return false;
}

bool is_track_file(const std::filesystem::path& path) {
  const std::string s = dti_detail::format_suffix(path);
  return s == ".trk" || s == ".trx";
}

bool is_dti_file(const std::filesystem::path& path) { return is_track_file(path) || is_tensor_file(path); }

}  // namespace tessera::io::dti
