// FFTW behind RAII owners: plans made once per (size, transform) and reused
// by every buffer of that shape (new-array execute), float and double.
// A SpectralGrid<T> owns one complex nx x ny buffer (row-major, x fastest)
// and transforms it in place along x then y with one of four 1-D kinds:
//   dft   Y_p = sum_j X_j exp(-+2 pi i j p / n)           (periodic axis)
//   dst1  FFTW RODFT00: Y_p = 2 sum_j X_j sin(pi (j+1)(p+1)/(n+1))  (fixed edges)
//   dct1  FFTW REDFT00: Y_p = X_0 + (-1)^p X_{n-1} + 2 sum_{j=1}^{n-2} X_j cos(pi j p/(n-1))
//         (walls through the edge nodes)
//   dct2  FFTW REDFT10: Y_p = 2 sum_j X_j cos(pi (j+1/2) p/n), back by REDFT01
//         (walls half a cell beyond the edge nodes)
// (FFTW manual, "What FFTW Really Computes"). forward() then backward()
// multiplies the data by norm() = prod over axes of n, 2(n+1), 2(n-1), 2n.
#pragma once
#include <complex>
#include <memory>

namespace wavetank {

enum class AxisTransform { dft, dst1, dct1, dct2 };
const char* to_string(AxisTransform t);

template <class T>
class SpectralGrid {
 public:
  SpectralGrid(int nx, int ny, AxisTransform tx, AxisTransform ty);
  ~SpectralGrid();
  SpectralGrid(const SpectralGrid&) = delete;
  SpectralGrid& operator=(const SpectralGrid&) = delete;

  std::complex<T>* data() { return data_; }
  const std::complex<T>* data() const { return data_; }
  int nx() const { return nx_; }
  int ny() const { return ny_; }
  std::size_t size() const { return static_cast<std::size_t>(nx_) * ny_; }
  void forward();
  void backward();
  double norm() const;

 private:
  struct Plans;
  int nx_, ny_;
  AxisTransform tx_, ty_;
  std::complex<T>* data_ = nullptr;
  std::shared_ptr<const Plans> plans_;
};

// 1-D normalisation factor of one axis transform of length n.
double axis_norm(AxisTransform t, int n);

}  // namespace wavetank
