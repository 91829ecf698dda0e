#include "model/elman.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <utility>

#include "model/narx.h"
#include "model/tansig.h"

namespace airmotor {

namespace {

// Offsets of the parameter blocks for R inputs and H hidden neurons.
struct Layout {
  Eigen::Index contextWeights, hiddenBias, outputWeights, outputBias, count;
  Layout(Eigen::Index r, Eigen::Index h)
      : contextWeights(h * r),
        hiddenBias(h * r + h * h),
        outputWeights(h * r + h * h + h),
        outputBias(h * r + h * h + 2 * h),
        count(h * r + h * h + 2 * h + 1) {}
};

// The network fed the scaled regressor, its hidden state carried from step to step. The same
// arithmetic as ElmanNetwork::step, into buffers allocated once.
class ElmanStepper : public ModelStepper {
 public:
  ElmanStepper(const NarxStructure& s, const Normalisation& n, const ElmanNetwork& network)
      : structure_(s),
        normalisation_(n),
        history_(s, &n),
        output_(n.outputs[0]),
        network_(network),
        h_(Eigen::VectorXd::Zero(network.hiddenCount())),
        a_(network.hiddenCount()),
        context_(network.hiddenCount()) {}

  using ModelStepper::step;
  void reset(double y, const double* u) override {
    history_.reset(y, u);
    // The regressor is constant at rest: iterate h = tanh(W_x x + W_c h + b_h) to its fixed point.
    const Eigen::Map<const Eigen::VectorXd> x(history_.regressor(u, u), network_.inputCount());
    h_.setZero();
    Eigen::VectorXd previous(h_.size());
    for (int i = 0; i < kMaxRestIterations; ++i) {
      previous = h_;
      hidden(x);
      if ((h_ - previous).cwiseAbs().maxCoeff() <= kRestTolerance) break;
    }
  }
  void reset(const TimeSeries& data, Eigen::Index k) override {
    history_.reset(data, k);
    // Zero at sample maxLag, as simulate() starts it, then carried over the record's own
    // regressors up to sample k (with ny = 0 this is simulate's run itself). A reset on the
    // record of the previous one at a later sample (a k-step prediction resets at every sample
    // in turn) carries on from there instead of from maxLag: the same arithmetic, in order.
    const Eigen::Index first = structure_.maxLag();
    if (k < first) {
      h_.setZero();
      return;
    }
    if (&data != carriedData_ || data.size() != carriedU_.rows() || k < carriedK_) {
      carriedData_ = &data;
      carriedU_ = normalisedInputs(normalisation_, data);
      carriedY_ = normalisedOutput(normalisation_, data);
      carriedH_.setZero(h_.size());
      carriedK_ = first - 1;
    }
    h_ = carriedH_;
    Eigen::VectorXd x(structure_.regressorSize());
    for (Eigen::Index i = carriedK_ + 1; i <= k; ++i) {
      fillNarxRegressor(structure_, carriedU_, carriedY_, i, x.data());
      hidden(Eigen::Map<const Eigen::VectorXd>(x.data(), x.size()));
    }
    carriedH_ = h_;
    carriedK_ = k;
  }
  double step(const double* u, const double* next) override {
    hidden(Eigen::Map<const Eigen::VectorXd>(history_.regressor(u, next), network_.inputCount()));
    const double y = network_.outputWeights().dot(h_) + network_.outputBias();
    history_.push(y);
    return output_.invert(y);
  }

 private:
  static constexpr int kMaxRestIterations = 10000;
  static constexpr double kRestTolerance = 1e-15;

  // h <- tanh(W_x x + W_c h + b_h), summed in the order of ElmanNetwork::step.
  void hidden(const Eigen::Map<const Eigen::VectorXd>& x) {
    a_.noalias() = network_.inputWeights() * x;
    context_.noalias() = network_.contextWeights() * h_;
    a_ += context_;
    a_ += network_.hiddenBias();
    h_ = a_;
    tansigInPlace(h_);
  }

  NarxStructure structure_;
  Normalisation normalisation_;
  NarxHistory history_;
  MinMaxScaling output_;
  ElmanNetwork network_;
  Eigen::VectorXd h_;
  Eigen::VectorXd a_;
  Eigen::VectorXd context_;
  // The state carried over a record by reset(data, k): the record (identity only: a reset on
  // the same object unchanged since), its normalised channels, and the state at sample carriedK_.
  const TimeSeries* carriedData_ = nullptr;
  Eigen::MatrixXd carriedU_;
  Eigen::VectorXd carriedY_;
  Eigen::VectorXd carriedH_;
  Eigen::Index carriedK_ = 0;
};

}  // namespace

// --- ElmanNetwork ---------------------------------------------------------------------------

Eigen::Index ElmanNetwork::parameterCount(int inputs, int hidden) {
  return Layout(inputs, hidden).count;
}

ElmanNetwork::ElmanNetwork(int inputs, int hidden)
    : inputs_(inputs),
      hidden_(hidden),
      parameters_(Eigen::VectorXd::Zero(Layout(inputs, hidden).count)) {
  assert(inputs >= 1 && hidden >= 1 && "ElmanNetwork needs at least one input and one neuron");
}

void ElmanNetwork::setParameters(const Eigen::VectorXd& parameters) {
  assert(parameters.size() == parameters_.size() && "ElmanNetwork::setParameters: wrong size");
  parameters_ = parameters;
}

Eigen::Map<const Eigen::MatrixXd> ElmanNetwork::inputWeights() const {
  return Eigen::Map<const Eigen::MatrixXd>(parameters_.data(), hidden_, inputs_);
}

Eigen::Map<const Eigen::MatrixXd> ElmanNetwork::contextWeights() const {
  return Eigen::Map<const Eigen::MatrixXd>(
      parameters_.data() + Layout(inputs_, hidden_).contextWeights, hidden_, hidden_);
}

Eigen::Map<const Eigen::VectorXd> ElmanNetwork::hiddenBias() const {
  return Eigen::Map<const Eigen::VectorXd>(parameters_.data() + Layout(inputs_, hidden_).hiddenBias,
                                           hidden_);
}

Eigen::Map<const Eigen::VectorXd> ElmanNetwork::outputWeights() const {
  return Eigen::Map<const Eigen::VectorXd>(
      parameters_.data() + Layout(inputs_, hidden_).outputWeights, hidden_);
}

void ElmanNetwork::initialise(Random& random) {
  const Layout at(inputs_, hidden_);
  const double beta = 0.7 * std::pow(static_cast<double>(hidden_), 1.0 / inputs_);
  Eigen::Map<Eigen::MatrixXd> wx(parameters_.data(), hidden_, inputs_);
  for (Eigen::Index i = 0; i < hidden_; ++i) {
    double norm = 0.0;
    while (norm < 1e-3) {  // a direction, not a near-zero vector
      for (Eigen::Index j = 0; j < inputs_; ++j)
        wx(i, j) = random.uniform(-1.0, 1.0);
      norm = wx.row(i).norm();
    }
    wx.row(i) *= beta / norm;
    // Biases spread evenly over [-beta, beta], signed with the first weight, so that the
    // neurons' active regions tile the input range.
    const double spread = hidden_ > 1 ? -1.0 + 2.0 * static_cast<double>(i) / (hidden_ - 1) : 0.0;
    parameters_(at.hiddenBias + i) = beta * spread * (wx(i, 0) < 0.0 ? -1.0 : 1.0);
  }
  for (Eigen::Index i = 0; i < hidden_ * hidden_; ++i)
    parameters_(at.contextWeights + i) = random.uniform(-0.1, 0.1);
  const double scale = 1.0 / std::sqrt(static_cast<double>(hidden_));
  for (Eigen::Index i = 0; i < hidden_; ++i)
    parameters_(at.outputWeights + i) = random.uniform(-scale, scale);
  parameters_(at.outputBias) = 0.0;
}

double ElmanNetwork::step(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::VectorXd& h) const {
  assert(x.size() == inputs_ && h.size() == hidden_);
  const Eigen::VectorXd a = inputWeights() * x + contextWeights() * h + hiddenBias();
  h = a;
  tansigInPlace(h);
  return outputWeights().dot(h) + outputBias();
}

Eigen::VectorXd ElmanNetwork::forward(const Eigen::Ref<const Eigen::MatrixXd>& x,
                                      Eigen::MatrixXd* states) const {
  assert(x.cols() == inputs_);
  const Eigen::Index n = x.rows();
  // The input part of every pre-activation in one product, then the recurrence column by column.
  Eigen::MatrixXd s = inputWeights() * x.transpose();
  s.colwise() += hiddenBias();
  const auto wc = contextWeights();
  Eigen::VectorXd h = Eigen::VectorXd::Zero(hidden_);
  Eigen::VectorXd a(hidden_);
  for (Eigen::Index k = 0; k < n; ++k) {
    a.noalias() = wc * h;
    a += s.col(k);
    h = a;
    tansigInPlace(h);
    s.col(k) = h;
  }
  Eigen::VectorXd y = s.transpose() * outputWeights();
  y.array() += outputBias();
  if (states) *states = std::move(s);
  return y;
}

Eigen::VectorXd ElmanNetwork::jacobian(const Eigen::Ref<const Eigen::MatrixXd>& x,
                                       Eigen::MatrixXd& jacobian) const {
  assert(x.cols() == inputs_);
  const Layout at(inputs_, hidden_);
  const Eigen::Index n = x.rows();
  const Eigen::Index hp = hiddenParameterCount();
  const Eigen::Index nh = hidden_;
  const auto wc = contextWeights();
  const auto wo = outputWeights();
  Eigen::MatrixXd pre = inputWeights() * x.transpose();
  pre.colwise() += hiddenBias();

  jacobian.setZero(n, at.count);
  Eigen::VectorXd y(n);
  Eigen::MatrixXd sens = Eigen::MatrixXd::Zero(nh, hp);  // dh(k-1)/dw_hidden
  Eigen::MatrixXd next(nh, hp);
  Eigen::VectorXd h = Eigen::VectorXd::Zero(nh);
  Eigen::VectorXd hPrev(nh);
  Eigen::VectorXd a(nh);
  for (Eigen::Index k = 0; k < n; ++k) {
    hPrev = h;
    a.noalias() = wc * hPrev;
    a += pre.col(k);
    h = a;
    tansigInPlace(h);
    // da(k)/dw = W_c dh(k-1)/dw + the explicit dependence on W_x, W_c and b_h.
    next.noalias() = wc * sens;
    for (Eigen::Index j = 0; j < inputs_; ++j)
      for (Eigen::Index i = 0; i < nh; ++i)
        next(i, i + nh * j) += x(k, j);
    for (Eigen::Index j = 0; j < nh; ++j)
      for (Eigen::Index i = 0; i < nh; ++i)
        next(i, at.contextWeights + i + nh * j) += hPrev(j);
    for (Eigen::Index i = 0; i < nh; ++i)
      next(i, at.hiddenBias + i) += 1.0;
    sens.noalias() = (1.0 - h.array().square()).matrix().asDiagonal() * next;
    jacobian.row(k).head(hp).noalias() = wo.transpose() * sens;
    jacobian.row(k).segment(at.outputWeights, nh) = h.transpose();
    jacobian(k, at.outputBias) = 1.0;
    y(k) = wo.dot(h) + outputBias();
  }
  return y;
}

Eigen::VectorXd ElmanNetwork::gradient(const Eigen::Ref<const Eigen::MatrixXd>& x,
                                       const Eigen::VectorXd& target, int truncation,
                                       Eigen::VectorXd* residuals) const {
  assert(target.size() == x.rows() && truncation >= 0);
  const Layout at(inputs_, hidden_);
  const Eigen::Index n = x.rows();
  Eigen::MatrixXd s;
  const Eigen::VectorXd r = forward(x, &s) - target;
  const auto wc = contextWeights();
  const auto wo = outputWeights();

  // delta.col(k) = dE/da(k), swept backwards; `carry` is W_c' dE/da(k+1) when the flow from
  // k + 1 to k is not cut.
  Eigen::MatrixXd delta(hidden_, n);
  Eigen::VectorXd carry = Eigen::VectorXd::Zero(hidden_);
  for (Eigen::Index k = n - 1; k >= 0; --k) {
    delta.col(k) = (1.0 - s.col(k).array().square()) * (wo * r(k) + carry).array();
    if (truncation > 0 && k % truncation == 0)
      carry.setZero();
    else
      carry.noalias() = wc.transpose() * delta.col(k);
  }

  Eigen::VectorXd g(at.count);
  Eigen::Map<Eigen::MatrixXd>(g.data(), hidden_, inputs_).noalias() = delta * x;
  Eigen::Map<Eigen::MatrixXd> gc(g.data() + at.contextWeights, hidden_, hidden_);
  if (n > 1)
    gc.noalias() = delta.rightCols(n - 1) * s.leftCols(n - 1).transpose();
  else
    gc.setZero();
  g.segment(at.hiddenBias, hidden_) = delta.rowwise().sum();
  g.segment(at.outputWeights, hidden_).noalias() = s * r;
  g(at.outputBias) = r.sum();
  if (residuals) *residuals = r;
  return g;
}

// --- ElmanModel -----------------------------------------------------------------------------

ElmanModel::ElmanModel(const NarxStructure& structure, const Normalisation& normalisation,
                       ElmanNetwork network)
    : structure_(structure), normalisation_(normalisation), network_(std::move(network)) {}

Result<ElmanModel> ElmanModel::create(const NarxStructure& structure, int hidden,
                                      const Normalisation& normalisation, std::uint64_t seed) {
  if (std::string problem = structure.validate(); !problem.empty()) return Error{problem};
  if (hidden < 1 || hidden > ElmanNetwork::kMaxHidden)
    return Error{"The Elman network needs 1 to " + std::to_string(ElmanNetwork::kMaxHidden) +
                 " hidden neurons, not " + std::to_string(hidden) + "."};
  if (std::string problem = checkNarxNormalisation(structure, normalisation); !problem.empty())
    return Error{problem};
  ElmanNetwork network(structure.regressorSize(), hidden);
  Random random(seed);
  network.initialise(random);
  return ElmanModel(structure, normalisation, std::move(network));
}

void ElmanModel::setParameters(const Eigen::VectorXd& parameters) {
  network_.setParameters(parameters);
}

std::unique_ptr<Model> ElmanModel::clone() const {
  return std::make_unique<ElmanModel>(*this);
}

std::unique_ptr<ModelStepper> ElmanModel::stepper() const {
  return std::make_unique<ElmanStepper>(structure_, normalisation_, network_);
}

Result<Eigen::MatrixXd> ElmanModel::regressors(const TimeSeries& data,
                                               Eigen::VectorXd* targets) const {
  if (std::string problem = checkNarxData(structure_, normalisation_, data); !problem.empty())
    return Error{problem};
  const Eigen::VectorXd y = normalisedOutput(normalisation_, data);
  if (targets) *targets = narxTargets(structure_, y);
  return narxRegressors(structure_, normalisedInputs(normalisation_, data), y);
}

Eigen::VectorXd ElmanModel::predictOsa(const TimeSeries& data) const {
  auto x = regressors(data, nullptr);
  assert(x.ok() && "ElmanModel::predictOsa: data does not match the model");
  Eigen::VectorXd out = data.y(0);
  out.tail(x->rows()) = normalisation_.outputs[0].invert(network_.forward(*x));
  return out;
}

Eigen::VectorXd ElmanModel::simulate(const TimeSeries& data) const {
  if (structure_.ny == 0) return predictOsa(data);
  assert(checkNarxData(structure_, normalisation_, data).empty() &&
         "ElmanModel::simulate: data does not match the model");
  // simulateNarx calls f once per sample in time order, so the hidden state can live here.
  Eigen::VectorXd h = Eigen::VectorXd::Zero(network_.hiddenCount());
  const Eigen::Index size = structure_.regressorSize();
  const Eigen::VectorXd y =
      simulateNarx(structure_, normalisedInputs(normalisation_, data),
                   normalisedOutput(normalisation_, data), [&](const double* regressor) {
                     return network_.step(Eigen::Map<const Eigen::VectorXd>(regressor, size), h);
                   });
  Eigen::VectorXd out = data.y(0);
  const Eigen::Index rows = std::max<Eigen::Index>(0, data.size() - structure_.maxLag());
  out.tail(rows) = normalisation_.outputs[0].invert(Eigen::VectorXd(y.tail(rows)));
  return out;
}

// --- ElmanProblem ---------------------------------------------------------------------------

ElmanProblem::ElmanProblem(ElmanNetwork network, Eigen::MatrixXd regressors,
                           Eigen::VectorXd targets, int truncation)
    : network_(std::move(network)),
      regressors_(std::move(regressors)),
      targets_(std::move(targets)),
      truncation_(truncation) {}

Result<ElmanProblem> ElmanProblem::create(const ElmanModel& model, const TimeSeries& data,
                                          int truncation) {
  if (truncation < 0)
    return Error{"The BPTT truncation depth must be 0 (full) or more, not " +
                 std::to_string(truncation) + "."};
  const int lag = model.structure().maxLag();
  if (data.size() <= lag)
    return Error{"The Elman model needs more than " + std::to_string(lag) +
                 " samples to train on (got " + std::to_string(data.size()) + ")."};
  Eigen::VectorXd targets;
  auto x = model.regressors(data, &targets);
  if (!x) return x.error();
  return ElmanProblem(model.network(), std::move(x.value()), std::move(targets), truncation);
}

void ElmanProblem::evaluate(Eigen::Index begin, Eigen::Index end, Eigen::VectorXd& residuals,
                            Eigen::MatrixXd* jacobian) const {
  assert(0 <= begin && begin <= end && end <= residualCount());
  const auto x = regressors_.topRows(end);
  if (!jacobian) {
    residuals = network_.forward(x).tail(end - begin) - targets_.segment(begin, end - begin);
    return;
  }
  if (begin == 0) {  // the trainers' call: straight into the caller's matrix
    residuals = network_.jacobian(x, *jacobian) - targets_.head(end);
    return;
  }
  Eigen::MatrixXd full;
  residuals = network_.jacobian(x, full).tail(end - begin) - targets_.segment(begin, end - begin);
  *jacobian = full.bottomRows(end - begin);
}

Eigen::VectorXd ElmanProblem::gradient(Eigen::VectorXd* residuals) const {
  return network_.gradient(regressors_, targets_, truncation_, residuals);
}

void ElmanProblem::setTruncation(int truncation) {
  assert(truncation >= 0);
  truncation_ = truncation;
}

}  // namespace airmotor
