#pragma once
// A feed-forward network with tansig hidden layers and one output neuron, as MATLAB's
// feedforwardnet: y = g(w_o . tanh(W_L ... tanh(W_1 x + b_1) ... + b_L) + b_o).

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/result.h"

namespace airmotor {

/// The transfer function of the output neuron.
enum class OutputActivation {
  Linear,  ///< purelin: y = z
  SatLin,  ///< satlins: y = clamp(z, -1, 1); derivative 1 for |z| <= 1, 0 where clipped
};

/// "linear" or "satlin" (for the model JSON).
const char* outputActivationName(OutputActivation activation);
/// The activation named "linear" / "satlin" (also MATLAB's "purelin" / "satlins"), or nullopt.
std::optional<OutputActivation> parseOutputActivation(std::string_view name);

/// How Mlp::create() draws the initial weights (both are Nguyen-Widrow's idea: each neuron's
/// active region covers a share of the input space).
enum class MlpInit {
  NguyenWidrow,  ///< as Nguyen & Widrow (1990): rows uniform, rescaled to 0.7 S^(1/R), random
                 ///< biases
  Initnw,        ///< as MATLAB's initnw: rows twice as long, biases spread evenly (the study's)
};

/// "nguyen-widrow", "initnw" (the CLI's --init).
const char* mlpInitName(MlpInit init);
std::optional<MlpInit> parseMlpInit(std::string_view name);

struct MlpOptions {
  /// The most neurons a hidden layer has.
  static constexpr int kMaxNeurons = 10000;

  /// Neurons of each tansig hidden layer, input side first; empty is a single linear neuron.
  std::vector<int> hidden{15};
  OutputActivation output = OutputActivation::Linear;
  MlpInit init = MlpInit::NguyenWidrow;
  /// Direct weights from every input to the output neuron besides the hidden layers (MATLAB's
  /// cascadeforwardnet input-output connection): z = w_o . h + b_o + v . x, so that the network
  /// holds a linear (ARX) model exactly with w_o = 0. Without hidden layers the output neuron is
  /// linear in x already, and the option adds nothing.
  bool bypass = false;

  /// Empty when every hidden layer has 1 .. kMaxNeurons neurons, else a sentence naming the
  /// layer.
  std::string validate() const;
};

/// The network. Parameter layout (parameters(), setParameters(), the columns of jacobian()):
/// layer by layer from the input side (hidden layers, then the output neuron); for a layer of
/// n neurons fed by m values, first its n x m weights row by row (neuron-major: all m weights of
/// neuron 0, then of neuron 1, ...), then its n biases. Layer l's block is n_l * (m_l + 1) long;
/// the total is parameterCount(). E.g. 4 inputs, 15 hidden: W1 (15 x 4, 60 values), b1 (15),
/// w_o (15), b_o (1) = 91 parameters. With a bypass, its inputCount() weights v come last (95).
///
/// A value type; evaluate() and jacobian() are const and thread-safe.
class Mlp {
 public:
  /// A network of `inputs` (>= 1) inputs and valid `options` (programmer error otherwise) with
  /// all parameters zero.
  Mlp(int inputs, const MlpOptions& options);
  Mlp() : Mlp(1, MlpOptions{}) {}

  /// The parameter count of the network Mlp(inputs, options) would have, without making it (a
  /// reader checks a file's count before it allocates); in 64 bits, exact for inputs >= 1 and
  /// valid options.
  static Eigen::Index parameterCount(int inputs, const MlpOptions& options);

  /// A network initialised as MATLAB's initnw for inputs normalised to [-1, 1], drawn from
  /// Random(seed), layer by layer, weights before biases. MlpInit::NguyenWidrow: each tansig
  /// layer of S neurons fed by R values gets rows of uniform [-0.5, 0.5) numbers rescaled to
  /// length beta = 0.7 * S^(1/R) and biases uniform in [-beta, beta); a Linear output neuron
  /// uniform [-0.5, 0.5) weights and bias, a SatLin one a row of length 0.7 and a bias in
  /// [-0.7, 0.7). MlpInit::Initnw (MATLAB): rows of uniform [-1, 1) numbers normalised to length
  /// 2 * 0.7 * S^(1/R) (tansig's active input range is [-2, 2]), and biases
  /// 2 * 0.7 * S^(1/R) * linspace(-1, 1, S)_i * sign(w_i1) (0 when S = 1); a Linear output gets
  /// uniform [-1, 1) weights and bias, as initnw falls back to rands; SatLin (active range
  /// [-1, 1]) a row of length 0.7 and bias 0. A bypass starts at zero (the draws are those of the
  /// same network without one). Same seed, same network.
  static Mlp create(int inputs, const MlpOptions& options, std::uint64_t seed);
  /// The mean of K networks' outputs as one network (an ensemble, FitOptions::ensemble; a
  /// search's combination, SearchOptions::combine): their hidden layers side by side (layer l
  /// holds the sum of the members' n_l neurons, member k's block after those of members 0..k-1,
  /// each fed by its own member's layer below alone, the weights from the other blocks zero), the
  /// output neuron's weights and the bypass's divided by K, its bias the members' mean. Its
  /// evaluate() is the mean of the members' to rounding. The members may differ in their layers'
  /// sizes, not in their number. Fails when there is no member, when the members differ in
  /// inputs, number of hidden layers or bypass, when an output is satlin (a mean of clipped
  /// outputs is not one clipped output), or when a layer would exceed MlpOptions::kMaxNeurons.
  static Result<Mlp> mean(const std::vector<const Mlp*>& members);
  /// The same network reading a longer input vector: `position[j]` is where its input j now is
  /// (of `inputs`), every other input gets zero weights (in the bypass too). evaluate(x) of the
  /// result equals this network's on the values x[position[0]], x[position[1]], ... Fails when
  /// `position` does not have inputCount() distinct values in 0 .. inputs - 1.
  Result<Mlp> withInputs(int inputs, const std::vector<int>& position) const;

  int inputCount() const { return inputs_; }
  /// Neurons of each hidden layer, input side first.
  const std::vector<int>& hiddenSizes() const { return hidden_; }
  OutputActivation outputActivation() const { return output_; }
  /// Whether the inputs reach the output neuron directly too (MlpOptions::bypass with at least
  /// one hidden layer); its weights start at bypassOffset().
  bool hasBypass() const { return bypass_; }
  Eigen::Index bypassOffset() const { return bypassOffset_; }
  /// The offset of the output neuron's weights (then its bias) in parameters().
  Eigen::Index outputOffset() const { return offsets_.back(); }
  Eigen::Index parameterCount() const { return parameters_.size(); }

  /// All weights and biases in the layout above.
  const Eigen::VectorXd& parameters() const { return parameters_; }
  /// w must have parameterCount() values (programmer error otherwise).
  void setParameters(const Eigen::VectorXd& w);

  /// The output for one input vector x[0 .. inputCount()). No allocation after the first call
  /// on a thread.
  double evaluate(const double* x) const;
  /// The outputs for every row of X (rows x inputCount()), computed in blocks of rows as matrix
  /// products.
  Eigen::VectorXd evaluate(const Eigen::MatrixXd& X) const;
  /// The outputs for rows [begin, end) of X into out (resized to end - begin).
  void evaluate(const Eigen::MatrixXd& X, Eigen::Index begin, Eigen::Index end,
                Eigen::VectorXd& out) const;
  /// Outputs of rows [begin, end) of X into out (resized to end - begin) and their Jacobian
  /// J(i, :) = d out_i / d w (resized to (end - begin) x parameterCount()) by backpropagation,
  /// in blocks of rows as matrix products.
  void jacobian(const Eigen::MatrixXd& X, Eigen::Index begin, Eigen::Index end,
                Eigen::VectorXd& out, Eigen::MatrixXd& J) const;
  /// The output for one input vector x, its gradient with respect to the parameters into dw
  /// (parameterCount() values, the layout above) and with respect to the inputs into dx
  /// (inputCount() values), by backpropagation: what a free run needs to chain the derivatives
  /// of fed-back outputs. Allocates nothing after the first call on a thread.
  double gradients(const double* x, double* dw, double* dx) const;

 private:
  int layerCount() const { return static_cast<int>(hidden_.size()) + 1; }
  int layerSize(int l) const { return l < layerCount() - 1 ? hidden_[std::size_t(l)] : 1; }
  int layerInputs(int l) const { return l == 0 ? inputs_ : hidden_[std::size_t(l - 1)]; }
  double activate(double z) const;
  struct Workspace;
  // Outputs of the block of rows [first, first + count) of X (count <= the workspace's block)
  // into out; when J is given, also their Jacobian into J's rows [row0, row0 + count).
  void runBlock(const Eigen::MatrixXd& X, Eigen::Index first, Eigen::Index count, double* out,
                Eigen::MatrixXd* J, Eigen::Index row0, Workspace& ws) const;

  int inputs_ = 1;
  std::vector<int> hidden_;
  OutputActivation output_ = OutputActivation::Linear;
  bool bypass_ = false;
  Eigen::Index bypassOffset_ = 0;  // start of the bypass weights (parameterCount() without one)
  Eigen::VectorXd parameters_;
  std::vector<Eigen::Index> offsets_;  // start of each layer's block in parameters_
  int widest_ = 1;                     // largest hidden layer (scratch size of evaluate)
};

}  // namespace airmotor
