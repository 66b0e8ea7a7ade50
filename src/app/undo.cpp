#include "tessera/app/undo.hpp"

namespace tessera::app {

namespace {
const std::string kNone;
}

void UndoStack::push(UndoCommand cmd) {
  cmd.redo();
  stack_.resize(pos_);
  stack_.push_back(std::move(cmd));
  pos_ = stack_.size();
}

const std::string& UndoStack::undo_name() const { return can_undo() ? stack_[pos_ - 1].name : kNone; }
const std::string& UndoStack::redo_name() const { return can_redo() ? stack_[pos_].name : kNone; }

void UndoStack::undo() {
  if (!can_undo()) return;
  stack_[--pos_].undo();
}

void UndoStack::redo() {
  if (!can_redo()) return;
  stack_[pos_++].redo();
}

void UndoStack::clear() {
  stack_.clear();
  pos_ = 0;
}

}  // namespace tessera::app
