// The declarations of every scene key (see scene_keys.hpp). The defaults are
// the paper's Table 1 and its Fig. 4 setting.
#include "io/scene_keys.hpp"

#include "integrators/registry.hpp"

#include <sstream>

namespace wavetank {

namespace {

using S = Scene;

// The centre of the grid, the default position of disturbances and discs.
KeyValue grid_centre(const Scene& sc) {
  return std::vector<double>{0.5 * (sc.params.nx - 1) * sc.params.h, 0.5 * (sc.params.ny - 1) * sc.params.h};
}

std::vector<std::pair<std::string, EdgeKind>> edge_kinds() {
  return {{"fixed", EdgeKind::fixed},         {"vertical", EdgeKind::vertical},
          {"periodic", EdgeKind::periodic},   {"half_cell", EdgeKind::half_cell},
          {"absorbing", EdgeKind::absorbing}, {"free", EdgeKind::free}};
}

Key<S> edge_key(const char* side, int q, const char* doc) {
  auto k = choice_key<S, EdgeKind>(side, [q](S& s) -> EdgeKind& { return s.params.edges[static_cast<std::size_t>(q)]; },
                                   edge_kinds(), "fixed", doc);
  // absent: the value boundary.kind set for all four edges
  return derived(std::move(k),
                 [q](const S& s, const S&) -> KeyValue {
                   return std::string(to_string(s.params.edges[static_cast<std::size_t>(q)]));
                 },
                 "boundary.kind");
}

std::vector<KeyTable<S>> build_scene_tables() {
  // The model kinds come from the model registry.
  std::vector<std::pair<std::string, std::string>> kinds;
  for (const auto& m : model_registry()) kinds.emplace_back(m.name, m.name);
  // boundary.kind sets all four edges; each side may then override it
  auto all_edges = choice_key<S, EdgeKind>("kind", [](S& s) -> EdgeKind& { return s.params.edges[0]; }, edge_kinds(),
                                           "fixed", "all four edges");
  all_edges.set = [](S& s, const KeyValue& v) {
    for (const auto& [name, e] : edge_kinds())
      if (name == std::get<std::string>(v)) s.params.edges = {e, e, e, e};
  };
  all_edges.echo = false;  // the four sides are written instead
  return {
      {"",
       false,
       "top level",
       {text_key<S>("name", [](S& s) -> std::string& { return s.name; }, "scene", "label in results"),
        text_key<S>("description", [](S& s) -> std::string& { return s.description; }, "", "free text")}},
      {"grid",
       false,
       "the grid of nodes; node (i, j) rests at (i h, j h, 0)",
       {integer_key<S>("nx", [](S& s) -> int& { return s.params.nx; }, 50, closed(3, 1 << 26),
                       "nodes along x (nx ny <= 2^26)"),
        integer_key<S>("ny", [](S& s) -> int& { return s.params.ny; }, 50, closed(3, 1 << 26), "nodes along y"),
        number_key<S>("h", [](S& s) -> double& { return s.params.h; }, 1.0, positive(), "grid step"),
        bool_key<S>("diagonals", [](S& s) -> bool& { return s.params.diagonals; }, true,
                    "spring-mass models: springs along both cell diagonals")}},
      {"model",
       false,
       "which model, and its parameters (the keys after kind and precision depend on the kind)",
       {choice_key<S, std::string>("kind", [](S& s) -> std::string& { return s.model; }, kinds, "spring_mass",
                                   "the model (`wavetank models`)"),
        choice_key<S, Precision>("precision", [](S& s) -> Precision& { return s.precision; },
                                 {{"double", Precision::float64}, {"float", Precision::float32}}, "double",
                                 "arithmetic of the model and the integrator")}},
      {"boundary",
       false,
       "what each edge does",
       {all_edges, edge_key("west", 0, "edge i = 0"), edge_key("east", 1, "edge i = nx - 1"),
        edge_key("south", 2, "edge j = 0"), edge_key("north", 3, "edge j = ny - 1 (periodic must pair)"),
        derived(number_key<S>("sponge_width", [](S& s) -> double& { return s.sponge.width; }, 0.0, positive(),
                              "absorbing edges: width of the sponge layer (length units)"),
                [](const S& s, const S&) -> KeyValue { return 10 * s.params.h; }, "10 grid steps"),
        number_key<S>("sponge_rate", [](S& s) -> double& { return s.sponge.rate; }, 1.0, positive(),
                      "absorbing edges: the sponge's damping rate at the wall (per time unit; a few times the "
                      "waves' angular frequency absorbs them within the layer)")}},
      {"water",
       false,
       "physical constants of the water models and references (SI for a scene in metres and seconds)",
       {number_key<S>("g", [](S& s) -> double& { return s.water.g; }, 9.81, positive(), "gravity"),
        number_key<S>("sigma_over_rho", [](S& s) -> double& { return s.water.sigma_over_rho; }, 7.28e-5,
                      non_negative(), "surface tension / density (0.0728 N/m / 1000 kg/m^3; 0 = gravity only)")}},
      {"bathymetry",
       false,
       "the still-water depth below each node (models that use depth)",
       {choice_key<S, BathymetryKind>("kind", [](S& s) -> BathymetryKind& { return s.bathymetry.kind; },
                                      {{"flat", BathymetryKind::flat},
                                       {"slope", BathymetryKind::slope},
                                       {"bar", BathymetryKind::bar},
                                       {"map", BathymetryKind::map}},
                                      "flat", "flat, slope (along x), bar (along x) or map (a PGM image)"),
        number_key<S>("depth", [](S& s) -> double& { return s.bathymetry.depth; }, 0.5, positive(),
                      "the depth (flat), the deep side (slope, bar), black pixels (map)"),
        number_key<S>("shallow", [](S& s) -> double& { return s.bathymetry.shallow; }, 0.05, any_value(),
                      "the shallow end (slope), the bar's crest (bar), white pixels (map); < 0 is dry land"),
        number_key<S>("x_start", [](S& s) -> double& { return s.bathymetry.x_start; }, 0.0, any_value(),
                      "slope: where it starts (depth before)"),
        number_key<S>("x_end", [](S& s) -> double& { return s.bathymetry.x_end; }, 0.0, any_value(),
                      "slope: where it ends (shallow after); x_end > x_start"),
        number_key<S>("center", [](S& s) -> double& { return s.bathymetry.center; }, 0.0, any_value(),
                      "bar: x of its crest"),
        number_key<S>("width", [](S& s) -> double& { return s.bathymetry.width; }, 1.0, positive(),
                      "bar: half-width of the raised cosine"),
        text_key<S>("file", [](S& s) -> std::string& { return s.bathymetry.file; }, "",
                    "map: PGM P2/P5 of nx x ny pixels, image row 0 = the north edge; relative to the scene file")}},
      {"time",
       false,
       "the integrator and its steps",
       {number_key<S>("dt", [](S& s) -> double& { return s.time.dt; }, 0.4, positive(),
                      "step (fixed-step methods), first step hint (adaptive ones)"),
        number_key<S>("t_end", [](S& s) -> double& { return s.time.t_end; }, 40.0, positive(), "end time"),
        text_key<S>("integrator", [](S& s) -> std::string& { return s.time.integrator; }, "symplectic_euler",
                    "method (`wavetank integrators`)"),
        number_key<S>("rtol", [](S& s) -> double& { return s.time.rtol; }, 1e-6, positive(),
                      "relative tolerance of adaptive methods"),
        number_key<S>("atol", [](S& s) -> double& { return s.time.atol; }, 1e-9, positive(),
                      "absolute tolerance of adaptive methods"),
        integer_key<S>("max_steps", [](S& s) -> long& { return s.time.max_steps; }, 10'000'000, at_least(1),
                       "step limit (reaching it is recorded as a failure, not a crash)"),
        number_key<S>("energy_bound", [](S& s) -> double& { return s.time.energy_bound; }, 0.0, non_negative(),
                      "unstable when the total energy exceeds it (0 = the automatic bound only: the energy of "
                      "motion may not exceed 100 x its value after the disturbances, when no external force acts)"),
        derived(number_key<S>("constraint_dt", [](S& s) -> double& { return s.time.constraint_dt; }, 0.4,
                              positive(),
                              "moving constraints (objects) are imposed every constraint_dt, for every method alike"),
                [](const S& s, const S&) -> KeyValue { return s.time.dt; }, "time.dt")}},
      {"integrator",
       false,
       "the options of time.integrator (the keys depend on the method: `wavetank integrators`)",
       {}},
      {"record",
       false,
       "what the result holds",
       {number_key<S>("series_dt", [](S& s) -> double& { return s.record.series_dt; }, 0.0, non_negative(),
                      "interval of series.csv rows (0 = every dt)"),
        numbers_key<S>("snapshots", [](S& s) -> std::vector<double>& { return s.record.snapshots; }, {}, 0,
                       non_negative(), "times of the heights.npy / positions.npy frames (within [0, t_end])"),
        rows_key<S>("probes", [](S& s) -> std::vector<std::array<double, 2>>& { return s.record.probes; }, 2,
                    any_value(), "[x, y] points inside the grid: heights at the nearest nodes in series.csv"),
        bool_key<S>("positions", [](S& s) -> bool& { return s.record.positions; }, true, "also write positions.npy"),
        bool_key<S>("normals", [](S& s) -> bool& { return s.record.normals; }, false,
                    "also write normals.npy (the paper's Fig. 7 normals)"),
        bool_key<S>("velocity", [](S& s) -> bool& { return s.record.velocity; }, false,
                    "also write velocities.npy (the nodes' velocities: d positions / dt)")}},
  };
}

std::string cell(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

template <class Target>
std::string default_text(const Key<Target>& k) {
  if (!k.def_text.empty()) return k.def_text;
  if (k.type == KeyType::rows && std::get<std::vector<std::vector<double>>>(k.def).empty()) return "[]";
  return key_value_text(k.def);
}

template <class Target>
std::string allowed_text(const Key<Target>& k) {
  switch (k.type) {
    case KeyType::number:
    case KeyType::integer: return k.range.text();
    case KeyType::choice: {
      std::string s;
      for (const auto& c : k.choices) s += (s.empty() ? "" : ", ") + c;
      return s;
    }
    case KeyType::numbers:
    case KeyType::rows: {
      const std::string r = k.range.text();
      return r == "any" ? "" : "each " + r;
    }
    default: return "";
  }
}

template <class Target>
std::string type_text(const Key<Target>& k) {
  switch (k.type) {
    case KeyType::number: return "float";
    case KeyType::integer: return "int";
    case KeyType::boolean: return "bool";
    case KeyType::text:
    case KeyType::choice: return "string";
    case KeyType::numbers: return k.length ? std::to_string(k.length) + " floats" : "float array";
    case KeyType::rows: return "array of " + std::to_string(k.length) + "-float arrays";
  }
  return "?";
}

template <class Target>
void rows_md(std::ostringstream& o, const std::string& prefix, const std::vector<Key<Target>>& keys) {
  for (const auto& k : keys)
    o << "| " << prefix << k.name << " | " << type_text(k) << " | " << cell(default_text(k)) << " | "
      << cell(allowed_text(k)) << " | " << cell(k.doc) << " |\n";
}

template <class Target>
void array_md(std::ostringstream& o, const KeyTable<Target>& t) {
  o << "| **[[" << t.table << "]]** | | | | " << cell(t.doc) << " |\n";
  rows_md(o, "", t.keys);
}

}  // namespace

const std::vector<KeyTable<Scene>>& scene_tables() {
  static const std::vector<KeyTable<Scene>> t = build_scene_tables();
  return t;
}

const KeyTable<ConstraintSpec>& constraint_table() {
  using C = ConstraintSpec;
  static const KeyTable<C> t{
      "constraint",
      true,
      "one table per constrained region",
      {choice_key<C, ConstraintKind>("kind", [](C& c) -> ConstraintKind& { return c.kind; },
                                     {{"fixed", ConstraintKind::fixed}, {"vertical", ConstraintKind::vertical},
                                      {"wall", ConstraintKind::wall}},
                                     "fixed", "fixed = island (no motion); vertical = vertical-only; wall = a region "
                                              "outside the fluid behind a reflecting no-flux wall"),
       choice_key<C, ShapeKind>("shape", [](C& c) -> ShapeKind& { return c.shape; },
                                {{"disc", ShapeKind::disc}, {"rect", ShapeKind::rect}, {"all", ShapeKind::all},
                                 {"mask", ShapeKind::mask}},
                                "disc", "region: disc (center, radius), rect (min, max, inclusive), all, mask (file)"),
       derived(numbers_key<C>("center", [](C& c) -> std::array<double, 2>& { return c.center; }, {0, 0}, 2,
                              any_value(), "disc centre [x, y]"),
               [](const Scene& s, const C&) { return grid_centre(s); }, "grid centre"),
       number_key<C>("radius", [](C& c) -> double& { return c.radius; }, 0.0, non_negative(),
                     "disc radius (a disc needs radius > 0)"),
       numbers_key<C>("min", [](C& c) -> std::array<double, 2>& { return c.min; }, {0, 0}, 2, any_value(),
                      "rect lower corner [x, y]"),
       numbers_key<C>("max", [](C& c) -> std::array<double, 2>& { return c.max; }, {0, 0}, 2, any_value(),
                      "rect upper corner [x, y] (max >= min)"),
       text_key<C>("file", [](C& c) -> std::string& { return c.mask_file; }, "",
                   "mask: PGM P2/P5 of nx x ny pixels, dark (< half of maxval) = constrained, image row 0 = the "
                   "north edge; relative to the scene file")}};
  return t;
}

const KeyTable<ObjectSpec>& object_table() {
  using O = ObjectSpec;
  static const KeyTable<O> t{
      "object",
      true,
      "a rigid body pressed into or moving through the surface",
      {choice_key<O, ObjectShape>("shape", [](O& o) -> ObjectShape& { return o.shape; },
                                  {{"sphere", ObjectShape::sphere}, {"box", ObjectShape::box}}, "sphere", "its shape"),
       number_key<O>("radius", [](O& o) -> double& { return o.radius; }, 2.0, positive(), "sphere radius"),
       numbers_key<O>("half_size", [](O& o) -> std::array<double, 3>& { return o.half_size; }, {2, 2, 2}, 3,
                      positive(), "box half extents [a, b, c]"),
       rows_key<O>("path", [](O& o) -> std::vector<std::array<double, 4>>& { return o.path; }, 4, any_value(),
                   "required: centre keyframes [t, x, y, z], t increasing, linear between, held after the last")}};
  return t;
}

const KeyTable<WavemakerSpec>& wavemaker_table() {
  using W = WavemakerSpec;
  static const KeyTable<W> t{
      "wavemaker",
      true,
      "a plane incident wave train entering from one edge: the edge's elevation is prescribed as amplitude "
      "r(t) sin(2 pi (t - t_start) / period - k_s s), k_s from the model's dispersion, r a half-cosine ramp",
      {choice_key<W, Side>("edge", [](W& w) -> Side& { return w.edge; },
                           {{"west", Side::west}, {"east", Side::east}, {"south", Side::south}, {"north", Side::north}},
                           "west", "the edge the waves enter from"),
       number_key<W>("amplitude", [](W& w) -> double& { return w.amplitude; }, 0.01, positive(),
                     "wave amplitude (length units)"),
       number_key<W>("period", [](W& w) -> double& { return w.period; }, 1.0, positive(), "wave period (time units)"),
       number_key<W>("angle", [](W& w) -> double& { return w.angle_deg; }, 0.0, closed(-80, 80),
                     "direction, degrees from the edge's inward normal"),
       number_key<W>("t_start", [](W& w) -> double& { return w.t_start; }, 0.0, non_negative(), "when it starts"),
       derived(number_key<W>("ramp", [](W& w) -> double& { return w.ramp; }, 1.0, non_negative(),
                             "how long the amplitude ramps up"),
               [](const Scene&, const W& w) -> KeyValue { return w.period; }, "one period")}};
  return t;
}

const KeyTable<DisturbanceSpec>& disturbance_table() {
  using D = DisturbanceSpec;
  static const KeyTable<D> t{
      "disturbance",
      true,
      "an additive Gaussian bump amplitude exp(-d^2 / (2 radius^2)) on v or x at time t, or an external force on "
      "[t, t + duration)",
      {choice_key<D, DisturbanceKind>("kind", [](D& d) -> DisturbanceKind& { return d.kind; },
                                      {{"velocity", DisturbanceKind::velocity},
                                       {"position", DisturbanceKind::position},
                                       {"force", DisturbanceKind::force},
                                       {"step", DisturbanceKind::step},
                                       {"noise", DisturbanceKind::noise}},
                                      "velocity",
                                      "what the bump is added to; step: the surface rises by amplitude on x >= "
                                      "center x (a dam break), smoothed over radius; noise: seeded uniform random "
                                      "velocities in [-amplitude, amplitude] x direction per component, on every "
                                      "node (radius 0) or within cutoff x radius of center"),
       number_key<D>("t", [](D& d) -> double& { return d.t; }, 0.0, non_negative(), "when"),
       derived(numbers_key<D>("center", [](D& d) -> std::array<double, 2>& { return d.center; }, {0, 0}, 2,
                              any_value(), "[x, y] inside the grid"),
               [](const Scene& s, const D&) { return grid_centre(s); }, "grid centre"),
       number_key<D>("radius", [](D& d) -> double& { return d.radius; }, 2.0, non_negative(),
                     "Gaussian sigma; 0 = the nearest node only"),
       number_key<D>("amplitude", [](D& d) -> double& { return d.amplitude; }, 1.0, any_value(), "peak value"),
       numbers_key<D>("direction", [](D& d) -> std::array<double, 3>& { return d.direction; }, {0, 0, 1}, 3,
                      any_value(), "multiplies the amplitude per component [x, y, z]"),
       derived(number_key<D>("duration", [](D& d) -> double& { return d.duration; }, 0.0, non_negative(),
                             "force only: how long it acts (> 0)"),
               [](const Scene& s, const D& d) -> KeyValue { return d.kind == DisturbanceKind::force ? s.time.dt : 0.0; },
               "time.dt for a force, else 0"),
       number_key<D>("cutoff", [](D& d) -> double& { return d.cutoff; }, 3.0, positive(),
                     "the table extends to cutoff x radius"),
       integer_key<D>("seed", [](D& d) -> long& { return d.seed; }, 1, closed(0, 2147483647),
                      "noise only: the random generator's seed (the same seed, the same kick)")}};
  return t;
}

std::string scene_keys_markdown() {
  std::ostringstream o;
  o << "| key | type | default | allowed | meaning |\n|---|---|---|---|---|\n";
  for (const auto& t : scene_tables()) {
    const std::string prefix = t.table.empty() ? "" : t.table + ".";
    if (!t.table.empty()) o << "| **[" << t.table << "]** | | | | " << cell(t.doc) << " |\n";
    rows_md(o, prefix, t.keys);
    if (t.table == "model")
      for (const auto& m : model_registry()) {
        if (m.keys.empty()) continue;
        o << "| *kind = " << m.name << "* | | | | " << cell(m.summary) << " |\n";
        rows_md(o, prefix, m.keys);
      }
    if (t.table == "integrator")
      for (const auto& i : integrator_registry()) {
        if (i.keys.empty()) continue;
        o << "| *time.integrator = " << i.name << "* | | | | " << cell(i.summary) << " |\n";
        rows_md(o, prefix, i.keys);
      }
  }
  array_md(o, constraint_table());
  array_md(o, object_table());
  array_md(o, disturbance_table());
  array_md(o, wavemaker_table());
  return o.str();
}

}  // namespace wavetank
