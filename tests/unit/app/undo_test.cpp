#include <gtest/gtest.h>

#include "tessera/app/undo.hpp"

using namespace tessera::app;

TEST(UndoStack, UndoRedoReplayInOrderAndNewCommandClearsRedo) {
  int value = 0;
  UndoStack s;
  auto set = [&](int from, int to) { return UndoCommand{"set " + std::to_string(to), [&, to] { value = to; }, [&, from] { value = from; }}; };
  s.push(set(0, 1));
  s.push(set(1, 2));
  EXPECT_EQ(value, 2);
  s.undo();
  EXPECT_EQ(value, 1);
  EXPECT_EQ(s.redo_name(), "set 2");
  s.undo();
  EXPECT_EQ(value, 0);
  EXPECT_FALSE(s.can_undo());
  s.redo();
  EXPECT_EQ(value, 1);
  s.push(set(1, 5));
  EXPECT_FALSE(s.can_redo());
  s.undo();
  s.undo();
  EXPECT_EQ(value, 0);
}
