#include "io/scene_io.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "models/constraints.hpp"

namespace wavetank {

const char* to_string(EdgeKind k) {
  switch (k) {
    case EdgeKind::fixed: return "fixed";
    case EdgeKind::vertical: return "vertical";
    case EdgeKind::periodic: return "periodic";
    case EdgeKind::half_cell: return "half_cell";
  }
  return "?";
}
const char* to_string(InvSqrtKind k) { return k == InvSqrtKind::exact ? "exact" : "fast"; }
bool parse_edge_kind(const std::string& s, EdgeKind& out) {
  if (s == "fixed") out = EdgeKind::fixed;
  else if (s == "vertical") out = EdgeKind::vertical;
  else if (s == "periodic") out = EdgeKind::periodic;
  else if (s == "half_cell") out = EdgeKind::half_cell;
  else return false;
  return true;
}

namespace {

// A view of one TOML table that remembers which keys were read, so unknown
// keys can be reported.
class Reader {
 public:
  Reader(const toml::table& t, std::string prefix) : t_(t), prefix_(std::move(prefix)) {}
  std::string key(const std::string& k) const { return prefix_.empty() ? k : prefix_ + "." + k; }

  bool has(const std::string& k) const { return t_.contains(k); }

  double num(const std::string& k, double def) {
    used_.insert(k);
    const auto* n = t_.get(k);
    if (!n) return def;
    if (auto v = n->value_exact<double>()) return *v;
    if (auto v = n->value_exact<int64_t>()) return static_cast<double>(*v);
    throw SceneError(key(k), "must be a number");
  }
  long integer(const std::string& k, long def) {
    used_.insert(k);
    const auto* n = t_.get(k);
    if (!n) return def;
    if (auto v = n->value_exact<int64_t>()) return static_cast<long>(*v);
    throw SceneError(key(k), "must be an integer");
  }
  bool boolean(const std::string& k, bool def) {
    used_.insert(k);
    const auto* n = t_.get(k);
    if (!n) return def;
    if (auto v = n->value_exact<bool>()) return *v;
    throw SceneError(key(k), "must be true or false");
  }
  std::string str(const std::string& k, const std::string& def) {
    used_.insert(k);
    const auto* n = t_.get(k);
    if (!n) return def;
    if (auto v = n->value_exact<std::string>()) return *v;
    throw SceneError(key(k), "must be a string");
  }
  std::string choice(const std::string& k, const std::string& def, const std::vector<std::string>& allowed) {
    const std::string v = str(k, def);
    for (const auto& a : allowed)
      if (a == v) return v;
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    throw SceneError(key(k), "'" + v + "' is not one of: " + list);
  }
  std::vector<double> numbers(const std::string& k, std::vector<double> def, std::size_t len) {
    used_.insert(k);
    const auto* n = t_.get(k);
    if (!n) return def;
    const auto* arr = n->as_array();
    if (!arr || (len && arr->size() != len))
      throw SceneError(key(k), "must be an array of " + std::to_string(len) + " numbers");
    std::vector<double> out;
    for (const auto& e : *arr) {
      if (auto v = e.value_exact<double>()) out.push_back(*v);
      else if (auto w = e.value_exact<int64_t>()) out.push_back(static_cast<double>(*w));
      else throw SceneError(key(k), "must contain numbers only");
    }
    return out;
  }
  // array of fixed-length number arrays
  std::vector<std::vector<double>> rows(const std::string& k, std::size_t len) {
    used_.insert(k);
    std::vector<std::vector<double>> out;
    const auto* n = t_.get(k);
    if (!n) return out;
    const auto* arr = n->as_array();
    if (!arr) throw SceneError(key(k), "must be an array of arrays");
    for (std::size_t r = 0; r < arr->size(); ++r) {
      const auto* row = (*arr)[r].as_array();
      if (!row || row->size() != len)
        throw SceneError(key(k) + "[" + std::to_string(r) + "]", "must be an array of " + std::to_string(len) +
                                                                    " numbers");
      std::vector<double> v;
      for (const auto& e : *row) {
        if (auto d = e.value_exact<double>()) v.push_back(*d);
        else if (auto w = e.value_exact<int64_t>()) v.push_back(static_cast<double>(*w));
        else throw SceneError(key(k) + "[" + std::to_string(r) + "]", "must contain numbers only");
      }
      out.push_back(std::move(v));
    }
    return out;
  }
  void mark(const std::string& k) { used_.insert(k); }
  void finish() const {
    for (const auto& [k, v] : t_) {
      const std::string ks(k.str());
      if (!used_.count(ks)) throw SceneError(key(ks), "unknown key");
    }
  }

 private:
  const toml::table& t_;
  std::string prefix_;
  std::set<std::string> used_;
};

const toml::table& subtable(const toml::table& root, const std::string& name, const toml::table& empty) {
  const auto* n = root.get(name);
  if (!n) return empty;
  const auto* t = n->as_table();
  if (!t) throw SceneError(name, "must be a table ([" + name + "])");
  return *t;
}

const toml::array* table_array(const toml::table& root, const std::string& name) {
  const auto* n = root.get(name);
  if (!n) return nullptr;
  const auto* a = n->as_array();
  if (!a || !a->is_array_of_tables()) throw SceneError(name, "must be an array of tables ([[" + name + "]])");
  return a;
}

void apply_override(toml::table& root, const std::string& ov) {
  const auto eq = ov.find('=');
  if (eq == std::string::npos || eq == 0) throw SceneError(ov, "override must look like key=value");
  const std::string path = ov.substr(0, eq), value = ov.substr(eq + 1);
  // parse the value as TOML; a bare word becomes a string
  toml::table vt;
  try {
    vt = toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
    vt = toml::table{{"v", value}};
  }
  std::vector<std::string> parts;
  std::stringstream ss(path);
  for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
  toml::node* cur = &root;
  for (std::size_t q = 0; q + 1 < parts.size(); ++q) {
    const auto& part = parts[q];
    if (auto* t = cur->as_table()) {
      if (!t->contains(part)) t->insert(part, toml::table{});
      cur = t->get(part);
    } else if (auto* a = cur->as_array()) {
      std::size_t idx = 0;
      try {
        idx = std::stoul(part);
      } catch (...) {
        throw SceneError(path, "'" + part + "' must be an index into the array");
      }
      if (idx >= a->size()) throw SceneError(path, "index " + part + " is past the end of the array");
      cur = a->get(idx);
    } else {
      throw SceneError(path, "'" + part + "' is not a table");
    }
  }
  auto* t = cur->as_table();
  if (!t) throw SceneError(path, "parent is not a table");
  t->insert_or_assign(parts.back(), *vt.get("v"));
}

void need(bool ok, const std::string& key, const std::string& what) {
  if (!ok) throw SceneError(key, what);
}

std::string fmt(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

Scene build(const toml::table& root, const std::string& source) {
  Scene sc;
  sc.source = source;
  Reader top(root, "");
  sc.name = top.str("name", "scene");
  sc.description = top.str("description", "");
  const toml::table empty;
  for (const char* t : {"grid", "model", "boundary", "time", "record"}) top.mark(t);
  for (const char* t : {"constraint", "object", "disturbance"}) top.mark(t);
  top.finish();

  {
    Reader g(subtable(root, "grid", empty), "grid");
    sc.params.nx = static_cast<int>(g.integer("nx", 50));
    sc.params.ny = static_cast<int>(g.integer("ny", 50));
    sc.params.h = g.num("h", 1.0);
    sc.params.diagonals = g.boolean("diagonals", true);
    g.finish();
    // the grid first: later keys (centres, probes) are checked against it
    need(sc.params.nx >= 3, "grid.nx", "must be >= 3, got " + std::to_string(sc.params.nx));
    need(sc.params.ny >= 3, "grid.ny", "must be >= 3, got " + std::to_string(sc.params.ny));
    need(sc.params.h > 0 && std::isfinite(sc.params.h), "grid.h", "must be > 0, got " + fmt(sc.params.h));
  }
  {
    Reader m(subtable(root, "model", empty), "model");
    const auto kind = m.choice("kind", "spring_mass", {"spring_mass", "height"});
    sc.model = kind == "height" ? ModelKind::height : ModelKind::spring_mass;
    sc.params.m = m.num("m", 4.0);
    sc.params.c = m.num("c", 7.0);
    sc.params.gamma = m.num("gamma", 0.05);
    sc.params.s = m.num("s", 1.0);
    const auto is = m.choice("inv_sqrt", "exact", {"exact", "fast"});
    sc.params.inv_sqrt = is == "fast" ? InvSqrtKind::fast : InvSqrtKind::exact;
    sc.params.newton_iterations = static_cast<int>(m.integer("newton_iterations", 1));
    sc.params.paper_stretch = m.choice("stretch", "stable", {"stable", "paper"}) == "paper";
    const auto pr = m.choice("precision", "double", {"double", "float"});
    sc.precision = pr == "float" ? Precision::float32 : Precision::float64;
    m.finish();
  }
  {
    Reader b(subtable(root, "boundary", empty), "boundary");
    const std::vector<std::string> kinds{"fixed", "vertical", "periodic", "half_cell"};
    const auto all = b.choice("kind", "fixed", kinds);
    const char* sides[4] = {"west", "east", "south", "north"};
    for (int q = 0; q < 4; ++q) {
      const auto v = b.choice(sides[q], all, kinds);
      parse_edge_kind(v, sc.params.edges[q]);
    }
    b.finish();
  }
  {
    Reader t(subtable(root, "time", empty), "time");
    sc.time.dt = t.num("dt", 0.4);
    sc.time.t_end = t.num("t_end", 40.0);
    sc.time.integrator = t.str("integrator", "symplectic_euler");
    sc.time.rtol = t.num("rtol", 1e-6);
    sc.time.atol = t.num("atol", 1e-9);
    sc.time.max_steps = t.integer("max_steps", 10'000'000);
    sc.time.energy_bound = t.num("energy_bound", 0.0);
    t.finish();
  }
  {
    Reader r(subtable(root, "record", empty), "record");
    sc.record.series_dt = r.num("series_dt", 0.0);
    sc.record.snapshots = r.numbers("snapshots", {}, 0);
    for (const auto& p : r.rows("probes", 2)) sc.record.probes.push_back({p[0], p[1]});
    sc.record.positions = r.boolean("positions", true);
    sc.record.normals = r.boolean("normals", false);
    r.finish();
  }
  const double cx = 0.5 * (sc.params.nx - 1) * sc.params.h, cy = 0.5 * (sc.params.ny - 1) * sc.params.h;
  if (const auto* arr = table_array(root, "constraint")) {
    for (std::size_t q = 0; q < arr->size(); ++q) {
      Reader c(*(*arr)[q].as_table(), "constraint[" + std::to_string(q) + "]");
      ConstraintSpec s;
      s.kind = c.choice("kind", "fixed", {"fixed", "vertical"}) == "fixed" ? ConstraintKind::fixed
                                                                          : ConstraintKind::vertical;
      const auto sh = c.choice("shape", "disc", {"disc", "rect", "all", "mask"});
      s.shape = sh == "disc" ? ShapeKind::disc : sh == "rect" ? ShapeKind::rect : sh == "all" ? ShapeKind::all
                                                                                             : ShapeKind::mask;
      auto ctr = c.numbers("center", {cx, cy}, 2);
      s.center = {ctr[0], ctr[1]};
      s.radius = c.num("radius", 0.0);
      auto mn = c.numbers("min", {0, 0}, 2), mx = c.numbers("max", {0, 0}, 2);
      s.min = {mn[0], mn[1]};
      s.max = {mx[0], mx[1]};
      s.mask_file = c.str("file", "");
      if (s.shape == ShapeKind::disc) need(s.radius > 0, c.key("radius"), "a disc needs radius > 0");
      if (s.shape == ShapeKind::rect)
        need(s.max[0] >= s.min[0] && s.max[1] >= s.min[1], c.key("max"), "a rect needs max >= min");
      if (s.shape == ShapeKind::mask) {
        need(!s.mask_file.empty(), c.key("file"), "a mask needs file = \"image.pgm\"");
        // relative to the scene file
        if (s.mask_file[0] != '/' && source.find('/') != std::string::npos)
          s.mask_file = source.substr(0, source.rfind('/') + 1) + s.mask_file;
      }
      c.finish();
      sc.constraints.push_back(s);
    }
  }
  if (const auto* arr = table_array(root, "object")) {
    for (std::size_t q = 0; q < arr->size(); ++q) {
      Reader o(*(*arr)[q].as_table(), "object[" + std::to_string(q) + "]");
      ObjectSpec s;
      s.shape = o.choice("shape", "sphere", {"sphere", "box"}) == "sphere" ? ObjectShape::sphere : ObjectShape::box;
      s.radius = o.num("radius", 2.0);
      auto hs = o.numbers("half_size", {2, 2, 2}, 3);
      s.half_size = {hs[0], hs[1], hs[2]};
      for (const auto& p : o.rows("path", 4)) s.path.push_back({p[0], p[1], p[2], p[3]});
      need(!s.path.empty(), o.key("path"), "an object needs a path of [t, x, y, z] keyframes");
      for (std::size_t k = 1; k < s.path.size(); ++k)
        need(s.path[k][0] > s.path[k - 1][0], o.key("path"), "keyframe times must increase");
      if (s.shape == ObjectShape::sphere) need(s.radius > 0, o.key("radius"), "must be > 0");
      else need(hs[0] > 0 && hs[1] > 0 && hs[2] > 0, o.key("half_size"), "must be > 0");
      o.finish();
      sc.objects.push_back(s);
    }
  }
  if (const auto* arr = table_array(root, "disturbance")) {
    for (std::size_t q = 0; q < arr->size(); ++q) {
      Reader d(*(*arr)[q].as_table(), "disturbance[" + std::to_string(q) + "]");
      DisturbanceSpec s;
      const auto k = d.choice("kind", "velocity", {"velocity", "position", "force"});
      s.kind = k == "velocity" ? DisturbanceKind::velocity : k == "position" ? DisturbanceKind::position
                                                                              : DisturbanceKind::force;
      s.t = d.num("t", 0.0);
      auto ctr = d.numbers("center", {cx, cy}, 2);
      s.center = {ctr[0], ctr[1]};
      s.radius = d.num("radius", 2.0);
      s.amplitude = d.num("amplitude", 1.0);
      auto dir = d.numbers("direction", {0, 0, 1}, 3);
      s.direction = {dir[0], dir[1], dir[2]};
      s.duration = d.num("duration", s.kind == DisturbanceKind::force ? sc.time.dt : 0.0);
      s.cutoff = d.num("cutoff", 3.0);
      need(s.radius >= 0, d.key("radius"), "must be >= 0 (0 = a single node), got " + fmt(s.radius));
      need(s.cutoff > 0, d.key("cutoff"), "must be > 0");
      need(s.t >= 0, d.key("t"), "must be >= 0");
      const double X = (sc.params.nx - 1) * sc.params.h, Y = (sc.params.ny - 1) * sc.params.h;
      need(s.center[0] >= 0 && s.center[0] <= X && s.center[1] >= 0 && s.center[1] <= Y, d.key("center"),
           "(" + fmt(s.center[0]) + ", " + fmt(s.center[1]) + ") is outside the grid [0, " + fmt(X) + "] x [0, " +
               fmt(Y) + "]");
      if (s.kind == DisturbanceKind::force) need(s.duration > 0, d.key("duration"), "a force needs duration > 0");
      d.finish();
      sc.disturbances.push_back(s);
    }
  }
  validate_scene(sc);
  return sc;
}

}  // namespace

void validate_scene(const Scene& sc) {
  const auto& p = sc.params;
  need(p.nx >= 3, "grid.nx", "must be >= 3, got " + std::to_string(p.nx));
  need(p.ny >= 3, "grid.ny", "must be >= 3, got " + std::to_string(p.ny));
  need(static_cast<long>(p.nx) * p.ny <= (1L << 26), "grid.nx", "grid too large (nx*ny > 2^26)");
  need(p.h > 0 && std::isfinite(p.h), "grid.h", "must be > 0, got " + fmt(p.h));
  need(p.m > 0 && std::isfinite(p.m), "model.m", "must be > 0, got " + fmt(p.m));
  need(p.c >= 0 && std::isfinite(p.c), "model.c", "must be >= 0, got " + fmt(p.c));
  need(p.gamma >= 0 && std::isfinite(p.gamma), "model.gamma", "must be >= 0, got " + fmt(p.gamma));
  need(p.s > 0 && std::isfinite(p.s), "model.s", "must be > 0, got " + fmt(p.s));
  need(p.newton_iterations >= 0 && p.newton_iterations <= 4, "model.newton_iterations",
       "must be in 0..4, got " + std::to_string(p.newton_iterations));
  need(sc.time.dt > 0 && std::isfinite(sc.time.dt), "time.dt", "must be > 0, got " + fmt(sc.time.dt));
  need(sc.time.t_end > 0 && std::isfinite(sc.time.t_end), "time.t_end", "must be > 0, got " + fmt(sc.time.t_end));
  need(sc.time.rtol > 0, "time.rtol", "must be > 0");
  need(sc.time.atol > 0, "time.atol", "must be > 0");
  need(sc.time.max_steps > 0, "time.max_steps", "must be > 0");
  need(sc.time.energy_bound >= 0, "time.energy_bound", "must be >= 0 (0 = none)");
  need(sc.record.series_dt >= 0, "record.series_dt", "must be >= 0 (0 = every dt)");
  for (std::size_t k = 0; k < sc.record.snapshots.size(); ++k)
    need(sc.record.snapshots[k] >= 0 && sc.record.snapshots[k] <= sc.time.t_end * (1 + 1e-12),
         "record.snapshots[" + std::to_string(k) + "]", "must be within [0, t_end = " + fmt(sc.time.t_end) + "]");
  const double X = (p.nx - 1) * p.h, Y = (p.ny - 1) * p.h;
  for (std::size_t k = 0; k < sc.record.probes.size(); ++k) {
    const auto& q = sc.record.probes[k];
    need(q[0] >= 0 && q[0] <= X && q[1] >= 0 && q[1] <= Y, "record.probes[" + std::to_string(k) + "]",
         "is outside the grid");
  }
  for (int axis = 0; axis < 2; ++axis) {
    const bool a = p.edges[2 * axis] == EdgeKind::periodic, b = p.edges[2 * axis + 1] == EdgeKind::periodic;
    need(a == b, axis == 0 ? "boundary.west" : "boundary.south",
         std::string("periodic must be set on both ") + (axis == 0 ? "west and east" : "south and north") +
             " edges");
  }
  // node-level consistency (contradicting constraints, masks, height model)
  Constraints cons(p, sc);
  if (sc.model == ModelKind::height && !cons.all_in_plane_held())
    throw SceneError("model.kind", "'height' needs every node vertical-only or fixed (add [[constraint]] kind = "
                                   "\"vertical\", shape = \"all\"); " +
                                       std::to_string(cons.free_count()) + " nodes are free");
}

Scene parse_scene(const std::string& text, const std::string& source, const std::vector<std::string>& overrides) {
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream m;
    m << e.description() << " (line " << e.source().begin.line << ")";
    throw SceneError(source, m.str());
  }
  for (const auto& ov : overrides) apply_override(root, ov);
  return build(root, source);
}

Scene load_scene(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path);
  if (!in) throw SceneError(path, "cannot read scene file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_scene(ss.str(), path, overrides);
}

nlohmann::json scene_to_json(const Scene& sc) {
  using nlohmann::json;
  const auto& p = sc.params;
  json j;
  j["name"] = sc.name;
  j["description"] = sc.description;
  j["source"] = sc.source;
  j["grid"] = {{"nx", p.nx}, {"ny", p.ny}, {"h", p.h}, {"diagonals", p.diagonals}};
  j["model"] = {{"kind", sc.model == ModelKind::height ? "height" : "spring_mass"},
                {"m", p.m},
                {"c", p.c},
                {"gamma", p.gamma},
                {"s", p.s},
                {"inv_sqrt", to_string(p.inv_sqrt)},
                {"newton_iterations", p.newton_iterations},
                {"stretch", p.paper_stretch ? "paper" : "stable"},
                {"precision", sc.precision == Precision::float32 ? "float" : "double"}};
  j["boundary"] = {{"west", to_string(p.edges[0])},
                   {"east", to_string(p.edges[1])},
                   {"south", to_string(p.edges[2])},
                   {"north", to_string(p.edges[3])}};
  j["time"] = {{"dt", sc.time.dt},         {"t_end", sc.time.t_end},         {"integrator", sc.time.integrator},
               {"rtol", sc.time.rtol},     {"atol", sc.time.atol},           {"max_steps", sc.time.max_steps},
               {"energy_bound", sc.time.energy_bound}};
  j["record"] = {{"series_dt", sc.record.series_dt},
                 {"snapshots", sc.record.snapshots},
                 {"probes", sc.record.probes},
                 {"positions", sc.record.positions},
                 {"normals", sc.record.normals}};
  j["constraint"] = json::array();
  for (const auto& c : sc.constraints) {
    const char* shapes[] = {"disc", "rect", "all", "mask"};
    j["constraint"].push_back({{"kind", c.kind == ConstraintKind::fixed ? "fixed" : "vertical"},
                               {"shape", shapes[static_cast<int>(c.shape)]},
                               {"center", c.center},
                               {"radius", c.radius},
                               {"min", c.min},
                               {"max", c.max},
                               {"file", c.mask_file}});
  }
  j["object"] = json::array();
  for (const auto& o : sc.objects)
    j["object"].push_back({{"shape", o.shape == ObjectShape::sphere ? "sphere" : "box"},
                           {"radius", o.radius},
                           {"half_size", o.half_size},
                           {"path", o.path}});
  j["disturbance"] = json::array();
  for (const auto& d : sc.disturbances) {
    const char* kinds[] = {"velocity", "position", "force"};
    j["disturbance"].push_back({{"kind", kinds[static_cast<int>(d.kind)]},
                                {"t", d.t},
                                {"center", d.center},
                                {"radius", d.radius},
                                {"amplitude", d.amplitude},
                                {"direction", d.direction},
                                {"duration", d.duration},
                                {"cutoff", d.cutoff}});
  }
  return j;
}

}  // namespace wavetank
