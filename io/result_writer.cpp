#include "io/result_writer.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/npy.hpp"

namespace fs = std::filesystem;

namespace wavetank {

namespace {
std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}
}  // namespace

ResultWriter::ResultWriter(io::OutputDir out, const ModelParams& p, std::size_t n_probes)
    : out_(std::move(out)), nx_(p.nx), ny_(p.ny), n_probes_(n_probes) {
  csv_ = "t,step,kinetic,potential,energy_total,px,py,pz,lx,ly,lz,max_height,min_height";
  for (std::size_t k = 0; k < n_probes_; ++k) csv_ += ",probe" + std::to_string(k) + "_height";
  csv_ += "\n";
}

void ResultWriter::series(const SeriesRow& r) {
  std::string line = num(r.t) + "," + std::to_string(r.step) + "," + num(r.energy.kinetic) + "," +
                     num(r.energy.potential) + "," + num(r.energy.total());
  for (double v : r.momentum.linear) line += "," + num(v);
  for (double v : r.momentum.angular) line += "," + num(v);
  line += "," + num(r.max_height) + "," + num(r.min_height);
  for (double v : r.probes) line += "," + num(v);
  csv_ += line + "\n";
}

void ResultWriter::snapshot(double t, long step, const double* heights, const double* positions,
                            const double* normals) {
  const std::size_t n = static_cast<std::size_t>(nx_) * ny_;
  snap_t_.push_back(t);
  snap_step_.push_back(step);
  h_.insert(h_.end(), heights, heights + n);
  if (positions) pos_.insert(pos_.end(), positions, positions + 3 * n);
  if (normals) nrm_.insert(nrm_.end(), normals, normals + 3 * n);
}

void ResultWriter::commit(const nlohmann::json& meta) {
  {
    std::ofstream f(partial_path("series.csv"));
    f << csv_;
    if (!f) throw std::runtime_error("cannot write " + partial_path("series.csv"));
  }
  {
    std::ofstream f(partial_path("snapshots.csv"));
    f << "index,t,step\n";
    for (std::size_t k = 0; k < snap_t_.size(); ++k) f << k << "," << num(snap_t_[k]) << "," << snap_step_[k] << "\n";
  }
  const std::size_t S = snap_t_.size(), nx = static_cast<std::size_t>(nx_), ny = static_cast<std::size_t>(ny_);
  write_npy(partial_path("heights.npy"), {S, ny, nx}, h_.data());
  if (!pos_.empty()) write_npy(partial_path("positions.npy"), {S, ny, nx, 3}, pos_.data());
  if (!nrm_.empty()) write_npy(partial_path("normals.npy"), {S, ny, nx, 3}, nrm_.data());
  {
    std::ofstream f(partial_path("meta.json"));
    f << meta.dump(2) << "\n";
    if (!f) throw std::runtime_error("cannot write " + partial_path("meta.json"));
  }
  out_.commit();
}

ResultData read_result(const std::string& dir) {
  ResultData r;
  r.dir = dir;
  std::ifstream mf(dir + "/meta.json");
  if (!mf) throw std::runtime_error("'" + dir + "' is not a result directory (no meta.json)");
  mf >> r.meta;
  const auto a = read_npy(dir + "/heights.npy");
  if (a.shape.size() != 3) throw std::runtime_error(dir + "/heights.npy: expected [S, ny, nx]");
  r.ny = static_cast<int>(a.shape[1]);
  r.nx = static_cast<int>(a.shape[2]);
  r.heights = a.data;
  std::ifstream sf(dir + "/snapshots.csv");
  std::string line;
  std::getline(sf, line);
  while (std::getline(sf, line)) {
    std::stringstream ss(line);
    std::string idx, t;
    std::getline(ss, idx, ',');
    std::getline(ss, t, ',');
    r.times.push_back(std::stod(t));
  }
  if (r.times.size() != a.shape[0]) throw std::runtime_error(dir + ": snapshots.csv and heights.npy disagree");
  return r;
}

}  // namespace wavetank
