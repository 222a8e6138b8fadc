#include "io/result_writer.hpp"

#include <cstdio>
#include <fstream>

#include "io/interrupt.hpp"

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
  series_ = open_text("series.csv", "");  // the header comes with the first row (series_header)
  snaps_ = open_text("snapshots.csv", "index,t,step\n");
  h_.emplace(partial_path("heights.npy"),
             std::vector<std::size_t>{static_cast<std::size_t>(ny_), static_cast<std::size_t>(nx_)});
}

ResultWriter::File ResultWriter::open_text(const std::string& name, const std::string& header) {
  File f(std::fopen(partial_path(name).c_str(), "w"));
  if (!f) throw std::runtime_error("cannot write " + partial_path(name));
  std::setvbuf(f.get(), nullptr, _IOFBF, kBuffer);
  put(f.get(), name, header);
  return f;
}

void ResultWriter::put(std::FILE* f, const std::string& name, const std::string& line) {
  if (std::fwrite(line.data(), 1, line.size(), f) != line.size())
    throw std::runtime_error("write failed: " + partial_path(name));
}

void ResultWriter::close_text(File& f, const std::string& name) {
  const bool ok = std::fflush(f.get()) == 0 && !std::ferror(f.get());
  if (std::fclose(f.release()) != 0 || !ok) throw std::runtime_error("write failed: " + partial_path(name));
}

std::size_t ResultWriter::buffered_bytes() const {
  std::size_t n = 0;
  for (const auto* f : {&series_, &snaps_})
    if (*f) n += kBuffer;
  for (const auto* w : {&h_, &pos_, &nrm_, &vel_})
    if (*w) n += BUFSIZ;
  return n;
}

// The header: the modified_energy column follows min_height (every older
// column keeps its place) when the rows carry it; the first row decides.
void ResultWriter::series_header(bool modified) {
  std::string head = "t,step,kinetic,potential,energy_total,px,py,pz,lx,ly,lz,max_height,min_height";
  if (modified) head += ",modified_energy";
  for (std::size_t k = 0; k < n_probes_; ++k) head += ",probe" + std::to_string(k) + "_height";
  put(series_.get(), "series.csv", head + "\n");
  header_ = modified ? 2 : 1;
}

void ResultWriter::series(const SeriesRow& r) {
  io::throw_if_interrupted();
  if (header_ == 0) series_header(r.modified_energy.has_value());
  if ((header_ == 2) != r.modified_energy.has_value())
    throw std::logic_error("ResultWriter: series rows with and without modified_energy");
  std::string& line = line_;  // reused: no allocation per row
  line.clear();
  auto add = [&](double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, ",%.17g", v);
    line += buf;
  };
  {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g,%ld", r.t, r.step);
    line += buf;
  }
  add(r.energy.kinetic);
  add(r.energy.potential);
  add(r.energy.total());
  for (double v : r.momentum.linear) add(v);
  for (double v : r.momentum.angular) add(v);
  add(r.max_height);
  add(r.min_height);
  if (r.modified_energy) add(*r.modified_energy);
  for (double v : r.probes) add(v);
  line += '\n';
  put(series_.get(), "series.csv", line);
}

void ResultWriter::frame(double t, long step, const double* heights, const double* positions,
                         const double* normals, const double* velocities) {
  io::throw_if_interrupted();
  const std::vector<std::size_t> vec_frame{static_cast<std::size_t>(ny_), static_cast<std::size_t>(nx_), 3};
  // positions, normals and velocities come with every frame or with none;
  // checked before anything is appended, so a refused frame leaves no trace
  auto same_as_before = [&](const std::optional<NpyStreamWriter>& w, const double* data, const char* name) {
    if (snapshots_ > 0 && w.has_value() != (data != nullptr))
      throw std::logic_error(std::string("ResultWriter: a snapshot ") + (data ? "with " : "without ") + name +
                             (data ? " after one without" : " after one with"));
  };
  same_as_before(pos_, positions, "positions.npy");
  same_as_before(nrm_, normals, "normals.npy");
  same_as_before(vel_, velocities, "velocities.npy");
  auto stream = [&](std::optional<NpyStreamWriter>& w, const double* data, const char* name) {
    if (!data) return;
    if (!w) w.emplace(partial_path(name), vec_frame);
    w->append(data);
  };
  h_->append(heights);
  stream(pos_, positions, "positions.npy");
  stream(nrm_, normals, "normals.npy");
  stream(vel_, velocities, "velocities.npy");
  put(snaps_.get(), "snapshots.csv",
      std::to_string(snapshots_) + "," + num(t) + "," + std::to_string(step) + "\n");
  ++snapshots_;
}

void ResultWriter::commit(const nlohmann::json& meta) {
  if (header_ == 0) series_header(false);
  close_text(series_, "series.csv");
  close_text(snaps_, "snapshots.csv");
  for (auto* w : {&h_, &pos_, &nrm_, &vel_})
    if (*w) (*w)->close();
  {
    std::ofstream f(partial_path("meta.json"));
    f << meta.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    if (!f) throw std::runtime_error("cannot write " + partial_path("meta.json"));
  }
  out_.commit();
}

}  // namespace wavetank
