#pragma once
// First-order Takagi-Sugeno-Kang fuzzy inference as Jang's ANFIS (Jang 1993, IEEE SMC 23(3);
// the study's eq. 20-21): membership functions per input, product t-norm, normalised firing
// strengths, linear consequents, weighted average.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "common/result.h"
#include "model/membership.h"

namespace airmotor {

/// A first-order TSK model of `inputs` inputs: mfs[j] are input j's membership functions;
/// rule r fires with w_r = prod_j mfs[j][mf_rj](x_j) and proposes f_r = c_r . [x, 1]; the output
/// is sum_r w_r f_r / sum_r w_r. When no rule fires (sum w = 0) the output is the mean of the
/// rules' outputs f_r, a finite value. Each input has a range (a .fis file's Range); inputs
/// outside it are clipped to it before evaluation, as MATLAB's evalfis does, so that the
/// linear consequents do not extrapolate without bound (a free run stays bounded).
class Anfis {
 public:
  struct Rule {
    std::vector<int> mf;         ///< per input, the index into mfs[j]
    Eigen::VectorXd consequent;  ///< inputs + 1 coefficients: x_1 .. x_n, then the constant
  };

  Anfis() = default;
  /// Checks the parts: every rule names an existing MF of every input, consequents of inputs + 1
  /// values, every MF valid, at least one rule.
  static Result<Anfis> fromParts(std::vector<std::vector<Membership>> mfs, std::vector<Rule> rules);
  /// Input ranges [lo_j, hi_j] (default: unbounded); fails unless lo < hi for every input.
  Status setRanges(const Eigen::VectorXd& lo, const Eigen::VectorXd& hi);
  const Eigen::VectorXd& rangeLow() const { return lo_; }
  const Eigen::VectorXd& rangeHigh() const { return hi_; }
  /// Grid partition (MATLAB genfis1): `count[j]` MFs of `kind` evenly spread over
  /// [lo[j], hi[j]] (also the input ranges), neighbours crossing at 0.5 (gbell slope b = 2); one
  /// rule for every combination of MFs (prod count[j] rules), consequents zero.
  static Result<Anfis> grid(const std::vector<int>& count, MembershipKind kind,
                            const Eigen::VectorXd& lo, const Eigen::VectorXd& hi);
  /// Subtractive clustering (Chiu 1994; MATLAB genfis2/subclust): cluster centres of the rows
  /// of X (one per row of the result, in X's units) with influence radius `radius` (a share of
  /// each input's range, 0 < radius <= 1); squash 1.25, accept 0.5, reject 0.15 as subclust's
  /// defaults. Records of more than 5000 rows are thinned evenly to 5000 first (the potentials
  /// cost O(N^2)).
  static Result<Eigen::MatrixXd> subtractiveClusters(const Eigen::MatrixXd& X, double radius);
  /// One rule per cluster centre: each input gets one Gaussian MF per rule, centred on the
  /// cluster, sigma = radius * range / sqrt(8) (genfis2); consequents zero; ranges = the data's.
  static Result<Anfis> clustered(const Eigen::MatrixXd& X, double radius);
  /// How many rules and parameters a grid partition gives; fails (with a sentence saying why
  /// and what to do) beyond `maxRules` rules or `maxParameters` parameters.
  struct Size {
    long long rules = 0;
    long long premise = 0;
    long long consequent = 0;
  };
  static Result<Size> gridSize(const std::vector<int>& count, MembershipKind kind, int inputs,
                               long long maxRules = 20000, long long maxParameters = 2'000'000);

  int inputCount() const { return static_cast<int>(mfs_.size()); }
  int ruleCount() const { return static_cast<int>(rules_.size()); }
  const std::vector<std::vector<Membership>>& memberships() const { return mfs_; }
  const std::vector<Rule>& rules() const { return rules_; }
  /// Editing: the caller keeps the function valid (validate()).
  Membership& membership(int input, int index) {
    return mfs_[std::size_t(input)][std::size_t(index)];
  }
  void setConsequent(int rule, const Eigen::VectorXd& c);

  /// Premise parameters in order input, MF, parameter; consequents rule by rule.
  Eigen::VectorXd premiseParameters() const;
  void setPremiseParameters(const Eigen::VectorXd& p);
  Eigen::Index premiseCount() const;
  Eigen::VectorXd consequentParameters() const;
  void setConsequentParameters(const Eigen::VectorXd& c);
  Eigen::Index consequentCount() const { return Eigen::Index(rules_.size()) * (inputCount() + 1); }

  /// The rules as sentences, one per rule (issue 23, as MATLAB's showrule in its verbose form):
  /// "If y(k-1) is MF1 and u(k-1) is MF2 then y(k) = 0.92 y(k-1) - 0.0031 u(k-1) + 1.2", the
  /// inputs named by `inputNames` (input j+1 is "x<j+1>" when there are too few), the output by
  /// `output`, the coefficients with `digits` significant digits; a zero coefficient is left out.
  std::vector<std::string> ruleTexts(const std::vector<std::string>& inputNames,
                                     const std::string& output = "y", int digits = 4) const;

  double evaluate(const double* x) const;
  /// Outputs for every row of X (rows x inputCount()).
  Eigen::VectorXd evaluate(const Eigen::MatrixXd& X) const;
  /// Normalised firing strengths of every rule for every row (rows x ruleCount()); a row where
  /// no rule fires gets 1 / ruleCount() for each.
  Eigen::MatrixXd normalisedStrengths(const Eigen::MatrixXd& X) const;
  /// The least-squares design matrix of the consequents: row i, block r = wbar_ir [x_i, 1].
  Eigen::MatrixXd consequentDesign(const Eigen::MatrixXd& X) const;
  /// The same into `A` (resized only when its shape differs: a buffer kept across epochs
  /// avoids mapping fresh pages for every epoch's matrix).
  void consequentDesign(const Eigen::MatrixXd& X, Eigen::MatrixXd& A) const;
  /// Gradient of 1/2 sum_i (f(x_i) - t_i)^2 with respect to the premise parameters (the
  /// consequents fixed), in premiseParameters() order; also returns the SSE.
  double premiseGradient(const Eigen::MatrixXd& X, const Eigen::VectorXd& t,
                         Eigen::VectorXd& gradient) const;
  /// Keeps every MF valid (Membership::constrain).
  void constrain(double minWidth);

  std::string validate() const;

 private:
  Eigen::MatrixXd clipped(const Eigen::MatrixXd& X) const;

  std::vector<std::vector<Membership>> mfs_;
  std::vector<Rule> rules_;
  Eigen::VectorXd lo_;
  Eigen::VectorXd hi_;
};

}  // namespace airmotor
