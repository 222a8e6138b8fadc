// Scene validation: every bad input is rejected naming the right key.
#include <gtest/gtest.h>

#include "io/scene_io.hpp"
#include "tests/models/test_util.hpp"

namespace wavetank {
namespace {

std::string rejected_key(const std::string& toml, const std::vector<std::string>& ov = {}) {
  try {
    parse_scene(toml, "t.toml", ov);
  } catch (const SceneError& e) {
    return e.key();
  }
  return "<accepted>";
}

TEST(Scene, DefaultsAreThePapersTable1) {
  const Scene sc = parse_scene("", "t.toml");
  EXPECT_EQ(sc.params.nx, 50);
  EXPECT_EQ(sc.params.ny, 50);
  EXPECT_DOUBLE_EQ(sc.params.h, 1.0);
  EXPECT_DOUBLE_EQ(sc.params.m, 4.0);
  EXPECT_DOUBLE_EQ(sc.params.c, 7.0);
  EXPECT_DOUBLE_EQ(sc.params.gamma, 0.05);
  EXPECT_DOUBLE_EQ(sc.time.dt, 0.4);
  EXPECT_DOUBLE_EQ(sc.params.s, 1.0);
  EXPECT_TRUE(sc.params.diagonals);
  EXPECT_EQ(sc.time.integrator, "symplectic_euler");
}

TEST(Scene, PaperSceneFileLoads) {
  const char* src = std::getenv("WAVETANK_SOURCE");
  ASSERT_NE(src, nullptr);
  const Scene sc = load_scene(std::string(src) + "/experiments/scenes/paper_fig4.toml");
  EXPECT_EQ(sc.params.nx, 50);
  ASSERT_EQ(sc.disturbances.size(), 1u);
  EXPECT_EQ(sc.params.edge(Side::north), EdgeKind::fixed);
}

TEST(Scene, RejectsEachBadInputNamingTheKey) {
  EXPECT_EQ(rejected_key("[model]\nmass = 3"), "model.mass");                 // unknown key
  EXPECT_EQ(rejected_key("colour = 1"), "colour");                            // unknown top-level key
  EXPECT_EQ(rejected_key("[model]\nm = -1.0"), "model.m");                    // negative mass
  EXPECT_EQ(rejected_key("[model]\nm = 0"), "model.m");
  EXPECT_EQ(rejected_key("[model]\nc = -2.0"), "model.c");
  EXPECT_EQ(rejected_key("[model]\ns = 0.0"), "model.s");
  EXPECT_EQ(rejected_key("[model]\ngamma = -0.1"), "model.gamma");
  EXPECT_EQ(rejected_key("[model]\nm = \"four\""), "model.m");                // wrong type
  EXPECT_EQ(rejected_key("[time]\ndt = 0.0"), "time.dt");                     // dt <= 0
  EXPECT_EQ(rejected_key("[time]\ndt = -0.4"), "time.dt");
  EXPECT_EQ(rejected_key("[grid]\nnx = 2"), "grid.nx");                       // grid too small
  EXPECT_EQ(rejected_key("[grid]\nny = 1"), "grid.ny");
  EXPECT_EQ(rejected_key("[grid]\nnx = 3.5"), "grid.nx");
  EXPECT_EQ(rejected_key("[boundary]\nkind = \"sticky\""), "boundary.kind");
  EXPECT_EQ(rejected_key("[boundary]\nwest = \"periodic\""), "boundary.west");  // unpaired periodic
  EXPECT_EQ(rejected_key("[[disturbance]]\ncenter = [60.0, 3.0]"), "disturbance[0].center");  // outside grid
  EXPECT_EQ(rejected_key("[[disturbance]]\nkind = \"splash\""), "disturbance[0].kind");
  EXPECT_EQ(rejected_key("[[disturbance]]\nradius = -1.0"), "disturbance[0].radius");
  EXPECT_EQ(rejected_key("[record]\nsnapshots = [50.0]"), "record.snapshots[0]");  // after t_end
  EXPECT_EQ(rejected_key("[record]\nprobes = [[-1.0, 2.0]]"), "record.probes[0]");
  EXPECT_EQ(rejected_key("[model]\nkind = \"height\""), "model.kind");        // height needs all-vertical
  EXPECT_EQ(rejected_key("[[constraint]]\nshape = \"disc\"\ncenter = [10.0, 10.0]\nradius = 3.0\n"
                         "[[constraint]]\nkind = \"vertical\"\nshape = \"rect\"\nmin = [9.0, 9.0]\nmax = [20.0, 20.0]"),
            "constraint[1]");                                                 // contradicting constraints
  EXPECT_EQ(rejected_key("[[constraint]]\nshape = \"disc\"\ncenter = [10.3, 10.3]\nradius = 0.1"),
            "constraint[0]");                                                 // covers no node
  EXPECT_EQ(rejected_key("[[constraint]]\nshape = \"mask\"\nfile = \"/nonexistent.pgm\""), "constraint[0].file");
  EXPECT_EQ(rejected_key("[[object]]\nradius = 2.0"), "object[0].path");
  EXPECT_EQ(rejected_key("", {"model.c=-1"}), "model.c");                     // through --set
  EXPECT_EQ(rejected_key("", {"model.nonsense=1"}), "model.nonsense");
}

TEST(Scene, OverridesApply) {
  const Scene sc = parse_scene("[[disturbance]]\namplitude = 1.0", "t.toml",
                               {"model.c=10", "boundary.kind=vertical", "disturbance.0.amplitude=3"});
  EXPECT_DOUBLE_EQ(sc.params.c, 10.0);
  EXPECT_EQ(sc.params.edge(Side::west), EdgeKind::vertical);
  EXPECT_DOUBLE_EQ(sc.disturbances[0].amplitude, 3.0);
}

TEST(Scene, AllVerticalWithIslandIsAllowed) {
  const Scene sc = parse_scene(
      "[model]\nkind = \"height\"\n[[constraint]]\nkind = \"vertical\"\nshape = \"all\"\n"
      "[[constraint]]\nshape = \"disc\"\ncenter = [20.0, 20.0]\nradius = 3.0",
      "t.toml");
  EXPECT_EQ(sc.constraints.size(), 2u);
}

}  // namespace
}  // namespace wavetank
