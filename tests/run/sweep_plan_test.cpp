// The sweep plan (run/sweep_plan.hpp): the expansion `wavetank sweep` and the
// experiments share. The CLI's side (a sweep file read into these axes) is
// tests/sweep/sweep_test.py; here the in-process API the experiments call.
#include <gtest/gtest.h>

#include "run/sweep_plan.hpp"

using namespace wavetank;
using sweep::Axis;

namespace {

TEST(SweepPlan, ProductFirstAxisSlowestWithIds) {
  const auto runs = sweep::expand({{"time.t_end", 10.0}},
                                  {Axis::of("time.integrator", std::vector<std::string>{"rk4", "symplectic_euler"}),
                                   Axis::of("time.dt", std::vector<double>{0.1, 0.05, 0.025})},
                                  "test");
  ASSERT_EQ(runs.size(), 6u);
  const std::vector<std::string> ids = {"integrator=rk4,dt=0.1",
                                        "integrator=rk4,dt=0.05",
                                        "integrator=rk4,dt=0.025",
                                        "integrator=symplectic_euler,dt=0.1",
                                        "integrator=symplectic_euler,dt=0.05",
                                        "integrator=symplectic_euler,dt=0.025"};
  for (std::size_t r = 0; r < runs.size(); ++r) {
    EXPECT_EQ(runs[r].id, ids[r]);
    EXPECT_EQ(runs[r].index, r);
    // the fixed overrides first, then the axis values in axis order
    ASSERT_EQ(runs[r].set.size(), 3u);
    EXPECT_EQ(runs[r].set[0].key, "time.t_end");
    EXPECT_EQ(runs[r].set[1].key, "time.integrator");
    EXPECT_EQ(runs[r].set[2].key, "time.dt");
  }
  // typed values come back as given: the bits of a double, not a decimal round trip
  EXPECT_EQ(runs[4].number("time.dt"), 0.05);
  EXPECT_EQ(runs[4].text("time.integrator"), "symplectic_euler");
  EXPECT_EQ(runs[4].number("time.t_end"), 10.0);
}

TEST(SweepPlan, AxisOfKeepsTypes) {
  const Axis n = Axis::of("grid.nx", std::vector<int>{16, 32});
  EXPECT_TRUE(std::holds_alternative<long long>(n.values[0][0]));
  const Axis d = Axis::of("model.c", std::vector<double>{7});
  EXPECT_TRUE(std::holds_alternative<double>(d.values[0][0]));
  const Axis s = Axis::of("time.integrator", std::vector<std::string>{"rk4"});
  EXPECT_TRUE(std::holds_alternative<std::string>(s.values[0][0]));
  const auto runs = sweep::expand({}, {n}, "test");
  EXPECT_EQ(runs[1].number("grid.nx"), 32.0);  // an integer reads as a number
  EXPECT_THROW(runs[1].text("grid.nx"), std::logic_error);
  EXPECT_THROW(runs[1].value("grid.ny"), std::logic_error);
}

TEST(SweepPlan, ZippedAxisMovesTogetherAndAxisValueWins) {
  Axis grid;
  grid.keys = {"grid.nx", "grid.ny"};
  grid.values = {{16LL, 8LL}, {32LL, 16LL}};
  const auto runs = sweep::expand({{"grid.nx", 4LL}}, {grid, Axis::of("model.c", std::vector<double>{1, 7})}, "test");
  ASSERT_EQ(runs.size(), 4u);
  EXPECT_EQ(runs[0].id, "nx=16,ny=8,c=1.0");  // a float as TOML writes it, an integer without the point
  EXPECT_EQ(runs[3].id, "nx=32,ny=16,c=7.0");
  EXPECT_EQ(runs[3].number("grid.nx"), 32.0);  // the axis value comes after the fixed one
}

TEST(SweepPlan, NoAxesIsOneBaseRun) {
  const auto runs = sweep::expand({{"time.dt", 0.1}}, {}, "test");
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].id, "base");
}

TEST(SweepPlan, Refusals) {
  auto message = [](const std::vector<Axis>& axes) {
    try {
      sweep::expand({}, axes, "where");
    } catch (const sweep::SweepError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message({Axis::of("time.dt", std::vector<double>{0.1}), Axis::of("time.dt", std::vector<double>{0.2})}),
            "where: axis: key 'time.dt' is on two axes");
  // two values that read the same in a directory name
  EXPECT_NE(message({Axis::of("setup", std::vector<std::string>{"a b", "ab"})}).find("get the same id 'setup=ab'"),
            std::string::npos);
  EXPECT_NE(message({Axis::of("time.dt", std::vector<double>{})}).find("non-empty"), std::string::npos);
  Axis bad;
  bad.keys = {"grid.nx", "grid.ny"};
  bad.values = {{16LL}};
  EXPECT_NE(message({bad}).find("one value per key (2)"), std::string::npos);
  std::vector<double> many(400);
  for (std::size_t k = 0; k < many.size(); ++k) many[k] = double(k);
  EXPECT_NE(message({Axis::of("model.c", many), Axis::of("model.m", many)}).find("more than 100000 runs"),
            std::string::npos);
}

}  // namespace
