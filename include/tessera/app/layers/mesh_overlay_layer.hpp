#pragma once
// Base of the line overlays of a mesh document that have no settings of their own (visibility is
// all): they rebuild when the document's revision moves (an edit, the part filter, the profile).
#include "tessera/app/layer.hpp"

namespace tessera::app {

class MeshDocument;

class MeshOverlayLayer : public Layer {
 public:
  nlohmann::json settings() const override { return nlohmann::json::object(); }
  void apply_settings(const nlohmann::json&) override {}

 protected:
  MeshOverlayLayer(std::string type, MeshDocument& doc) : Layer(std::move(type)), doc_(doc) {}
  std::uint64_t source_revision() const override;
  MeshDocument& doc_;
};

}  // namespace tessera::app
