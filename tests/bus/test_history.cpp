// Register histories (bus/history.h): the value a register held at any instant, written in time
// order, for hardware that samples a register at an instant behind or ahead of the writes.
#include <gtest/gtest.h>

#include <stdexcept>

#include "bus/history.h"

using stereovp::bus::History;

TEST(History, HoldsTheResetValueUntilTheFirstWrite) {
  const History h(0x10000);
  EXPECT_EQ(h.at(0), 0x10000u);
  EXPECT_EQ(h.at(~0ull), 0x10000u);
  EXPECT_EQ(h.last(), 0x10000u);
  EXPECT_EQ(h.writes(), 0u);
}

TEST(History, AnInstantSeesTheLastWriteAtOrBeforeIt) {
  History h;
  h.write(100, 1);
  h.write(200, 2);
  h.write(200, 3);  // two writes at one instant: the later one holds from then on
  h.write(500, 4);
  EXPECT_EQ(h.at(99), 0u);
  EXPECT_EQ(h.at(100), 1u);
  EXPECT_EQ(h.at(199), 1u);
  EXPECT_EQ(h.at(200), 3u);
  EXPECT_EQ(h.at(499), 3u);
  EXPECT_EQ(h.at(500), 4u);
  EXPECT_EQ(h.at(1000000), 4u);
  EXPECT_EQ(h.last(), 4u);
  EXPECT_EQ(h.writes(), 4u);
}

TEST(History, AWriteBehindThePreviousOneIsAWiringBug) {
  History h;
  h.write(300, 1);
  EXPECT_THROW(h.write(299, 2), std::logic_error);
  EXPECT_EQ(h.at(1000), 1u);  // the refused write left no trace
}
