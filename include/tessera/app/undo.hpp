#pragma once
// Undo/redo of commands. A command is applied once through push(); undo and redo replay it.
// Mesh edits store what they changed (e.g. old node positions from FeModel::apply_node_moves).
#include <functional>
#include <string>
#include <vector>

namespace tessera::app {

struct UndoCommand {
  std::string name;             // shown in the Edit menu: "Undo Relax"
  std::function<void()> redo;   // applies the change
  std::function<void()> undo;   // reverts it
};

class UndoStack {
 public:
  /// Applies `cmd.redo()` and records it; clears the redo history.
  void push(UndoCommand cmd);
  bool can_undo() const { return pos_ > 0; }
  bool can_redo() const { return pos_ < stack_.size(); }
  const std::string& undo_name() const;
  const std::string& redo_name() const;
  void undo();
  void redo();
  void clear();
  std::size_t size() const { return stack_.size(); }

 private:
  std::vector<UndoCommand> stack_;
  std::size_t pos_ = 0;  // commands [0, pos_) are applied
};

}  // namespace tessera::app
