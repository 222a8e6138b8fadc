// The Python module `wavetank._wavetank` (pybind11): scenes from TOML text or
// files with overrides, the registries, a run of a scene and a reference of a
// scene held in memory (numpy arrays that own the run's buffers: no copy),
// and compare. Bad input raises wavetank.SceneError carrying the scene key.
// The pure-Python layer (python/wavetank/__init__.py) adds scenes from
// dicts, wavetank.load(DIR) and the xarray view.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <nlohmann/json.hpp>

#include "integrators/registry.hpp"
#include "io/scene_io.hpp"
#include "models/registry.hpp"
#include "reference/compare.hpp"
#include "reference/linear_reference.hpp"
#include "reference/record.hpp"
#include "run/check.hpp"
#include "run/driver.hpp"
#include "run/meta.hpp"

namespace py = pybind11;
using namespace wavetank;

namespace {

// A result held in memory: what the result writer would put on disk.
struct MemoryResult final : ResultSink {
  int nx = 0, ny = 0;
  std::vector<std::string> columns;
  std::vector<double> rows;  // rows x columns
  std::vector<double> times;
  std::vector<long> steps;
  std::vector<double> heights, positions, normals, velocities;
  nlohmann::json meta;
  void series_row(const SeriesRow& r) {
    const double v[] = {r.t,
                        static_cast<double>(r.step),
                        r.energy.kinetic,
                        r.energy.potential,
                        r.energy.total(),
                        r.momentum.linear[0],
                        r.momentum.linear[1],
                        r.momentum.linear[2],
                        r.momentum.angular[0],
                        r.momentum.angular[1],
                        r.momentum.angular[2],
                        r.max_height,
                        r.min_height};
    // the modified energy's column follows min_height as in series.csv; the
    // first row decides (the driver gives it to every row or to none)
    if (rows.empty() && r.modified_energy) columns.insert(columns.begin() + std::size(v), "modified_energy");
    rows.insert(rows.end(), std::begin(v), std::end(v));
    if (r.modified_energy) rows.push_back(*r.modified_energy);
    rows.insert(rows.end(), r.probes.begin(), r.probes.end());
  }
  void series(const SeriesRow& r) override { series_row(r); }
  void snapshot(double t, long step, const double* h, const double* p, const double* n) override {
    const std::size_t k = static_cast<std::size_t>(nx) * ny;
    times.push_back(t);
    steps.push_back(step);
    heights.insert(heights.end(), h, h + k);
    if (p) positions.insert(positions.end(), p, p + 3 * k);
    if (n) normals.insert(normals.end(), n, n + 3 * k);
  }
  void frame(double t, long step, const double* h, const double* p, const double* n, const double* v) override {
    snapshot(t, step, h, p, n);
    if (v) velocities.insert(velocities.end(), v, v + 3 * static_cast<std::size_t>(nx) * ny);
  }
};

void init_columns(MemoryResult& m, const Scene& sc) {
  m.nx = sc.params.nx;
  m.ny = sc.params.ny;
  m.columns = {"t", "step", "kinetic", "potential", "energy_total", "px", "py", "pz", "lx", "ly", "lz",
               "max_height", "min_height"};
  for (std::size_t k = 0; k < sc.record.probes.size(); ++k) m.columns.push_back("probe" + std::to_string(k) + "_height");
}

// A numpy array that owns `v` (moved into a capsule): no copy.
py::array_t<double> owned(std::vector<double>&& v, std::vector<py::ssize_t> shape) {
  auto* heap = new std::vector<double>(std::move(v));
  py::capsule free_it(heap, [](void* p) { delete static_cast<std::vector<double>*>(p); });
  std::vector<py::ssize_t> strides(shape.size());
  py::ssize_t s = sizeof(double);
  for (std::size_t q = shape.size(); q-- > 0;) {
    strides[q] = s;
    s *= shape[q];
  }
  return py::array_t<double>(shape, strides, heap->data(), free_it);
}

py::object json_to_py(const nlohmann::json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

// The result as a dict of numpy arrays (series as a 2-D array with its column names).
py::dict to_python(MemoryResult&& m) {
  py::dict d;
  const auto S = static_cast<py::ssize_t>(m.times.size());
  const auto ny = static_cast<py::ssize_t>(m.ny), nx = static_cast<py::ssize_t>(m.nx);
  const auto cols = static_cast<py::ssize_t>(m.columns.size());
  d["columns"] = m.columns;
  const auto rows = cols ? static_cast<py::ssize_t>(m.rows.size()) / cols : 0;
  d["series"] = owned(std::move(m.rows), {rows, cols});
  d["times"] = owned(std::move(m.times), {S});
  d["steps"] = m.steps;
  d["heights"] = owned(std::move(m.heights), {S, ny, nx});
  if (!m.positions.empty()) d["positions"] = owned(std::move(m.positions), {S, ny, nx, 3});
  if (!m.normals.empty()) d["normals"] = owned(std::move(m.normals), {S, ny, nx, 3});
  if (!m.velocities.empty()) d["velocities"] = owned(std::move(m.velocities), {S, ny, nx, 3});
  d["meta"] = json_to_py(m.meta);
  return d;
}

Scene scene_from(const std::string& text, const std::string& source, const std::vector<std::string>& set) {
  return parse_scene(text, source, set);
}

template <class T>
py::dict run_as(const Scene& sc) {
  auto model = make_model<T>(sc);
  auto integ = make_integrator<T>(sc.time.integrator);
  const IntegratorConfig cfg = integrator_config(sc);
  MemoryResult mem;
  init_columns(mem, sc);
  RunReport rep;
  {
    py::gil_scoped_release nogil;  // the run does not touch Python
    rep = run_scene<T>(sc, *model, *integ, cfg, &mem);
  }
  mem.meta = run_meta<T>(sc, *model, rep, cfg);
  return to_python(std::move(mem));
}

py::dict run(const Scene& sc) {
  check_runnable(sc);
  return sc.precision == Precision::float32 ? run_as<float>(sc) : run_as<double>(sc);
}

py::dict reference(const Scene& sc, const std::string& kind_name) {
  validate_scene(sc);
  ReferenceKind kind;
  if (!parse_reference_kind(kind_name, kind) || kind == ReferenceKind::ocean)
    throw SceneError("kind", "'" + kind_name + "' is not one of: lattice, scheme, membrane, water");
  LinearReference ref(sc, kind, water_mapping(sc));  // water: the scene's water.g, sigma_over_rho, depth
  MemoryResult mem;
  init_columns(mem, sc);
  record_reference(sc, [&](double t, double* z, double* vz) { ref.state_at(t, z, vz); }, mem);
  mem.meta = result_meta("reference", sc);
  mem.meta["reference"] = ref.describe();
  return to_python(std::move(mem));
}

// compare on (heights [S, ny, nx], times [S], meta) triples, B the reference
py::list compare(py::array_t<double, py::array::c_style | py::array::forcecast> ha, std::vector<double> ta,
                 const std::string& meta_a, py::array_t<double, py::array::c_style | py::array::forcecast> hb,
                 std::vector<double> tb, const std::string& meta_b) {
  auto data = [](const py::array_t<double, py::array::c_style | py::array::forcecast>& h, std::vector<double> t,
                 const std::string& meta) {
    if (h.ndim() != 3) throw CompareError("heights must be [S, ny, nx]");
    ResultData r;
    r.ny = static_cast<int>(h.shape(1));
    r.nx = static_cast<int>(h.shape(2));
    r.heights.assign(h.data(), h.data() + h.size());
    r.times = std::move(t);
    r.meta = nlohmann::json::parse(meta);
    return r;
  };
  const auto rows = compare_results(data(ha, std::move(ta), meta_a), data(hb, std::move(tb), meta_b));
  py::list out;
  for (const auto& e : rows) {
    py::dict d;
    d["index"] = e.index;
    d["t"] = e.t;
    d["err_max"] = e.err_max;
    d["err_l2"] = e.err_l2;
    d["rel_l2"] = e.rel_l2;
    d["radial_shift"] = e.radial_shift;
    out.append(d);
  }
  return out;
}

}  // namespace

PYBIND11_MODULE(_wavetank, m) {
  m.doc() = "wavetank: the numerical wave tank from Python (scenes, runs, references, compare)";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const SceneError& e) {
      py::object cls = py::module_::import("wavetank").attr("SceneError");
      PyErr_SetObject(cls.ptr(), py::make_tuple(e.key(), std::string(e.what())).ptr());
    } catch (const CompareError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  py::class_<Scene>(m, "Scene")
      .def_property_readonly("name", [](const Scene& s) { return s.name; })
      .def_property_readonly("nx", [](const Scene& s) { return s.params.nx; })
      .def_property_readonly("ny", [](const Scene& s) { return s.params.ny; })
      .def("to_dict", [](const Scene& s) { return json_to_py(scene_to_json(s)); },
           "every key's resolved value (what `wavetank validate` prints)");
  m.def("parse_scene", &scene_from, py::arg("text"), py::arg("source") = "scene.toml",
        py::arg("set") = std::vector<std::string>{}, "a scene from TOML text, with KEY=VALUE overrides");
  m.def("load_scene", [](const std::string& path, const std::vector<std::string>& set) { return load_scene(path, set); },
        py::arg("path"), py::arg("set") = std::vector<std::string>{}, "a scene from a TOML file, with overrides");
  m.def("run", &run, py::arg("scene"), "run the scene with its integrator; a dict of numpy arrays and meta");
  m.def("reference", &reference, py::arg("scene"), py::arg("kind") = "lattice",
        "an exact linear reference of the scene (lattice, scheme, membrane, water), same layout as run()");
  m.def("compare", &compare, "per-snapshot errors of A against the reference B (see wavetank.compare)");
  m.def("integrators_json", [] {
    nlohmann::json arr = nlohmann::json::array();
    for (const auto& i : integrator_registry())
      arr.push_back({{"name", i.name}, {"order", i.order}, {"implicit", i.implicit}, {"adaptive", i.adaptive},
                     {"symplectic", i.symplectic}, {"second_order", i.second_order}, {"library", i.library},
                     {"float", static_cast<bool>(i.make_float)}, {"summary", i.summary}});
    return arr.dump();
  });
  m.def("models_json", [] {
    nlohmann::json arr = nlohmann::json::array();
    for (const auto& mi : model_registry()) {
      std::vector<std::string> keys;
      for (const auto& k : mi.keys) keys.push_back("model." + k.name);
      arr.push_back({{"name", mi.name}, {"summary", mi.summary}, {"second_order", mi.second_order}, {"keys", keys}});
    }
    return arr.dump();
  });
}
