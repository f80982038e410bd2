// A decimal grid for snapping coordinates that come from single-precision meshes: points that
// should coincide (the top and bottom faces of an extrusion, neighbouring triangles) then share
// exact coordinates, and the numbers print short ("2.01", not "2.0099999").
#pragma once

#include "mamp/core/math.h"

namespace mamp {

class DecimalGrid {
 public:
  /// The grid of step 10^k with k the largest integer for which 10^k <= 1e-6 * `extent` (so the
  /// step lies between 1e-7 and 1e-6 of the extent; single-precision floats carry about 1e-7).
  /// k is kept within [-22, 22], where powers of ten are exact doubles.
  static DecimalGrid forExtent(double extent);

  explicit DecimalGrid(int exponent = 0);

  int exponent() const { return exponent_; }
  double step() const { return step_; }

  /// The nearest grid value: the double nearest to the decimal, so that it prints short.
  double snap(double value) const;
  Vec2 snap(const Vec2& point) const;

  /// The grid point's integer coordinate (round(value / step)), and back.
  long long index(double value) const;
  double value(long long index) const;

 private:
  int exponent_ = 0;
  double step_ = 1.0;
  double inverse_ = 1.0;  // 10^-k, exact for k < 0
};

}  // namespace mamp
