#pragma once
// Which files the dti readers open, for the app's open dialog and drag-and-drop. Sniffs the
// header (never throws, reads no data).
#include <filesystem>

namespace tessera::io::dti {

/// .nrrd/.nhdr with a 3D-(masked-)symmetric-matrix axis, or .nii/.nii.gz with dim[5] = 6.
bool is_tensor_file(const std::filesystem::path& path);
/// .trk or .trx by name (the readers check the content).
bool is_track_file(const std::filesystem::path& path);
/// A tensor volume or a track file.
bool is_dti_file(const std::filesystem::path& path);

}  // namespace tessera::io::dti
