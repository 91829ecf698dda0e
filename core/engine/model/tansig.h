#pragma once
// The hyperbolic tangent of a block of net inputs, vectorised: the hot loop of every network.

#include <Eigen/Core>

namespace airmotor {

/// Replaces every element x of `a` by tanh(x): tanh|x| = (1 - e^-2|x|) / (1 + e^-2|x|) with
/// Eigen's packet exp, and x - x^3/3 + 2x^5/15 for |x| < 0.01, where the quotient would lose
/// relative accuracy. Error against std::tanh: at most 6e-16 absolute and 6e-14 relative
/// (test_mlp checks both over [-20, 20]); NaN stays NaN, +-inf gives +-1. About 4x faster than
/// std::tanh with AVX2, where Eigen's exp is 4 doubles wide.
/// (A vector binds as a one-column matrix.)
void tansigInPlace(Eigen::Ref<Eigen::MatrixXd> a);

}  // namespace airmotor
