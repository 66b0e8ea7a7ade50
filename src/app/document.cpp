#include "tessera/app/document.hpp"

#include <algorithm>
#include <cctype>

#include "tessera/app/dti_document.hpp"
#include "tessera/app/dti_loading.hpp"
#include "tessera/app/mesh_document.hpp"
#include "tessera/app/molecule_document.hpp"
#include "tessera/core/status.hpp"
#include "tessera/io/fe/fe_io.hpp"
#include "tessera/io/mol/structure.hpp"

namespace tessera::app {

void Document::draw(const render::Renderer& renderer, const render::FrameView& frame) {
  if (visible) layers().draw(renderer, frame);
}

void Document::release_gpu() { layers().release_gpu(); }

bool is_structure_file(const std::filesystem::path& p) {
  return io::structure_format_from_path(p) != io::StructureFormat::unknown;
}

bool is_mesh_file(const std::filesystem::path& p) { return io::fe_format_from_extension(p) != io::FeFormat::unknown; }

bool is_trajectory_file(const std::filesystem::path& p) {
  auto ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".xtc" || ext == ".dcd" || ext == ".trr";
}

std::unique_ptr<Document> open_document(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) throw Error(StatusCode::io_error, path.string() + ": no such file");
  std::unique_ptr<Document> doc;
  if (is_tensor_or_dwi_file(path)) {
    doc = std::make_unique<DtiDocument>(std::make_shared<dti::TensorVolume>(load_tensors(path).volume));
  } else if (is_structure_file(path)) {
    doc = std::make_unique<MoleculeDocument>(std::make_shared<mol::Molecule>(io::read_structure(path)));
  } else if (is_mesh_file(path) || io::detect_fe_format(path) != io::FeFormat::unknown) {
    doc = std::make_unique<MeshDocument>(std::make_shared<fe::FeModel>(io::read_fe_model(path)));
  } else {
    throw Error(StatusCode::unsupported, path.string() + (is_trajectory_file(path) ? ": a trajectory; open its structure first, then attach it"
                                                                                      : ": unknown file type (tessera reads FE decks, OBJ/OFF/PLY/STL meshes, PDB/mmCIF/PQR/GRO/PSF structures and NRRD/NIfTI tensor volumes)"));
  }
  doc->path = std::filesystem::absolute(path);
  return doc;
}

}  // namespace tessera::app
