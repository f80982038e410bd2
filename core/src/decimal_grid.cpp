#include "mamp/core/decimal_grid.h"

#include <algorithm>
#include <cmath>

namespace mamp {

DecimalGrid DecimalGrid::forExtent(double extent) {
  const int exponent = static_cast<int>(std::floor(std::log10(std::max(extent, 1e-300) * 1e-6)));
  return DecimalGrid(std::clamp(exponent, -22, 22));
}

DecimalGrid::DecimalGrid(int exponent)
    : exponent_(exponent), step_(std::pow(10.0, exponent)), inverse_(std::pow(10.0, -exponent)) {}

double DecimalGrid::snap(double value) const {
  // Dividing an integer by an exact power of ten rounds correctly: the result is the double
  // nearest the decimal. (Multiplying by the step, 10^k with k < 0, is not exact.)
  if (exponent_ < 0) return std::round(value * inverse_) / inverse_;
  return std::round(value / step_) * step_;
}

Vec2 DecimalGrid::snap(const Vec2& point) const {
  return {snap(point.x()), snap(point.y())};
}

long long DecimalGrid::index(double value) const {
  return exponent_ < 0 ? std::llround(value * inverse_) : std::llround(value / step_);
}

double DecimalGrid::value(long long index) const {
  return exponent_ < 0 ? static_cast<double>(index) / inverse_ : static_cast<double>(index) * step_;
}

}  // namespace mamp
