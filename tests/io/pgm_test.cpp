// Constraint masks: the PGM reader validates before it allocates, and a mask
// scene constrains exactly the dark pixels (image row 0 = the north edge).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/pgm.hpp"
#include "io/scene_io.hpp"
#include "models/constraints.hpp"

namespace wavetank {
namespace {

namespace fs = std::filesystem;

std::string write_file(const std::string& name, const std::string& bytes) {
  const fs::path dir = fs::temp_directory_path() / "wavetank_pgm_test";
  fs::create_directories(dir);
  const std::string p = (dir / name).string();
  std::ofstream(p, std::ios::binary) << bytes;
  return p;
}

std::string refusal(const std::string& path, int w, int h) {
  try {
    read_pgm(path, w, h);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "<accepted>";
}

TEST(Pgm, ReadsTextAndBinaryMasks) {
  const auto p2 = write_file("a.pgm", "P2\n# a comment\n3 2\n255\n0 255 0\n255 0 255\n");
  const GrayImage a = read_pgm(p2, 3, 2);
  EXPECT_EQ(a.pixels, (std::vector<std::uint8_t>{0, 255, 0, 255, 0, 255}));
  const auto p5 = write_file("b.pgm", std::string("P5 3 2 255\n") + std::string("\x00\xff\x00\xff\x00\xff", 6));
  EXPECT_EQ(read_pgm(p5, 3, 2).pixels, a.pixels);
}

TEST(Pgm, RefusesBadFilesNamingTheProblem) {
  // a header claiming a huge image is refused by its size, before any allocation
  EXPECT_NE(refusal(write_file("huge.pgm", "P5 200000000 200000000 255\n"), 50, 50).find("the grid is 50x50"),
            std::string::npos);
  EXPECT_NE(refusal(write_file("toolong.pgm", "P5 99999999999 2 255\n"), 50, 50).find("too large"), std::string::npos);
  EXPECT_NE(refusal(write_file("trunc.pgm", "P5 4 4 255\nabc"), 4, 4).find("truncated"), std::string::npos);
  EXPECT_NE(refusal(write_file("magic.pgm", "P6 4 4 255\n"), 4, 4).find("not a PGM"), std::string::npos);
  EXPECT_NE(refusal(write_file("depth.pgm", "P2 1 1 65535\n7\n"), 1, 1).find("depth"), std::string::npos);
  EXPECT_NE(refusal(write_file("zero.pgm", "P2 0 1 255\n"), 1, 1).find("zero size"), std::string::npos);
  EXPECT_NE(refusal(write_file("short.pgm", "P2 2 1 255\n7\n"), 2, 1).find("expected a pixel value"), std::string::npos);
  EXPECT_NE(refusal(write_file("over.pgm", "P2 1 1 100\n200\n"), 1, 1).find("exceeds maxval"), std::string::npos);
  EXPECT_NE(refusal(write_file("neg.pgm", "P2 -3 1 255\n"), 1, 1).find("expected the width"), std::string::npos);
  EXPECT_NE(refusal(fs::temp_directory_path().string(), 1, 1).find("is a directory"), std::string::npos);
  EXPECT_NE(refusal("/nonexistent/x.pgm", 1, 1).find("cannot open"), std::string::npos);
}

TEST(Pgm, MaskSceneConstrainsTheDarkPixelsNorthUp) {
  // 3 x 3 grid; image row 0 is the north edge j = 2: dark pixel at (i=2, j=2)
  const auto p = write_file("m.pgm", "P2 3 3 255\n255 255 0\n255 255 255\n255 255 255\n");
  const Scene sc = parse_scene("[grid]\nnx = 3\nny = 3\n[boundary]\nkind = \"periodic\"\n[[constraint]]\nshape = \"mask\"\n"
                               "file = \"" + p + "\"\n",
                               "mask.toml");
  const Constraints c(sc.params, sc);
  ASSERT_EQ(c.fixed_nodes().size(), 1u);
  EXPECT_EQ(c.fixed_nodes()[0], 2 * 3 + 2);
}

}  // namespace
}  // namespace wavetank
