// `tessera haptics devices | replay` as a user runs them: JSON parsed and checked, bad input refused.
#include <gtest/gtest.h>

#include <cstdio>

#include <nlohmann/json.hpp>

#include "run_command.hpp"
#include "test_paths.hpp"

using namespace tessera;
using nlohmann::json;

namespace {

std::string tessera_cmd(const std::string& args) { return test::exe().string() + " " + args; }

}  // namespace

TEST(HapticsCli, DevicesListsWhatHidapiSees) {
  const auto r = test::run_command(tessera_cmd("haptics devices --json"));
  ASSERT_EQ(r.rc, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_TRUE(j.is_array());  // empty on a machine without HID devices
  for (const auto& d : j) {
    for (const char* k : {"path", "vendor_id", "product_id", "usage_page", "family"}) EXPECT_TRUE(d.contains(k)) << k;
    if (!d["family"].is_null()) EXPECT_TRUE(d["caps"].contains("has_force"));
  }
  EXPECT_EQ(test::run_command(tessera_cmd("haptics devices")).rc, 0);
}

TEST(HapticsCli, ReplayDecodesTheCapture) {
  const auto r = test::run_command(tessera_cmd("haptics replay " + test::source_dir("data/hid/spacenavigator_reports.txt").string() + " --json"));
  ASSERT_EQ(r.rc, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j.size(), 6u);
  EXPECT_EQ(j[0]["kind"], "translation");
  EXPECT_EQ(j[1]["time_us"], 8000);
  EXPECT_EQ(j[1]["kind"], "rotation");
  EXPECT_EQ(j[1]["values"], json::array({0, -30, 0}));
  EXPECT_EQ(j[2]["kind"], "buttons");
  EXPECT_EQ(j[2]["values"], json::array({1}));
  EXPECT_EQ(j[3]["values"], json::array({350, -350, 16}));
  EXPECT_EQ(j[5]["values"], json::array({0}));
  const auto text = test::run_command(tessera_cmd("haptics replay " + test::source_dir("data/hid/spacenavigator_reports.txt").string()));
  ASSERT_EQ(text.rc, 0) << text.err;
  EXPECT_NE(text.out.find("8000  rotation  0  -30  0\n"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("24000  translation  350  -350  16\n"), std::string::npos) << text.out;
}

TEST(HapticsCli, ReplayWithTheWrongLayoutGivesFaultEvents) {
  const auto r = test::run_command(tessera_cmd("haptics replay " + test::shared_data("hid/spacenavigator_reports.txt").string() +
                                               " --device spacemouse13 --json"));
  ASSERT_EQ(r.rc, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j.size(), 6u);
  EXPECT_EQ(j[0]["kind"], "fault");
  EXPECT_EQ(j[0]["message"], "report 1: 7 bytes, expected 13 (ID, translation, rotation)");
  EXPECT_EQ(j[1]["kind"], "fault");
  EXPECT_EQ(j[2]["kind"], "buttons");
}

TEST(HapticsCli, BadStreamIsRefusedWithFileLineColumn) {
  const auto dir = test::case_dir("haptics_cli");
  const auto bad = dir / "bad.txt";
  FILE* f = std::fopen(bad.c_str(), "w");
  std::fputs("0 01 00 00 00 00 00 00\n8000 02 zz\n", f);
  std::fclose(f);
  auto r = test::run_command(tessera_cmd("haptics replay " + bad.string()));
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("bad.txt:2:9: expected a report byte"), std::string::npos) << r.err;
  r = test::run_command(tessera_cmd("haptics replay " + bad.string() + " --device falcon"));
  EXPECT_EQ(r.rc, 2) << "usage error";
  r = test::run_command(tessera_cmd("haptics"));
  EXPECT_EQ(r.rc, 2);
}
