#include <gtest/gtest.h>

#include "tessera/mol/structure/element.hpp"

using namespace tessera;
using namespace tessera::mol;

TEST(Element, SymbolsRoundTrip) {
  for (int z = 1; z <= max_atomic_number; ++z) EXPECT_EQ(element_from_symbol(element_symbol(z)), z) << z;
  EXPECT_EQ(element_from_symbol("FE"), 26);
  EXPECT_EQ(element_from_symbol(" cl "), 17);
  EXPECT_EQ(element_from_symbol("Xx"), 0);
  EXPECT_EQ(element_symbol(0), "X");
  EXPECT_EQ(element_symbol(500), "X");
}

TEST(Element, BondiRadiiAndJmolColours) {
  EXPECT_FLOAT_EQ(vdw_radius(1), 1.20f);
  EXPECT_FLOAT_EQ(vdw_radius(6), 1.70f);
  EXPECT_FLOAT_EQ(vdw_radius(7), 1.55f);
  EXPECT_FLOAT_EQ(vdw_radius(8), 1.52f);
  EXPECT_FLOAT_EQ(vdw_radius(16), 1.80f);
  EXPECT_FLOAT_EQ(vdw_radius(11), 2.27f);
  EXPECT_EQ(element_color(8), pack_rgba(0xFF, 0x0D, 0x0D));
  EXPECT_EQ(element_color(6), pack_rgba(0x90, 0x90, 0x90));
  EXPECT_EQ(element_color(7), pack_rgba(0x30, 0x50, 0xF8));
  EXPECT_EQ(element_color(26), pack_rgba(0xE0, 0x66, 0x33));
  EXPECT_EQ(element_color(-3), element_color(0));
  EXPECT_NEAR(atomic_mass(6), 12.011f, 1e-3f);
  EXPECT_NEAR(covalent_radius(6), 0.76f, 1e-6f);
}

TEST(Element, GuessFromNames) {
  EXPECT_EQ(guess_element("CA", "ALA"), 6);
  EXPECT_EQ(guess_element("CA", "CA"), 20);
  EXPECT_EQ(guess_element("NA", "NA+"), 11);
  EXPECT_EQ(guess_element("SOD", "SOD"), 11);
  EXPECT_EQ(guess_element("CLA", "CLA"), 17);
  EXPECT_EQ(guess_element("OW", "SOL"), 8);
  EXPECT_EQ(guess_element("HW1", "SOL"), 1);
  EXPECT_EQ(guess_element("MW", "SOL"), 0);  // virtual site
  EXPECT_EQ(guess_element("1HB", "ALA"), 1);
}
