#include "model/tansig.h"

#include <algorithm>

namespace airmotor {

namespace {

constexpr Eigen::Index kTanhChunk = 64;  // elements per step: the temporaries stay on the stack
using Chunk = Eigen::Array<double, Eigen::Dynamic, 1, 0, kTanhChunk, 1>;

void tansigContiguous(double* x, Eigen::Index n) {
  for (Eigen::Index i = 0; i < n; i += kTanhChunk) {
    Eigen::Map<Eigen::ArrayXd> v(x + i, std::min(kTanhChunk, n - i));
    const Chunk magnitude = v.abs();
    const Chunk t = (-2.0 * magnitude).exp();
    const Chunk square = v * v;
    v = (magnitude < 0.01)
            .select(v * (1.0 - square * (1.0 / 3.0 - square * (2.0 / 15.0))),
                    (1.0 - t) / (1.0 + t) * v.sign());
  }
}

}  // namespace

void tansigInPlace(Eigen::Ref<Eigen::MatrixXd> a) {
  for (Eigen::Index c = 0; c < a.cols(); ++c)
    tansigContiguous(a.col(c).data(), a.rows());
}

}  // namespace airmotor
