#include "model/mlp.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <sstream>

#include "common/random.h"
#include "model/tansig.h"

namespace airmotor {
namespace {

using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using ConstWeights = Eigen::Map<const RowMajorMatrix>;
using ConstVector = Eigen::Map<const Eigen::VectorXd>;

// Rows per block of the batch forward and Jacobian: large enough for efficient matrix products,
// small enough that a block's activations stay in cache.
constexpr Eigen::Index kBlockRows = 256;

// Nguyen-Widrow weights and biases of one layer (MATLAB's calcnw with inputs in [-1, 1]) whose
// transfer function has the active input range [-halfActive, halfActive], into w (n x m,
// row-major) and b (n).
void nguyenWidrow(Random& random, int n, int m, double halfActive, double* w, double* b) {
  const double magnitude = 0.7 * std::pow(static_cast<double>(n), 1.0 / m);
  for (int i = 0; i < n; ++i) {
    Eigen::Map<Eigen::VectorXd> row(w + static_cast<std::ptrdiff_t>(i) * m, m);
    for (int j = 0; j < m; ++j)
      row(j) = random.uniform(-1.0, 1.0);
    const double norm = row.norm();
    if (norm > 0.0) row *= halfActive * magnitude / norm;
    const double spread = n == 1 ? 0.0 : -1.0 + 2.0 * i / (n - 1);
    const double sign = row(0) > 0.0 ? 1.0 : (row(0) < 0.0 ? -1.0 : 0.0);
    b[i] = halfActive * magnitude * spread * sign;
  }
}

// Nguyen & Widrow (1990), "Improving the learning speed of 2-layer neural networks by choosing
// initial values of the adaptive weights" (IJCNN): rows uniform in [-0.5, 0.5) rescaled to
// length 0.7 * n^(1/m), biases uniform in +-that length.
void nguyenWidrow1990(Random& random, int n, int m, double* w, double* b) {
  const double beta = 0.7 * std::pow(static_cast<double>(n), 1.0 / m);
  for (int i = 0; i < n; ++i) {
    Eigen::Map<Eigen::VectorXd> row(w + static_cast<std::ptrdiff_t>(i) * m, m);
    for (int j = 0; j < m; ++j)
      row(j) = random.uniform(-0.5, 0.5);
    const double norm = row.norm();
    if (norm > 0.0) row *= beta / norm;
  }
  for (int i = 0; i < n; ++i)
    b[i] = random.uniform(-beta, beta);
}

}  // namespace

const char* mlpInitName(MlpInit init) {
  return init == MlpInit::Initnw ? "initnw" : "nguyen-widrow";
}

std::optional<MlpInit> parseMlpInit(std::string_view name) {
  for (MlpInit i : {MlpInit::NguyenWidrow, MlpInit::Initnw})
    if (mlpInitName(i) == name) return i;
  return std::nullopt;
}

const char* outputActivationName(OutputActivation activation) {
  return activation == OutputActivation::SatLin ? "satlin" : "linear";
}

std::optional<OutputActivation> parseOutputActivation(std::string_view name) {
  if (name == "linear" || name == "purelin") return OutputActivation::Linear;
  if (name == "satlin" || name == "satlins") return OutputActivation::SatLin;
  return std::nullopt;
}

std::string MlpOptions::validate() const {
  for (std::size_t l = 0; l < hidden.size(); ++l) {
    if (hidden[l] < 1 || hidden[l] > kMaxNeurons) {
      std::ostringstream msg;
      msg << "Hidden layer " << l + 1 << " must have 1 to " << kMaxNeurons << " neurons, not "
          << hidden[l] << '.';
      return msg.str();
    }
  }
  return {};
}

// Scratch matrices of batch calls for blocks of up to kBlockRows rows: one per thread, kept
// from call to call (prepared for each network's shape), so that a training epoch allocates
// none. Allocated afresh per call, these ~90 KB went back to the kernel at every free while
// glibc's trim threshold was still at its initial 128 KiB (the first fit in a process: every
// `airmotor train`), and each call paid its page faults again.
struct Mlp::Workspace {
  std::vector<Eigen::MatrixXd> activations;  // per hidden layer, kBlockRows x n_l
  Eigen::MatrixXd delta;                     // kBlockRows x widest
  Eigen::MatrixXd deltaBelow;                // kBlockRows x widest
  Eigen::VectorXd z;                         // net input of the output neuron

  // This thread's workspace, sized for `mlp` (the backward pass's buffers when `backward`).
  // The contents are scratch: runBlock writes every entry it reads.
  static Workspace& of(const Mlp& mlp, bool backward) {
    thread_local Workspace ws;
    ws.activations.resize(mlp.hidden_.size());
    for (std::size_t l = 0; l < mlp.hidden_.size(); ++l)
      ws.activations[l].resize(kBlockRows, mlp.hidden_[l]);
    ws.z.resize(kBlockRows);
    if (backward) {
      ws.delta.resize(kBlockRows, mlp.widest_);
      ws.deltaBelow.resize(kBlockRows, mlp.widest_);
    }
    return ws;
  }
};

Eigen::Index Mlp::parameterCount(int inputs, const MlpOptions& options) {
  Eigen::Index count = 0;
  Eigen::Index fedBy = inputs;
  for (int n : options.hidden) {
    count += Eigen::Index(n) * (fedBy + 1);
    fedBy = n;
  }
  count += fedBy + 1;  // the output neuron
  if (options.bypass && !options.hidden.empty()) count += inputs;
  return count;
}

Mlp::Mlp(int inputs, const MlpOptions& options)
    : inputs_(inputs),
      hidden_(options.hidden),
      output_(options.output),
      bypass_(options.bypass && !options.hidden.empty()) {
  assert(inputs >= 1 && options.validate().empty());
  Eigen::Index count = 0;
  for (int l = 0; l < layerCount(); ++l) {
    offsets_.push_back(count);
    count += static_cast<Eigen::Index>(layerSize(l)) * (layerInputs(l) + 1);
  }
  bypassOffset_ = count;
  if (bypass_) count += inputs_;
  assert(count == parameterCount(inputs, options));
  parameters_ = Eigen::VectorXd::Zero(count);
  for (int n : hidden_)
    widest_ = std::max(widest_, n);
}

Mlp Mlp::create(int inputs, const MlpOptions& options, std::uint64_t seed) {
  Mlp mlp(inputs, options);
  Random random(seed);
  double* p = mlp.parameters_.data();
  for (int l = 0; l < mlp.layerCount(); ++l) {
    const int n = mlp.layerSize(l);
    const int m = mlp.layerInputs(l);
    double* w = p + mlp.offsets_[std::size_t(l)];
    double* b = w + static_cast<std::ptrdiff_t>(n) * m;
    const bool output = l == mlp.layerCount() - 1;
    if (options.init == MlpInit::NguyenWidrow) {
      if (!output || mlp.output_ == OutputActivation::SatLin) {
        nguyenWidrow1990(random, n, m, w, b);
      } else {
        for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(n) * (m + 1); ++i)
          w[i] = random.uniform(-0.5, 0.5);
      }
    } else if (!output) {
      nguyenWidrow(random, n, m, 2.0, w, b);  // tansig: active input range [-2, 2]
    } else if (mlp.output_ == OutputActivation::SatLin) {
      nguyenWidrow(random, n, m, 1.0, w, b);  // satlins: active input range [-1, 1]
    } else {
      for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(n) * (m + 1); ++i)
        w[i] = random.uniform(-1.0, 1.0);  // purelin: initnw falls back to rands
    }
  }
  return mlp;
}

Result<Mlp> Mlp::mean(const std::vector<const Mlp*>& members) {
  if (members.empty()) return Error{"An ensemble needs at least one network."};
  const Mlp& first = *members.front();
  for (const Mlp* m : members) {
    if (m->inputs_ != first.inputs_ || m->hidden_.size() != first.hidden_.size() ||
        m->bypass_ != first.bypass_)
      return Error{
          "The ensemble's networks differ in their inputs, number of hidden layers or bypass."};
    if (m->output_ != OutputActivation::Linear)
      return Error{
          "An ensemble's networks need a linear output: the mean of satlin outputs is "
          "not a satlin network."};
  }
  const auto count = static_cast<int>(members.size());
  MlpOptions options;
  options.output = OutputActivation::Linear;
  options.bypass = first.bypass_;
  options.hidden.clear();
  for (std::size_t l = 0; l < first.hidden_.size(); ++l) {
    long long sum = 0;
    for (const Mlp* m : members)
      sum += m->hidden_[l];
    if (sum > MlpOptions::kMaxNeurons)
      return Error{"An ensemble of " + std::to_string(count) + " networks would have " +
                   std::to_string(sum) + " neurons in hidden layer " + std::to_string(l + 1) +
                   ", over " + std::to_string(MlpOptions::kMaxNeurons) + "."};
    options.hidden.push_back(static_cast<int>(sum));
  }
  Mlp merged(first.inputs_, options);
  double* p = merged.parameters_.data();
  const double share = 1.0 / count;
  for (int l = 0; l < first.layerCount(); ++l) {
    const bool output = l == first.layerCount() - 1;
    const int mergedInputs = merged.layerInputs(l);
    double* w = p + merged.offsets_[std::size_t(l)];
    double* b = w + static_cast<std::ptrdiff_t>(merged.layerSize(l)) * mergedInputs;
    int row0 = 0;     // the first neuron of member k's block in layer l
    int column0 = 0;  // ... and of its block in the layer below
    for (const Mlp* member : members) {
      const int n = member->layerSize(l);    // member k's neurons in layer l
      const int m = member->layerInputs(l);  // ... and the values feeding each
      const double* mw = member->parameters_.data() + member->offsets_[std::size_t(l)];
      const double* mb = mw + static_cast<std::ptrdiff_t>(n) * m;
      // Layer 0 reads the shared inputs; a deeper layer (and the output) member k's block.
      // Every weight is written once, but for a network without hidden layers: its output
      // neuron is layer 0, and the members' weights add up there.
      const int column = l == 0 ? 0 : column0;
      for (int i = 0; i < n; ++i) {
        const int row = output ? 0 : row0 + i;
        for (int j = 0; j < m; ++j)
          w[static_cast<std::ptrdiff_t>(row) * mergedInputs + column + j] +=
              output ? share * mw[static_cast<std::ptrdiff_t>(i) * m + j]
                     : mw[static_cast<std::ptrdiff_t>(i) * m + j];
        b[row] += output ? share * mb[i] : mb[i];
      }
      if (!output) row0 += n;
      if (l > 0) column0 += m;
    }
  }
  if (merged.bypass_)
    for (const Mlp* member : members)
      merged.parameters_.tail(merged.inputs_) += share * member->parameters_.tail(member->inputs_);
  return merged;
}

Result<Mlp> Mlp::withInputs(int inputs, const std::vector<int>& position) const {
  if (position.size() != std::size_t(inputs_))
    return Error{"The input map names " + std::to_string(position.size()) +
                 " positions for a network of " + std::to_string(inputs_) + " inputs."};
  std::vector<bool> taken(std::size_t(std::max(inputs, 0)), false);
  for (int q : position) {
    if (q < 0 || q >= inputs || taken[std::size_t(q)])
      return Error{"The input map's positions must be distinct and in 0.." +
                   std::to_string(inputs - 1) + "."};
    taken[std::size_t(q)] = true;
  }
  MlpOptions options;
  options.hidden = hidden_;
  options.output = output_;
  options.bypass = bypass_;
  Mlp wide(inputs, options);
  // Layer 0 is rewritten column by column; every other layer, and the biases, as they are.
  const int n = layerSize(0);
  const double* w = parameters_.data();
  double* ww = wide.parameters_.data();
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < inputs_; ++j)
      ww[static_cast<std::ptrdiff_t>(i) * inputs + position[std::size_t(j)]] =
          w[static_cast<std::ptrdiff_t>(i) * inputs_ + j];
    ww[static_cast<std::ptrdiff_t>(n) * inputs + i] =
        w[static_cast<std::ptrdiff_t>(n) * inputs_ + i];
  }
  if (layerCount() > 1) {
    const Eigen::Index from = offsets_[1], to = wide.offsets_[1];
    wide.parameters_.segment(to, bypassOffset_ - from) =
        parameters_.segment(from, bypassOffset_ - from);
  }
  if (bypass_)
    for (int j = 0; j < inputs_; ++j)
      wide.parameters_(wide.bypassOffset_ + position[std::size_t(j)]) =
          parameters_(bypassOffset_ + j);
  return wide;
}

void Mlp::setParameters(const Eigen::VectorXd& w) {
  assert(w.size() == parameters_.size());
  parameters_ = w;
}

double Mlp::activate(double z) const {
  return output_ == OutputActivation::SatLin ? std::clamp(z, -1.0, 1.0) : z;
}

double Mlp::evaluate(const double* x) const {
  // Two ping-pong buffers per thread, so that evaluate stays const, thread-safe and free of
  // allocations in the sample loop of a simulation.
  thread_local std::vector<double> scratch;
  scratch.resize(2 * static_cast<std::size_t>(widest_));
  const double* in = x;
  double* next = scratch.data();
  int m = inputs_;
  for (int l = 0; l + 1 < layerCount(); ++l) {
    const int n = layerSize(l);
    const double* p = parameters_.data() + offsets_[std::size_t(l)];
    Eigen::Map<Eigen::VectorXd> a(next, n);
    a.noalias() = ConstWeights(p, n, m) * ConstVector(in, m);
    a += ConstVector(p + static_cast<std::ptrdiff_t>(n) * m, n);
    tansigInPlace(a);
    in = next;
    next = next == scratch.data() ? scratch.data() + widest_ : scratch.data();
    m = n;
  }
  const double* p = parameters_.data() + offsets_.back();
  double z = ConstVector(p, m).dot(ConstVector(in, m)) + p[m];
  if (bypass_)
    z += ConstVector(parameters_.data() + bypassOffset_, inputs_).dot(ConstVector(x, inputs_));
  return activate(z);
}

Eigen::VectorXd Mlp::evaluate(const Eigen::MatrixXd& X) const {
  Eigen::VectorXd out;
  evaluate(X, 0, X.rows(), out);
  return out;
}

void Mlp::evaluate(const Eigen::MatrixXd& X, Eigen::Index begin, Eigen::Index end,
                   Eigen::VectorXd& out) const {
  assert(X.cols() == inputs_ && 0 <= begin && begin <= end && end <= X.rows());
  out.resize(end - begin);
  Workspace& ws = Workspace::of(*this, false);
  for (Eigen::Index r = begin; r < end; r += kBlockRows) {
    const Eigen::Index count = std::min(kBlockRows, end - r);
    runBlock(X, r, count, out.data() + (r - begin), nullptr, 0, ws);
  }
}

double Mlp::gradients(const double* x, double* dw, double* dx) const {
  const int hiddenLayers = layerCount() - 1;
  // Activations of every hidden layer, then the backward deltas, in per-thread buffers.
  thread_local std::vector<double> act;
  thread_local std::vector<double> delta;
  thread_local std::vector<double> below;
  std::size_t total = 0;
  for (int n : hidden_)
    total += static_cast<std::size_t>(n);
  act.resize(total);
  delta.resize(static_cast<std::size_t>(widest_) + 1);
  below.resize(static_cast<std::size_t>(std::max(widest_, inputs_)) + 1);
  thread_local std::vector<double*> a;
  a.resize(static_cast<std::size_t>(hiddenLayers));
  double* next = act.data();
  const double* in = x;
  for (int l = 0; l < hiddenLayers; ++l) {
    const int n = layerSize(l);
    const int m = layerInputs(l);
    const double* p = parameters_.data() + offsets_[std::size_t(l)];
    Eigen::Map<Eigen::VectorXd> out(next, n);
    out.noalias() = ConstWeights(p, n, m) * ConstVector(in, m);
    out += ConstVector(p + static_cast<std::ptrdiff_t>(n) * m, n);
    tansigInPlace(out);
    a[std::size_t(l)] = next;
    in = next;
    next += n;
  }
  const int m = layerInputs(hiddenLayers);
  const double* po = parameters_.data() + offsets_.back();
  const ConstVector v(parameters_.data() + bypassOffset_, bypass_ ? inputs_ : 0);
  double z = ConstVector(po, m).dot(ConstVector(in, m)) + po[m];
  if (bypass_) z += v.dot(ConstVector(x, inputs_));
  const double y = activate(z);
  const double dOut = output_ == OutputActivation::SatLin && std::abs(z) > 1.0 ? 0.0 : 1.0;
  // The output neuron's block, and the bypass's.
  Eigen::Map<Eigen::VectorXd>(dw + offsets_.back(), m) = dOut * ConstVector(in, m);
  dw[offsets_.back() + m] = dOut;
  if (bypass_)
    Eigen::Map<Eigen::VectorXd>(dw + bypassOffset_, inputs_) = dOut * ConstVector(x, inputs_);
  if (hiddenLayers == 0) {
    Eigen::Map<Eigen::VectorXd>(dx, inputs_) = dOut * ConstVector(po, inputs_);
    return y;
  }
  // delta of the last hidden layer: d out / d (net input of each neuron).
  {
    const int n = layerSize(hiddenLayers - 1);
    const auto h = ConstVector(a[std::size_t(hiddenLayers - 1)], n).array();
    Eigen::Map<Eigen::VectorXd>(delta.data(), n) =
        (dOut * ConstVector(po, n).array() * (1.0 - h.square())).matrix();
  }
  for (int l = hiddenLayers - 1; l >= 0; --l) {
    const int n = layerSize(l);
    const int mi = layerInputs(l);
    const double* p = parameters_.data() + offsets_[std::size_t(l)];
    const double* input = l == 0 ? x : a[std::size_t(l - 1)];
    const ConstVector d(delta.data(), n);
    // dW (n x mi, row-major) = d * input', db = d.
    Eigen::Map<RowMajorMatrix>(dw + offsets_[std::size_t(l)], n, mi).noalias() =
        d * ConstVector(input, mi).transpose();
    Eigen::Map<Eigen::VectorXd>(dw + offsets_[std::size_t(l)] + static_cast<std::ptrdiff_t>(n) * mi,
                                n) = d;
    Eigen::Map<Eigen::VectorXd> back(l == 0 ? dx : below.data(), mi);
    back.noalias() = ConstWeights(p, n, mi).transpose() * d;
    if (l == 0) {
      if (bypass_) back += dOut * v;
      break;
    }
    const auto h = ConstVector(a[std::size_t(l - 1)], mi).array();
    back.array() *= 1.0 - h.square();
    std::copy(below.begin(), below.begin() + mi, delta.begin());
  }
  return y;
}

void Mlp::jacobian(const Eigen::MatrixXd& X, Eigen::Index begin, Eigen::Index end,
                   Eigen::VectorXd& out, Eigen::MatrixXd& J) const {
  assert(X.cols() == inputs_ && 0 <= begin && begin <= end && end <= X.rows());
  out.resize(end - begin);
  J.resize(end - begin, parameterCount());
  Workspace& ws = Workspace::of(*this, true);
  for (Eigen::Index r = begin; r < end; r += kBlockRows) {
    const Eigen::Index count = std::min(kBlockRows, end - r);
    runBlock(X, r, count, out.data() + (r - begin), &J, r - begin, ws);
  }
}

void Mlp::runBlock(const Eigen::MatrixXd& X, Eigen::Index first, Eigen::Index count, double* out,
                   Eigen::MatrixXd* J, Eigen::Index row0, Workspace& ws) const {
  const int hiddenLayers = layerCount() - 1;
  const double* params = parameters_.data();
  // The input of layer l: the block of X for l = 0, else the activations of layer l - 1.
  auto layerInput = [&](int l) -> Eigen::Ref<const Eigen::MatrixXd> {
    if (l == 0) return X.middleRows(first, count);
    return ws.activations[std::size_t(l - 1)].topRows(count);
  };

  // Forward: A_l = tanh(A_{l-1} W_l^T + 1 b_l^T), row i of each block being one regressor.
  for (int l = 0; l < hiddenLayers; ++l) {
    const int n = layerSize(l);
    const int m = layerInputs(l);
    const double* p = params + offsets_[std::size_t(l)];
    auto a = ws.activations[std::size_t(l)].topRows(count);
    a.noalias() = layerInput(l) * ConstWeights(p, n, m).transpose();
    a.rowwise() += ConstVector(p + static_cast<std::ptrdiff_t>(n) * m, n).transpose();
    tansigInPlace(a);
  }
  const int m = layerInputs(hiddenLayers);
  const double* po = params + offsets_.back();
  auto z = ws.z.head(count);
  z.noalias() = layerInput(hiddenLayers) * ConstVector(po, m);
  z.array() += po[m];
  if (bypass_)
    z.noalias() += X.middleRows(first, count) * ConstVector(params + bypassOffset_, inputs_);
  for (Eigen::Index i = 0; i < count; ++i)
    out[i] = activate(z(i));
  if (J == nullptr) return;

  // Backward. dOut(i) = g'(z_i); the output neuron's columns are dOut .* input.
  auto dOut = ws.z.head(count);  // z is no longer needed: reuse it for g'(z)
  for (Eigen::Index i = 0; i < count; ++i)
    dOut(i) = output_ == OutputActivation::SatLin && std::abs(dOut(i)) > 1.0 ? 0.0 : 1.0;
  {
    const Eigen::Ref<const Eigen::MatrixXd> in = layerInput(hiddenLayers);
    const Eigen::Index c0 = offsets_.back();
    for (int q = 0; q < m; ++q)
      J->col(c0 + q).segment(row0, count) = dOut.cwiseProduct(in.col(q));
    J->col(c0 + m).segment(row0, count) = dOut;
    for (int q = 0; bypass_ && q < inputs_; ++q)
      J->col(bypassOffset_ + q).segment(row0, count) =
          dOut.cwiseProduct(X.col(q).segment(first, count));
  }
  if (hiddenLayers == 0) return;
  // delta_l(i, p) = d out_i / d (net input of neuron p of layer l).
  {
    const int n = layerSize(hiddenLayers - 1);
    const auto a = ws.activations[std::size_t(hiddenLayers - 1)].topRows(count).array();
    ws.delta.topLeftCorner(count, n) =
        (dOut * ConstVector(po, n).transpose()).array() * (1.0 - a.square());
  }
  for (int l = hiddenLayers - 1; l >= 0; --l) {
    const int n = layerSize(l);
    const int mi = layerInputs(l);
    const Eigen::Index c0 = offsets_[std::size_t(l)];
    const Eigen::Ref<const Eigen::MatrixXd> in = layerInput(l);
    const auto delta = ws.delta.topLeftCorner(count, n);
    for (int p = 0; p < n; ++p) {
      const Eigen::Index c = c0 + static_cast<Eigen::Index>(p) * mi;
      for (int q = 0; q < mi; ++q)
        J->col(c + q).segment(row0, count) = delta.col(p).cwiseProduct(in.col(q));
    }
    J->middleCols(c0 + static_cast<Eigen::Index>(n) * mi, n).middleRows(row0, count) = delta;
    if (l == 0) break;
    const auto a = ws.activations[std::size_t(l - 1)].topRows(count).array();
    const ConstWeights w(params + c0, n, mi);
    ws.deltaBelow.topLeftCorner(count, mi).noalias() = delta * w;
    ws.deltaBelow.topLeftCorner(count, mi).array() *= 1.0 - a.square();
    ws.delta.swap(ws.deltaBelow);
  }
}

}  // namespace airmotor
