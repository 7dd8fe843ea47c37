// The estimator proper: a coefficient table applied to a ship (section 7 of the specification).
//
// For a ship, the 34 geometry variables (tables/geometry_variables.hpp) give the series
// coefficients X0..K5 (evaluate_series: each is the table's linear combination of variables),
// and the Fourier series give C(psi) at any angle:
//     C_X(psi) = sum_i X_i cos(i psi),   C_Y, C_N, C_K(psi) = sum_i c_i sin(i psi)
// (X0 is the i = 0 term). The series are even (C_X) and odd (the others) in psi, so they carry the
// mirror rule of section 1 by themselves: no case distinction at 180 degrees.
//
// The harmonics are computed from sin psi and cos psi (sin_cos_deg, exact at multiples of 90
// degrees) with the Chebyshev recurrences cos((k+1)psi) = 2 cos psi cos(k psi) - cos((k-1)psi),
// and the same for sin: a few ulp from evaluating each sin(k psi) directly, and several times
// faster, which matters for the time-series loads. Each sum is taken in ascending harmonic.
//
// Extrapolation: a regenerated table stores each variable's range over its fitting sample
// (CoefficientTable::ranges); a ship with a variable outside it gets one warning per variable.
// The shipped Table 4 stores no ranges (tables/fujiwara1998.md): the method says once that no
// range check is possible.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "estimate/wind_coefficient_method.hpp"
#include "tables/coefficient_table.hpp"
#include "tables/geometry_variables.hpp"

namespace windcoef {

// "ship 'S1': A_L/(L*B) = 2.31 is outside the table's sample range 0.81..1.92 (extrapolation)".
std::string describe_range_violation(const std::string& ship_id, const std::string& table_name,
                                     const RangeViolation& v);

// The coefficients of a ship from its series coefficients, at any psi.
class SeriesShipCoefficients final : public ShipCoefficients {
 public:
  explicit SeriesShipCoefficients(const SeriesCoefficients& series);
  [[nodiscard]] WindCoefficients at(double psi_deg) const override;
  [[nodiscard]] WindCoefficients at(double psi_deg, const SinCos& sin_cos_psi) const override;
  using ShipCoefficients::at;

 private:
  // By harmonic k = 0..max: the coefficients of cos(k psi) in C_X and of sin(k psi) in C_Y, C_N,
  // C_K (Coefficient order), 0 where the table has no such term.
  std::vector<std::array<double, 4>> coefficients_;
};

// A table as a WindCoefficientMethod. The table is validated (validate_table) on construction.
std::unique_ptr<WindCoefficientMethod> make_table_method(CoefficientTable table);

}  // namespace windcoef
