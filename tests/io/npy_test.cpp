// .npy files (io/npy.hpp): every header is validated before anything is
// allocated, and results are streamed to disk as they come (ResultWriter,
// NpyStreamWriter), so a writer holds no frames in memory.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "io/npy.hpp"
#include "io/result_writer.hpp"

namespace wavetank {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("wt_npy_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d / name;
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

// The header of a file whose dict is `dict` (padded like numpy's), then `data` bytes.
std::string npy(const std::string& dict, std::size_t data, int major = 1) {
  std::string body = dict;
  const std::size_t prefix = major == 1 ? 10 : 12;
  while ((prefix + body.size() + 1) % 64) body += ' ';
  body += '\n';
  std::string s = std::string("\x93NUMPY", 6) + static_cast<char>(major) + '\0';
  const std::size_t len = body.size();
  s += static_cast<char>(len & 0xff);
  s += static_cast<char>((len >> 8) & 0xff);
  if (major > 1) s += std::string(2, '\0');
  return s + body + std::string(data, '\0');
}

std::string refusal(const std::string& bytes) {
  try {
    parse_npy_header(bytes, bytes.size(), "x.npy");
  } catch (const NpyError& e) {
    return e.what();
  }
  return "";
}

const char* kDict = "{'descr': '<f8', 'fortran_order': False, 'shape': %s, }";
std::string dict(const std::string& shape) {
  char buf[256];
  std::snprintf(buf, sizeof buf, kDict, shape.c_str());
  return buf;
}

TEST(Npy, RoundTripAndVersions) {
  const std::vector<double> v{1, 2, 3, 4, 5, 6};
  const auto p = scratch("rt.npy").string();
  write_npy(p, {2, 3}, v.data());
  const NpyArray a = read_npy(p);
  EXPECT_EQ(a.shape, (std::vector<std::size_t>{2, 3}));
  EXPECT_EQ(a.data, v);
  EXPECT_EQ(slurp(p).size() % 16, 0u);
  const std::string v2 = npy(dict("(2,)"), 16, 2);  // version 2.0: a 4-byte header length
  const auto h2 = parse_npy_header(v2, v2.size(), "v2.npy");
  EXPECT_EQ(h2.count, 2u);
  EXPECT_EQ(h2.data_offset, v2.size() - 16);
  EXPECT_EQ(h2.data_offset % 64, 0u);
  const std::string scalar = npy(dict("()"), 8);
  EXPECT_EQ(parse_npy_header(scalar, scalar.size(), "scalar.npy").count, 1u);
}

TEST(Npy, RefusesEveryBadHeaderBeforeAllocating) {
  EXPECT_NE(refusal(std::string(128, '\0')).find("no \\x93NUMPY magic"), std::string::npos);
  EXPECT_NE(refusal(npy(dict("(2, 4611686018427387904, 4611686018427387904)"), 0)).find("overflows"), std::string::npos);
  EXPECT_NE(refusal(npy(dict("(99999999999999999999999,)"), 0)).find("dimension overflows"), std::string::npos);
  EXPECT_NE(refusal(npy(dict("(1000, 10)"), 80)).find("needs 80000 bytes of data, the file has 80"), std::string::npos);
  EXPECT_NE(refusal(npy(dict("(3,)"), 25)).find("needs 24 bytes"), std::string::npos);  // trailing bytes too
  EXPECT_NE(refusal(npy("{'descr': '>f8', 'fortran_order': False, 'shape': (1,), }", 8)).find("'>f8'"),
            std::string::npos);
  EXPECT_NE(refusal(npy("{'descr': '<f8', 'fortran_order': True, 'shape': (1,), }", 8)).find("fortran_order"),
            std::string::npos);
  EXPECT_NE(refusal(npy(dict("(1)"), 8)).find("(n,)"), std::string::npos);
  EXPECT_NE(refusal(npy(dict("(-1,)"), 8)).find("non-negative integers"), std::string::npos);
  EXPECT_NE(refusal(npy(dict("(01,)"), 8)).find("leading zero"), std::string::npos);
  EXPECT_NE(refusal(npy("{'shape': (1,), 'fortran_order': False}", 8)).find("lacks"), std::string::npos);
  EXPECT_NE(refusal(npy(dict("(1,)") + " junk", 8)).find("after the header dict"), std::string::npos);
  std::string big = npy(dict("(1,)"), 8);
  big[8] = '\xff';
  big[9] = '\xff';  // a header length past the end of the file
  EXPECT_NE(refusal(big).find("claims 65535 bytes"), std::string::npos);
  std::string v9 = npy(dict("(1,)"), 8);
  v9[6] = 9;
  EXPECT_NE(refusal(v9).find("version 9.0"), std::string::npos);
  // every prefix of a valid file is refused, none crashes
  const std::string ok = npy(dict("(2, 3)"), 48);
  for (std::size_t n = 0; n < ok.size(); ++n) EXPECT_NE(refusal(ok.substr(0, n)), "") << n;
  EXPECT_EQ(refusal(ok), "");
}

TEST(Npy, ReadsOneFrameWithoutTheRest) {
  std::vector<double> v(5 * 4);
  for (std::size_t k = 0; k < v.size(); ++k) v[k] = static_cast<double>(k);
  const auto p = scratch("frames.npy").string();
  write_npy(p, {5, 2, 2}, v.data());
  const NpyHeader h = read_npy_header(p);
  EXPECT_EQ(read_npy_frames(p, h, 3, 1), (std::vector<double>{12, 13, 14, 15}));
  EXPECT_THROW(read_npy_frames(p, h, 4, 2), NpyError);
  EXPECT_THROW(read_npy_header(scratch("").string()), NpyError);  // a directory
}

TEST(NpyStream, HeaderPatchedAtClose) {
  const auto p = scratch("stream.npy").string();
  NpyStreamWriter w(p, {2, 3});
  const std::vector<double> frame{1, 2, 3, 4, 5, 6};
  for (int k = 0; k < 50; ++k) w.append(frame.data());
  EXPECT_EQ(w.frames(), 50u);
  w.close();
  const NpyArray a = read_npy(p);
  EXPECT_EQ(a.shape, (std::vector<std::size_t>{50, 2, 3}));
  EXPECT_EQ(a.data.size(), 300u);
  EXPECT_EQ(a.data[299], 6.0);
  const std::string bytes = slurp(p);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x93NUMPY\x01\x00", 8));
  EXPECT_NE(bytes.find("'shape': (50, 2, 3), }"), std::string::npos);
  EXPECT_EQ((bytes.size() - 300 * 8) % 64, 0u);
}

// The result writer: its memory is its buffers, whatever the number of
// frames; the frames are in the partial directory before the commit.
TEST(ResultWriterStream, FramesGoToDiskMemoryStaysFlat) {
  const fs::path dir = scratch("result");
  fs::remove_all(dir);
  ModelParams p;
  p.nx = 40;
  p.ny = 30;
  const std::size_t n = 40 * 30, frame = n * 8;
  std::vector<double> h(n, 0.5), pos(3 * n, 1.0), vel(3 * n, -2.0);
  ResultWriter w(io::OutputDir(dir.string(), false), p, 1);
  const std::string partial = fs::path(w.partial_path("heights.npy")).parent_path().string();
  std::size_t buffered_after_10 = 0;
  for (int k = 0; k < 200; ++k) {
    SeriesRow row;
    row.t = k;
    row.probes = {0.25};
    w.series(row);
    w.frame(k, k, h.data(), pos.data(), nullptr, vel.data());
    if (k == 9) buffered_after_10 = w.buffered_bytes();
  }
  EXPECT_EQ(w.buffered_bytes(), buffered_after_10);
  EXPECT_LE(w.buffered_bytes(), std::size_t(1) << 20);
  // 200 frames of heights (and of positions) already on disk, less what one stdio buffer holds
  EXPECT_GE(fs::file_size(partial + "/heights.npy"), 199 * frame - BUFSIZ);
  EXPECT_GE(fs::file_size(partial + "/positions.npy"), 199 * 3 * frame - BUFSIZ);
  EXPECT_GE(fs::file_size(partial + "/velocities.npy"), 199 * 3 * frame - BUFSIZ);
  // velocities come with every frame or with none
  EXPECT_THROW(w.snapshot(200, 200, h.data(), pos.data(), nullptr), std::logic_error);
  EXPECT_FALSE(fs::exists(dir));
  w.commit({{"kind", "test"}});
  const ResultData r = read_result(dir.string());
  EXPECT_EQ(r.nx, 40);
  EXPECT_EQ(r.ny, 30);
  ASSERT_EQ(r.times.size(), 200u);
  EXPECT_EQ(r.times[199], 199.0);
  EXPECT_EQ(read_npy_header(dir.string() + "/positions.npy").shape, (std::vector<std::size_t>{200, 30, 40, 3}));
  EXPECT_FALSE(fs::exists(dir / "normals.npy"));
  EXPECT_EQ(read_npy_header(dir.string() + "/velocities.npy").shape, (std::vector<std::size_t>{200, 30, 40, 3}));
  std::ifstream series(dir / "series.csv");
  std::string head, first;
  std::getline(series, head);
  std::getline(series, first);
  EXPECT_EQ(head.substr(0, 7), "t,step,");
  EXPECT_NE(head.find("probe0_height"), std::string::npos);
  EXPECT_EQ(first.substr(0, 4), "0,0,");
  EXPECT_EQ(first.substr(first.size() - 5), ",0.25");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace wavetank
