#pragma once
// An axis-aligned slice of the FA map (or FA-weighted direction colour) under the fibres, the
// context of thesis Figs. 3.36 and 3.42: one quad per voxel at the voxel's own colour (nearest
// sampling, as a textured quad would show it), placed through the grid's affine so an oblique
// scan stays oblique.
#include "tessera/app/layer.hpp"
#include "tessera/core/params.hpp"

namespace tessera::app {

class DtiDocument;

enum class SliceColoring { fa, direction };
const char* to_string(SliceColoring c);

struct FaSliceSettings {
  int axis = 2;                            // index axis the slice is normal to: 0 i, 1 j, 2 k
  int index = -1;                          // voxel index along it; -1: the middle
  SliceColoring coloring = SliceColoring::fa;  // grey by FA, or |e1| as RGB weighted by FA
  float opacity_floor = 0.0f;              // FA below this is drawn black (hides noise outside the brain)
};

inline const FieldTable<FaSliceSettings> fa_slice_fields{"fa_slice", "FA slice under the fibres (thesis Fig. 3.42)", {
    field<&FaSliceSettings::axis>("axis", range(0, 2), "", "index axis the slice is normal to (0 i, 1 j, 2 k)"),
    field<&FaSliceSettings::index>("index", range(-1, 100000), "voxel", "slice position along the axis (-1: the middle)"),
    choice_field<&FaSliceSettings::coloring>("coloring", choices<SliceColoring, 2, to_string>(), "grey by FA, or principal direction as RGB times FA"),
    field<&FaSliceSettings::opacity_floor>("fa_floor", range(0.0, 1.0), "", "FA below this is drawn black"),
}};

class FaSliceLayer final : public Layer {
 public:
  explicit FaSliceLayer(DtiDocument& doc) : Layer("fa_slice"), doc_(doc) {}
  std::string label() const override;
  nlohmann::json settings() const override;
  void apply_settings(const nlohmann::json& s) override;
  FaSliceSettings& edit() { touch(); return settings_; }
  const FaSliceSettings& get() const { return settings_; }
  int slice_index() const;  // index resolved (-1 -> middle), clamped to the grid

 protected:
  std::uint64_t source_revision() const override { return 0; }
  void build(LayerBatches& out) override;

 private:
  DtiDocument& doc_;
  FaSliceSettings settings_;
};

}  // namespace tessera::app
