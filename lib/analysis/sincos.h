#pragma once
// lib/analysis only. Sines and cosines of many angles at once, for the joint angles of a block of
// samples before forward kinematics: glibc's sincos is one call per angle (8 % of an analysis'
// instructions), this is a loop the compiler vectorises.
//
// Accuracy: within 2 ulp of the true values for |x| ≤ 1e5 rad (Cody-Waite reduction by π/2 in three
// parts, Taylor polynomials on [−π/4, π/4] to x^15 and x^16, whose truncation is below 0.5 ulp there).
// Larger angles (no joint turns that far) take std::sin and std::cos; NaN gives NaN.

#include <span>

namespace zmpkit {

/// s[i] = sin(x[i]), c[i] = cos(x[i]).
/// @pre s and c are as long as x.
void SinCos(std::span<const double> x, std::span<double> s, std::span<double> c);

}  // namespace zmpkit
