// What is checked before a scene reaches the TOML parser or a run starts:
// nesting depth (io/toml_guard.hpp), the timeline and the size of a run's
// files (io/output_budget.hpp).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/output_budget.hpp"
#include "io/scene_io.hpp"
#include "io/toml_guard.hpp"

namespace wavetank {
namespace {

namespace fs = std::filesystem;

std::string nesting_refusal(const std::string& text) {
  try {
    check_toml_nesting(text, "t.toml");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

std::string rep(const std::string& s, int n) {
  std::string out;
  for (int k = 0; k < n; ++k) out += s;
  return out;
}

TEST(TomlGuard, EveryShippedSceneIsShallow) {
  const char* src = std::getenv("WAVETANK_SOURCE");
  ASSERT_NE(src, nullptr);
  int n = 0;
  for (const auto& e : fs::recursive_directory_iterator(fs::path(src) / "experiments")) {
    if (e.path().extension() != ".toml") continue;
    std::ifstream f(e.path());
    std::stringstream ss;
    ss << f.rdbuf();
    EXPECT_EQ(nesting_refusal(ss.str()), "") << e.path();
    ++n;
  }
  EXPECT_GT(n, 10);
}

TEST(TomlGuard, CountsKeysHeadersInlineTablesAndArrays) {
  EXPECT_EQ(nesting_refusal(rep("a.", 31) + "a = 1\n"), "");
  EXPECT_NE(nesting_refusal(rep("a.", 32) + "a = 1\n").find("line 1: nested deeper than 32"), std::string::npos);
  EXPECT_NE(nesting_refusal("x = 1\n[" + rep("a.", 40) + "a]\n").find("line 2"), std::string::npos);
  EXPECT_NE(nesting_refusal("[" + rep("t.", 20) + "t]\n" + rep("k.", 15) + "k = 1\n").find("line 2"),
            std::string::npos);
  EXPECT_NE(nesting_refusal("x = " + rep("[", 40) + rep("]", 40)), "");
  EXPECT_NE(nesting_refusal("x = " + rep("{a = ", 40) + "1" + rep("}", 40)), "");
  EXPECT_NE(nesting_refusal("x = [{" + rep("b.", 40) + "c = 1}]"), "");
  EXPECT_NE(nesting_refusal("x = {y = 1, " + rep("b.", 40) + "c = 1}"), "");
}

TEST(TomlGuard, StringsAndCommentsDoNotCount) {
  const std::string deep = rep("[", 100);
  EXPECT_EQ(nesting_refusal("a = \"" + deep + "\"\n"), "");
  EXPECT_EQ(nesting_refusal("a = '" + deep + "'\n"), "");
  EXPECT_EQ(nesting_refusal("a = \"\"\"\n" + deep + "\n\\\"\"\" \"\"\"\n"), "");
  EXPECT_EQ(nesting_refusal("a = '''\n" + deep + "\n'''\n"), "");
  EXPECT_EQ(nesting_refusal("# " + deep + "\na = 1\n"), "");
  EXPECT_EQ(nesting_refusal("\"" + rep("a.", 50) + "\" = 1\n"), "");  // one quoted key
  // and a deep key after a multi-line string is still seen, on its line
  EXPECT_NE(nesting_refusal("s = \"\"\"\n[\n\"\"\"\n" + rep("a.", 40) + "a = 1\n").find("line 4"), std::string::npos);
}

TEST(TomlGuard, OverrideKeys) {
  EXPECT_EQ(dotted_key_depth("disturbance.0.amplitude", "k"), 3);
  EXPECT_THROW(dotted_key_depth(rep("a.", 40) + "a", "k"), SceneError);
  EXPECT_THROW(parse_scene("", "x", {rep("a.", 40) + "a=1"}), SceneError);
}

std::string scene_refusal(const std::vector<std::string>& ov) {
  try {
    parse_scene("", "defaults", ov);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(Timeline, RefusesGridsPastTwoToThe53AndCertainStepLimits) {
  EXPECT_NE(scene_refusal({"time.t_end=1e308"}).find("time.dt: t_end / time.dt"), std::string::npos);
  EXPECT_NE(scene_refusal({"record.series_dt=1e-300"}).find("record.series_dt"), std::string::npos);
  EXPECT_NE(scene_refusal({"time.t_end=1e9"}).find("time.max_steps: 10000000, but the fixed-step run needs 2.5e+09"),
            std::string::npos);
  EXPECT_EQ(scene_refusal({"time.t_end=1e9", "time.max_steps=2500000000"}), "");  // raised: allowed
  EXPECT_EQ(scene_refusal({"time.t_end=1e9", "time.integrator=\"cvode_bdf\""}), "");  // adaptive: not predictable
  EXPECT_EQ(scene_refusal({"time.t_end=4000000.0"}), "");  // exactly the limit
  EXPECT_NE(scene_refusal({"time.t_end=4000000.4"}), "");
}

TEST(OutputBudget, EstimatesAndRefusesNamingTheKeyAndTheSize) {
  Scene sc = default_scene();  // 50 x 50, dt 0.4, t_end 40, series every dt, positions on
  sc.record.snapshots = {0, 20, 40};
  const OutputEstimate e = estimate_output(sc);
  EXPECT_EQ(e.series_rows, 102);
  EXPECT_EQ(e.frames, 3);
  EXPECT_EQ(e.frame_bytes, 2500.0 * 4 * 8);
  Scene with_vel = sc;  // velocities.npy: 3 more doubles per node and frame
  with_vel.record.velocity = true;
  EXPECT_EQ(estimate_output(with_vel).frame_bytes, 2500.0 * 7 * 8);
  EXPECT_NO_THROW(check_output_size(sc, kDefaultMaxOutput));
  sc.record.series_dt = 1e-9;
  try {
    check_output_size(sc, kDefaultMaxOutput);
    ADD_FAILURE() << "4e10 rows accepted";
  } catch (const SceneError& err) {
    EXPECT_EQ(err.key(), "record.series_dt");
    EXPECT_NE(std::string(err.what()).find("TiB of series.csv (40000000002 rows"), std::string::npos) << err.what();
    EXPECT_NE(std::string(err.what()).find("--max-output 2 GiB"), std::string::npos);
  }
  sc.record.series_dt = 0;
  sc.record.snapshots.assign(200000, 0.0);
  try {
    check_output_size(sc, kDefaultMaxOutput);
    ADD_FAILURE() << "200 000 frames accepted";
  } catch (const SceneError& err) {
    EXPECT_EQ(err.key(), "record.snapshots");
  }
  EXPECT_NO_THROW(check_output_size(sc, 1e12));  // the user raised the limit
}

TEST(OutputBudget, Sizes) {
  double b = 0;
  EXPECT_TRUE(parse_size("2GiB", b));
  EXPECT_EQ(b, 2147483648.0);
  EXPECT_TRUE(parse_size("500MB", b));
  EXPECT_EQ(b, 5e8);
  EXPECT_TRUE(parse_size("1.5 G", b));
  EXPECT_EQ(b, 1.5 * 1073741824.0);
  EXPECT_TRUE(parse_size("4096", b));
  EXPECT_EQ(b, 4096);
  for (const char* bad : {"", "lots", "-1GB", "nan", "inf", "1e400", "5 parsecs", "GB"}) EXPECT_FALSE(parse_size(bad, b)) << bad;
  EXPECT_EQ(size_text(2147483648.0), "2 GiB");
  EXPECT_EQ(size_text(512), "512 bytes");
}

}  // namespace
}  // namespace wavetank
