// tessera dti info|fit|track as users call it on the shared small_64D data (dipy's test files):
// JSON keys and values, files written and read back, and refusals with a reason.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "file_text.hpp"
#include "run_command.hpp"

using namespace tessera;
using namespace tessera::test;
namespace fs = std::filesystem;

namespace {

std::string dti_data(const char* rel) { return shell_quoted(shared_data(std::string("dti/") + rel).string()); }
const std::string kNrrd = "small_64D_tensor/small_64D_dti.nhdr";

nlohmann::json json_of(const std::string& args) {
  const CommandResult r = run_command(tessera_cmd() + " " + args);
  EXPECT_EQ(r.rc, 0) << args << "\n" << r.err;
  return r.rc == 0 ? nlohmann::json::parse(r.out) : nlohmann::json::object();
}

void run_ok(const std::string& args) {
  const CommandResult r = run_command(tessera_cmd() + " " + args);
  EXPECT_EQ(r.rc, 0) << args << "\n" << r.err;
}

}  // namespace

TEST(DtiCli, InfoOfTheTensorNrrdAndNiftiAgree) {
  const auto n = json_of("dti info " + dti_data(kNrrd.c_str()) + " --json");
  ASSERT_FALSE(n.empty());
  EXPECT_EQ(n["dims"], nlohmann::json({10, 10, 10}));
  for (double s : n["spacing_mm"]) EXPECT_NEAR(s, 2.0, 1e-5);
  // The NRRD's mask channel holds 996 fitted voxels (README); 28 are not positive definite.
  EXPECT_EQ(n["masked_in_voxels"].get<int>() + n["rejected_voxels"].get<int>(), 996);
  const auto i = json_of("dti info " + dti_data("small_64D_tensor/small_64D_dti_tensor.nii") + " --json");
  ASSERT_FALSE(i.empty());
  EXPECT_EQ(i["dims"], n["dims"]);
  EXPECT_NEAR(i["fa_range"][0].get<double>(), n["fa_range"][0].get<double>(), 1e-4);
  EXPECT_NEAR(i["fa_range"][1].get<double>(), n["fa_range"][1].get<double>(), 1e-4);
  EXPECT_GT(n["fa_range"][1].get<double>(), 0.9);
  EXPECT_LT(n["fa_range"][0].get<double>(), 0.1);
}

TEST(DtiCli, FitOfTheDwiMatchesTheShippedTensors) {
  const fs::path out = out_dir("dti_cli") / "fit.nhdr";
  fs::remove(out);
  const auto f = json_of("dti fit " + dti_data("dipy_small_64D/small_64D.nii") + " -o " + shell_quoted(out.string()) + " --json");
  ASSERT_FALSE(f.empty());
  EXPECT_GT(f["fitted_voxels"].get<int>(), 950);
  EXPECT_EQ(f["fitted_voxels"].get<int>() + f["rejected_voxels"].get<int>(), f["masked_in_voxels"].get<int>());
  ASSERT_TRUE(fs::exists(out));
  const auto a = json_of("dti info " + shell_quoted(out.string()) + " --json");
  const auto b = json_of("dti info " + dti_data(kNrrd.c_str()) + " --json");
  ASSERT_FALSE(a.empty());
  EXPECT_NEAR(a["fa_range"][1].get<double>(), b["fa_range"][1].get<double>(), 1e-3);
  EXPECT_NEAR(a["md_range_mm2_per_s"][1].get<double>(), b["md_range_mm2_per_s"][1].get<double>(),
              1e-3 * b["md_range_mm2_per_s"][1].get<double>());
}

TEST(DtiCli, TrackWritesTrkAndTrxThatReadBackTheSame) {
  const fs::path trk = out_dir("dti_cli") / "tracks.trk", trx = out_dir("dti_cli") / "tracks.trx", stats = out_dir("dti_cli") / "stats.json";
  for (const auto& p : {trk, trx, stats}) fs::remove(p);
  const auto t = json_of("dti track " + dti_data(kNrrd.c_str()) + " --fa 0.2 --angle 45 -o " + shell_quoted(trk.string()) + " --stats " +
                         shell_quoted(stats.string()) + " --json");
  ASSERT_FALSE(t.empty());
  for (const char* key : {"tracks", "points", "mean_length_mm", "seconds"}) EXPECT_TRUE(t.contains(key)) << key;
  EXPECT_GT(t["tracks"].get<int>(), 300);
  EXPECT_GT(t["mean_length_mm"].get<double>(), 4.0);  // 2 voxels
  const auto& s = t["stats"];
  EXPECT_EQ(s["accepted"], t["tracks"]);
  EXPECT_EQ(s["seeds_tried"].get<int>(), s["accepted"].get<int>() + s["rejected_short"].get<int>() + s["dropped_max_tracks"].get<int>() +
                                             s["seeds_outside"].get<int>());
  const auto r = json_of("dti info " + shell_quoted(trk.string()) + " --json");
  EXPECT_EQ(r["tracks"], t["tracks"]);
  EXPECT_EQ(r["points"], t["points"]);
  EXPECT_NEAR(r["mean_length_mm"].get<double>(), t["mean_length_mm"].get<double>(), 1e-3);
  const auto stats_json = nlohmann::json::parse(slurp(stats));
  EXPECT_EQ(stats_json["stats"], s);
  run_ok("dti track " + dti_data(kNrrd.c_str()) + " -o " + shell_quoted(trx.string()));
  const auto x = json_of("dti info " + shell_quoted(trx.string()) + " --json");
  EXPECT_EQ(x["tracks"], t["tracks"]);
  EXPECT_EQ(x["points"], t["points"]);
  // Deterministic: the same command writes the same bytes.
  const std::string first = slurp(trk);
  run_ok("dti track " + dti_data(kNrrd.c_str()) + " --fa 0.2 --angle 45 --threads 1 -o " + shell_quoted(trk.string()));
  EXPECT_EQ(slurp(trk), first);
}

TEST(DtiCli, SeedRegionsLimitAndOutsideSeedsAreCounted) {
  const auto all = json_of("dti track " + dti_data(kNrrd.c_str()) + " --json");
  const auto few = json_of("dti track " + dti_data(kNrrd.c_str()) + " --seeds \"sphere 10 15 10 4\" --json");
  ASSERT_FALSE(few.empty());
  EXPECT_GT(few["stats"]["seeds_tried"].get<int>(), 0);
  EXPECT_LT(few["stats"]["seeds_tried"].get<int>(), all["stats"]["seeds_tried"].get<int>());
  const auto outside = json_of("dti track " + dti_data(kNrrd.c_str()) + " --seeds \"sphere 500 500 500 1\" --json");
  EXPECT_EQ(outside["tracks"], 0);
  const auto capped = json_of("dti track " + dti_data(kNrrd.c_str()) + " --max-tracks 10 --json");
  EXPECT_EQ(capped["tracks"], 10);
}

TEST(DtiCli, BadInputIsRefusedWithTheReason) {
  const std::string nrrd = dti_data(kNrrd.c_str());
  auto r = run_command(tessera_cmd() + " dti track " + nrrd + " --seeds \"sphere 1 2 3\"");
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("sphere X Y Z R"), std::string::npos) << r.err;
  r = run_command(tessera_cmd() + " dti track " + nrrd + " --seeds \"cube 1 2 3 4\"");
  EXPECT_EQ(r.rc, 1);
  r = run_command(tessera_cmd() + " dti track " + dti_data("dipy_small_25/small_25.nii.gz") + " --seeds \"mask " +
                  shared_data("dti/small_64D_tensor/small_64D_fa.nii").string() + "\"");
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("10x10x10"), std::string::npos) << r.err;
  r = run_command(tessera_cmd() + " dti track " + nrrd + " --fa 2");
  EXPECT_EQ(r.rc, 2);
  r = run_command(tessera_cmd() + " dti track " + nrrd + " -o " + shell_quoted((out_dir("dti_cli") / "x.vtk").string()));
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find(".trk or .trx"), std::string::npos) << r.err;
  r = run_command(tessera_cmd() + " dti info " + shell_quoted((out_dir("dti_cli") / "missing.nhdr").string()));
  EXPECT_EQ(r.rc, 1);
  // A damaged volume is named with what is wrong, not just "not a tensor volume".
  const std::string full = slurp(shared_data("dti/small_64D_tensor/small_64D_dti_tensor.nii"));
  const auto truncated = out_dir("dti_cli") / "truncated.nii";
  std::ofstream(truncated, std::ios::binary).write(full.data(), std::streamsize(full.size() / 2));
  r = run_command(tessera_cmd() + " dti info " + shell_quoted(truncated.string()));
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("truncated"), std::string::npos) << r.err;
  r = run_command(tessera_cmd() + " dti track " + shell_quoted((out_dir("dti_cli") / "missing.nii").string()));
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("no such file"), std::string::npos) << r.err;
  r = run_command(tessera_cmd() + " dti info " + dti_data("dipy_small_64D/small_64D.bval"));
  EXPECT_EQ(r.rc, 1);
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
}
