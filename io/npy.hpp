// NumPy .npy files of float64 C-order arrays, so numpy.load reads results
// directly.
//
// Reading validates the whole header before anything is allocated or read:
// the magic, the version (1.0, 2.0, 3.0), the header length against the
// file, the header dict (exactly 'descr': '<f8', 'fortran_order': False and
// 'shape': a tuple of non-negative integers, each and their product checked
// for overflow) and header + product x 8 bytes against the file's size; a
// bad file is an NpyError naming the file and what was expected.
//
// Writing: write_npy writes a whole array at once; NpyStreamWriter appends
// frames (sub-arrays along the first axis) as they come, with a header that
// has room for any final count, patched when the writer is closed, so a
// long run never holds its frames in memory.
#pragma once
#include <cstdint>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace wavetank {

class NpyError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct NpyHeader {
  std::vector<std::size_t> shape;
  std::size_t count = 0;        // product of shape (1 for a 0-d array)
  std::size_t data_offset = 0;  // where the float64 data start
};

// Parses and validates the header at the start of `bytes` (at least the
// whole header; a file's first bytes) of a file of `file_size` bytes; `name`
// is what messages call the file. Throws NpyError.
NpyHeader parse_npy_header(std::string_view bytes, std::uint64_t file_size, const std::string& name);
// The header of the file at `path` (NpyError when it cannot be read or is bad).
NpyHeader read_npy_header(const std::string& path);

struct NpyArray {
  std::vector<std::size_t> shape;
  std::vector<double> data;
};
NpyArray read_npy(const std::string& path);  // float64 little-endian C-order only
// `n` frames from frame `first` along the first axis of a file whose header
// is `h` (read_npy_header): frame size = count / shape[0].
std::vector<double> read_npy_frames(const std::string& path, const NpyHeader& h, std::size_t first, std::size_t n);

void write_npy(const std::string& path, const std::vector<std::size_t>& shape, const double* data);

// An .npy file of frames of `frame_shape` appended one at a time; the
// first dimension is the number of frames appended when close() is called.
class NpyStreamWriter {
 public:
  NpyStreamWriter(const std::string& path, std::vector<std::size_t> frame_shape);
  NpyStreamWriter(NpyStreamWriter&&) noexcept = default;
  NpyStreamWriter& operator=(NpyStreamWriter&&) noexcept = default;
  ~NpyStreamWriter() = default;
  void append(const double* frame);
  // Patches the header with the final shape and closes the file (throws on a write error).
  void close();
  std::size_t frames() const { return frames_; }
  std::size_t frame_size() const { return frame_size_; }
  const std::string& path() const { return path_; }

 private:
  struct Closer {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  std::string path_;
  std::vector<std::size_t> frame_shape_;
  std::size_t frame_size_ = 1, frames_ = 0, header_size_ = 0;
  std::unique_ptr<std::FILE, Closer> f_;
};

}  // namespace wavetank
