// XdmfSeriesWriter (xdmf.hpp).
#include "io/xdmf.hpp"

#include <hdf5.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace wavetank::io {

namespace {

constexpr const char* kMarker = "wavetank";
constexpr const char* kXdmfComment = "<!-- written by wavetank -->";

// HDF5 prints its error stack to stderr by default; every failure here is
// reported once, as an exception naming what failed.
void quiet_hdf5() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

hid_t check(hid_t id, const std::string& what) {
  if (id < 0) throw std::runtime_error("HDF5: cannot " + what);
  return id;
}
void check(herr_t rc, const std::string& what, int) {
  if (rc < 0) throw std::runtime_error("HDF5: cannot " + what);
}

// Closes an HDF5 handle with the matching H5?close when it leaves scope.
struct Handle {
  hid_t id;
  herr_t (*close)(hid_t);
  ~Handle() {
    if (id >= 0) close(id);
  }
};

void write_dataset(hid_t loc, const std::string& name, hid_t mem_type, hid_t file_type,
                   const std::vector<hsize_t>& dims, const void* data) {
  Handle space{check(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), "create a dataspace"),
               H5Sclose};
  Handle set{check(H5Dcreate2(loc, name.c_str(), file_type, space.id, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                   "create the dataset " + name),
             H5Dclose};
  check(H5Dwrite(set.id, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "write the dataset " + name, 0);
}

void write_attribute(hid_t loc, const char* name, hid_t type, const void* data) {
  Handle space{check(H5Screate(H5S_SCALAR), "create a dataspace"), H5Sclose};
  Handle a{check(H5Acreate2(loc, name, type, space.id, H5P_DEFAULT, H5P_DEFAULT), std::string("create ") + name),
           H5Aclose};
  check(H5Awrite(a.id, type, data), std::string("write ") + name, 0);
}

std::string frame_group(std::size_t k) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "/frames/%06zu", k);
  return buf;
}

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

}  // namespace

XdmfSeriesWriter::XdmfSeriesWriter(const std::string& h5_path, int nx, int ny,
                                   const std::vector<std::array<int, 3>>& tris)
    : nx_(nx), ny_(ny), triangles_(tris.size()) {
  quiet_hdf5();
  file_ = check(H5Fcreate(h5_path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), "create " + h5_path);
  Handle str{check(H5Tcopy(H5T_C_S1), "copy a string type"), H5Tclose};
  check(H5Tset_size(str.id, std::char_traits<char>::length(kMarker)), "size a string type", 0);
  write_attribute(file_, "written_by", str.id, kMarker);
  write_attribute(file_, "nx", H5T_NATIVE_INT, &nx_);
  write_attribute(file_, "ny", H5T_NATIVE_INT, &ny_);
  static_assert(sizeof(std::array<int, 3>) == 3 * sizeof(int), "triangles are packed int triples");
  write_dataset(file_, "topology", H5T_NATIVE_INT, H5T_STD_I32LE, {tris.size(), 3}, tris.data());
  Handle g{check(H5Gcreate2(file_, "frames", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "create /frames"), H5Gclose};
}

XdmfSeriesWriter::~XdmfSeriesWriter() {
  if (file_ >= 0) H5Fclose(file_);
}

void XdmfSeriesWriter::frame(double t, const double* heights, const double* pos, const double* nrm,
                             const double* vel) {
  if (velocity_ < 0) velocity_ = vel != nullptr;
  if (velocity_ != (vel != nullptr))
    throw std::logic_error("XdmfSeriesWriter: every frame has velocities or none does");
  const std::string name = frame_group(times_.size());
  Handle g{check(H5Gcreate2(file_, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "create " + name),
           H5Gclose};
  const hsize_t n = static_cast<hsize_t>(nx_) * ny_;
  write_dataset(g.id, "positions", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, {n, 3}, pos);
  write_dataset(g.id, "height", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, {n}, heights);
  write_dataset(g.id, "normal", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, {n, 3}, nrm);
  if (vel) write_dataset(g.id, "velocity", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, {n, 3}, vel);
  times_.push_back(t);
}

void XdmfSeriesWriter::finish(const std::string& xdmf_path, const std::string& h5_name) {
  write_dataset(file_, "time", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, {times_.size()}, times_.data());
  const hid_t f = file_;
  file_ = -1;
  check(H5Fclose(f), "close the HDF5 file", 0);

  const std::string h5 = xml_escape(h5_name);
  const std::size_t n = static_cast<std::size_t>(nx_) * ny_;
  auto item = [&](const std::string& dims, const char* type, int precision, const std::string& path) {
    return "<DataItem Dimensions=\"" + dims + "\" NumberType=\"" + type + "\" Precision=\"" +
           std::to_string(precision) + "\" Format=\"HDF\">" + h5 + ":" + path + "</DataItem>";
  };
  std::ofstream x(xdmf_path, std::ios::binary | std::ios::trunc);
  if (!x) throw std::runtime_error("cannot write " + xdmf_path);
  x << "<?xml version=\"1.0\" ?>\n" << kXdmfComment << "\n<Xdmf Version=\"3.0\">\n <Domain>\n"
    << "  <Grid Name=\"surface\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (std::size_t k = 0; k < times_.size(); ++k) {
    char t[40];
    std::snprintf(t, sizeof t, "%.17g", times_[k]);
    const std::string g = frame_group(k);
    x << "   <Grid Name=\"frame " << k << "\" GridType=\"Uniform\">\n    <Time Value=\"" << t << "\"/>\n"
      << "    <Topology TopologyType=\"Triangle\" NumberOfElements=\"" << triangles_ << "\">\n     "
      << item(std::to_string(triangles_) + " 3", "Int", 4, "/topology") << "\n    </Topology>\n"
      << "    <Geometry GeometryType=\"XYZ\">\n     " << item(std::to_string(n) + " 3", "Float", 8, g + "/positions")
      << "\n    </Geometry>\n";
    const char* attrs[3][3] = {{"height", "Scalar", ""}, {"normal", "Vector", " 3"}, {"velocity", "Vector", " 3"}};
    for (int q = 0; q < (velocity_ == 1 ? 3 : 2); ++q) {
      const auto& a = attrs[q];
      x << "    <Attribute Name=\"" << a[0] << "\" AttributeType=\"" << a[1] << "\" Center=\"Node\">\n     "
        << item(std::to_string(n) + a[2], "Float", 8, g + "/" + a[0]) << "\n    </Attribute>\n";
    }
    x << "   </Grid>\n";
  }
  x << "  </Grid>\n </Domain>\n</Xdmf>\n";
  if (!x.flush()) throw std::runtime_error("write failed: " + xdmf_path);
}

bool is_wavetank_h5(const std::string& path) {
  quiet_hdf5();
  if (H5Fis_hdf5(path.c_str()) <= 0) return false;
  Handle f{H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  if (f.id < 0 || H5Aexists(f.id, "written_by") <= 0) return false;
  Handle a{H5Aopen(f.id, "written_by", H5P_DEFAULT), H5Aclose};
  if (a.id < 0) return false;
  Handle type{H5Aget_type(a.id), H5Tclose};
  if (type.id < 0 || H5Tget_class(type.id) != H5T_STRING || H5Tis_variable_str(type.id) > 0) return false;
  const std::size_t len = H5Tget_size(type.id);
  if (len != std::char_traits<char>::length(kMarker)) return false;
  std::string s(len, '\0');
  return H5Aread(a.id, type.id, s.data()) >= 0 && s == kMarker;
}

bool is_wavetank_xdmf(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::string first, second;
  return std::getline(f, first) && first.rfind("<?xml", 0) == 0 && std::getline(f, second) && second == kXdmfComment;
}

}  // namespace wavetank::io
