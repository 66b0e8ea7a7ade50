#pragma once
// A structure with several atom representations, each on its own selection and colour scheme.
#include <memory>
#include <string>
#include <vector>

#include "tessera/app/document.hpp"
#include "tessera/mol/color_scheme.hpp"
#include "tessera/mol/molecule.hpp"

namespace tessera::app {

enum class AtomStyle { spacefill, sas, stick, ball_and_stick, lines };

const char* to_string(AtomStyle s);

struct AtomRepresentation {
  AtomStyle style = AtomStyle::spacefill;
  std::string selection = "all";               // selection language (docs/selection.md)
  mol::ColorScheme color = mol::ColorScheme::element;
  Rgba uniform_color = pack_rgba(200, 200, 200);
  float radius_scale = 1.0f;                   // times the van der Waals radius
  float probe_radius = 1.4f;                   // Å, SAS spheres: radius + probe
  float bond_radius = 0.2f;                    // Å, stick and ball-and-stick bonds
  float ball_scale = 0.25f;                    // ball-and-stick: ball radius = ball_scale * vdW
  bool visible = true;
};

class MoleculeDocument final : public Document {
 public:
  explicit MoleculeDocument(std::shared_ptr<mol::Molecule> molecule);
  const char* kind() const override { return "molecule"; }
  Bounds bounds() const override;
  void draw(const render::Renderer& renderer, const render::FrameView& frame) override;
  void release_gpu() override;
  nlohmann::json settings() const override;
  void apply_settings(const nlohmann::json& s) override;
  std::string summary() const override;

  const mol::Molecule& molecule() const { return *molecule_; }
  std::vector<AtomRepresentation>& representations() { return reps_; }
  void mark_dirty() { dirty_ = true; }
  /// Atoms each representation draws (selection evaluated); throws ParseError for bad selections.
  std::vector<std::uint32_t> selected_atoms(const AtomRepresentation& rep) const;

 private:
  void rebuild();
  std::shared_ptr<mol::Molecule> molecule_;
  std::vector<AtomRepresentation> reps_{AtomRepresentation{}};
  bool dirty_ = true;
  struct RepGpu {
    std::unique_ptr<render::GpuSpheres> spheres;
    std::unique_ptr<render::GpuCylinders> bonds;
    std::unique_ptr<render::GpuLines> lines;
  };
  std::vector<RepGpu> gpu_;  // one per representation
};

}  // namespace tessera::app
