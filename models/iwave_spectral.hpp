// iWave's exact (spectral) operator f = -g L z through FFTW, on a tank whose
// every axis is periodic or walled by one kind of reflecting wall at both
// ends (docs/theory.md s.11):
//   periodic   the DFT (r2c / c2r for a periodic tank, R2HC / HC2R along
//              a periodic axis of a walled one): k = 2 pi p / (n h);
//   half_cell  the mirror plane through the edge nodes (the lattice's and
//              the wave equation's half-cell edge): the even extension of
//              period 2 (n - 1) is diagonal in DCT-I (REDFT00),
//              k = pi p / ((n - 1) h);
//   vertical   the mirror plane half a cell beyond the edge nodes (the wave
//              equation's vertical edge, the shallow-water cell face): period
//              2 n, DCT-II forward and DCT-III back (REDFT10 / REDFT01),
//              k = pi p / (n h).
// In each basis the even extension of z is a sum of cos(k x) (times e^{i k y}
// or cos(k y)), on which L is exactly S(|k|): the symbol is multiplied
// mode by mode. Plans are made once with FFTW_ESTIMATE (reproducible runs).
#pragma once
#include <memory>

#include "models/iwave_operator.hpp"
#include "models/params.hpp"

namespace wavetank {

enum class IwaveAxis { periodic, node_wall, face_wall };

// The basis of an axis with edges (lo, hi); false when there is none (a
// fixed or absorbing edge, or two different walls).
bool iwave_axis(EdgeKind lo, EdgeKind hi, IwaveAxis& axis);
// The wavenumber of basis index p on an axis of n nodes of step h.
double iwave_axis_k(IwaveAxis axis, int n, double h, int p);

template <class T>
class IwaveSpectral {
 public:
  // p's edges must have a basis on both axes (iwave_axis).
  IwaveSpectral(const IwaveOperatorSpec& s, const ModelParams& p);
  ~IwaveSpectral();
  IwaveSpectral(const IwaveSpectral&) = delete;
  IwaveSpectral& operator=(const IwaveSpectral&) = delete;
  // f = -g L zm (zm already masked; f may be zm). Not re-entrant.
  void apply(const T* zm, T* f);
  bool circulant() const { return circulant_; }  // every axis periodic

 private:
  struct Plans;
  std::unique_ptr<Plans> plans_;
  bool circulant_ = false;
};

}  // namespace wavetank
