// The work-precision sweep's rows and the tables written from them:
// work_precision.csv (every run), best_per_error_level.csv (the cheapest run
// at or below each error target, per grid and problem) and
// cost_at_accuracy.csv (per method, grid and problem, the interpolated cost
// to reach 1e-2, 1e-4, 1e-6: accuracy.hpp).
#pragma once
#include <string>
#include <vector>

#include "experiments/work_precision/problems.hpp"
#include "experiments/work_precision/sweep.hpp"
#include "integrators/registry.hpp"

namespace wavetank::wp {

struct Row {
  int n = 0;  // grid n x n
  std::string problem, integrator;
  const IntegratorInfo* info = nullptr;
  std::string method_set;  // "all" or the subset's rule
  CaseConfig cfg;
  CaseResult res;
};

// A problem at one grid size.
struct GridProblem {
  int n = 0;
  Problem p;
};

// The library a method is from, as the best-of-each-library panel groups
// them: own (wavetank), CVODE, ARKODE (both SUNDIALS), GSL.
std::string family(const IntegratorInfo& i);

// The error targets of both derived tables.
inline const std::vector<double> kCostLevels = {1e-2, 1e-4, 1e-6};

void write_runs(const std::string& path, const std::vector<Row>& rows, const std::vector<GridProblem>& probs);
// Returns the smallest target any grid's problem claims (for the floor check).
double write_best_per_level(const std::string& path, const std::vector<Row>& rows,
                            const std::vector<GridProblem>& probs);
void write_cost_at_accuracy(const std::string& path, const std::vector<Row>& rows,
                            const std::vector<GridProblem>& probs);

}  // namespace wavetank::wp
