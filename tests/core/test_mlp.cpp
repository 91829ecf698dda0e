// Tests of the MLP: parameter layout, Nguyen-Widrow initialisation, batch forward, and the
// backpropagated Jacobian (and the gradient of NarxMlpProblem) against central differences.

#include <QTest>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "common/random.h"
#include "model/mlp.h"
#include "model/narx_mlp.h"
#include "model/tansig.h"
#include "test_support.h"

using airmotor::test::isSentence;
using airmotor::test::vec;

using airmotor::Mlp;
using airmotor::MlpInit;
using airmotor::mlpInitName;
using airmotor::MlpOptions;
using airmotor::NarxMlpProblem;
using airmotor::OutputActivation;
using airmotor::parseMlpInit;
using airmotor::Random;
using airmotor::tansigInPlace;

Q_DECLARE_METATYPE(std::vector<int>)
Q_DECLARE_METATYPE(OutputActivation)

namespace {

Eigen::MatrixXd randomMatrix(Random& random, Eigen::Index rows, Eigen::Index cols) {
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index j = 0; j < cols; ++j)
    for (Eigen::Index i = 0; i < rows; ++i)
      m(i, j) = random.uniform(-1.0, 1.0);
  return m;
}

MlpOptions options(std::vector<int> hidden, OutputActivation output = OutputActivation::Linear) {
  MlpOptions o;
  o.hidden = std::move(hidden);
  o.output = output;
  return o;
}

// Central differences of f(w) (a vector function) at w, step h per parameter.
template <class F>
Eigen::MatrixXd centralDifferences(const Eigen::VectorXd& w, Eigen::Index rows, F f) {
  const double h = 1e-5;
  Eigen::MatrixXd J(rows, w.size());
  for (Eigen::Index j = 0; j < w.size(); ++j) {
    Eigen::VectorXd plus = w, minus = w;
    plus(j) += h;
    minus(j) -= h;
    J.col(j) = (f(plus) - f(minus)) / (2.0 * h);
  }
  return J;
}

// Row blocks of different sizes may take different matrix-product kernels: equal to rounding.
double maxDifference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return HUGE_VAL;
  return a.size() == 0 ? 0.0 : (a - b).cwiseAbs().maxCoeff();
}

double relativeError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).norm() / std::max(b.norm(), 1e-300);
}

}  // namespace

class TestMlp : public QObject {
  Q_OBJECT

 private slots:
  void parameterCount_data();
  void parameterCount();
  void layoutByHand();
  void parameterRoundTrip();
  void optionsAndNames();
  void nguyenWidrowIsSeeded();
  void nguyenWidrowMagnitudes();
  void nguyenWidrow1990Magnitudes();
  void tansigMatchesStdTanh();
  void batchForwardEqualsPerRow_data();
  void batchForwardEqualsPerRow();
  void satLinClips();
  void jacobianMatchesFiniteDifferences_data();
  void jacobianMatchesFiniteDifferences();
  void jacobianOfRowRange();
  void problemGradientMatchesFiniteDifferences();
  void singleRowGradientsMatchFiniteDifferences_data();
  void singleRowGradientsMatchFiniteDifferences();
  void problemBlocksAreIndependent();
  void meanIsTheMembersMean_data();
  void meanIsTheMembersMean();
  void meanRefusesWhatIsNotAMean();
  void meanOfDifferentSizesIsTheMembersMean();
  void widenedNetworkReadsItsOwnInputs();
  void narxMeanPredictsTheMembersMean();
  void narxMeanRefusesOtherData();
};

void TestMlp::parameterCount_data() {
  QTest::addColumn<int>("inputs");
  QTest::addColumn<std::vector<int>>("hidden");
  QTest::addColumn<int>("count");
  QTest::newRow("4-15-1 (the study)") << 4 << std::vector<int>{15} << 91;
  QTest::newRow("linear neuron") << 3 << std::vector<int>{} << 4;
  QTest::newRow("2-5-3-1") << 2 << std::vector<int>{5, 3} << 5 * 3 + 3 * 6 + 4;
}

void TestMlp::parameterCount() {
  QFETCH(int, inputs);
  QFETCH(std::vector<int>, hidden);
  QFETCH(int, count);
  const Mlp mlp = Mlp::create(inputs, options(hidden), 1);
  QCOMPARE(mlp.parameterCount(), Eigen::Index(count));
  QCOMPARE(mlp.parameters().size(), Eigen::Index(count));
  QCOMPARE(mlp.inputCount(), inputs);
  QCOMPARE(mlp.hiddenSizes(), hidden);
}

void TestMlp::layoutByHand() {
  // W1 = [1 2; 3 4], b1 = [0.5 -0.5], w_o = [1 -1], b_o = 0.25.
  Mlp mlp(2, options({2}));
  mlp.setParameters(vec({1, 2, 3, 4, 0.5, -0.5, 1, -1, 0.25}));
  const double x[] = {0.1, 0.2};
  const double expected = std::tanh(0.1 + 0.4 + 0.5) - std::tanh(0.3 + 0.8 - 0.5) + 0.25;
  QVERIFY(std::abs(mlp.evaluate(x) - expected) <= 1e-15);
}

void TestMlp::parameterRoundTrip() {
  Mlp mlp = Mlp::create(3, options({4, 2}), 9);
  Random random(4);
  const Eigen::VectorXd w = randomMatrix(random, mlp.parameterCount(), 1);
  mlp.setParameters(w);
  QCOMPARE(mlp.parameters(), w);
  Mlp copy(3, options({4, 2}));
  copy.setParameters(mlp.parameters());
  const Eigen::MatrixXd X = randomMatrix(random, 10, 3);
  QCOMPARE(copy.evaluate(X), mlp.evaluate(X));
}

void TestMlp::optionsAndNames() {
  QVERIFY(MlpOptions{}.validate().empty());
  QCOMPARE(MlpOptions{}.hidden, std::vector<int>{15});
  QVERIFY(isSentence(options({3, 0}).validate()));
  QVERIFY(isSentence(options({-2}).validate()));
  QVERIFY(options({}).validate().empty());
  for (OutputActivation a : {OutputActivation::Linear, OutputActivation::SatLin})
    QVERIFY(airmotor::parseOutputActivation(airmotor::outputActivationName(a)) == a);
  QVERIFY(airmotor::parseOutputActivation("purelin") == OutputActivation::Linear);
  QVERIFY(airmotor::parseOutputActivation("satlins") == OutputActivation::SatLin);
  QVERIFY(!airmotor::parseOutputActivation("logsig").has_value());
}

void TestMlp::nguyenWidrowIsSeeded() {
  MlpOptions initnw;
  initnw.init = MlpInit::Initnw;
  const Mlp a = Mlp::create(4, initnw, 42);
  const Mlp b = Mlp::create(4, initnw, 42);
  const Mlp c = Mlp::create(4, initnw, 43);
  QCOMPARE(a.parameters(), b.parameters());
  // Every weight differs; the hidden biases are +-|fixed spread| (sign of the first weight).
  const Eigen::VectorXd& pa = a.parameters();
  const Eigen::VectorXd& pc = c.parameters();
  QVERIFY(((pa.head(60) - pc.head(60)).array() != 0.0).all());
  QVERIFY(((pa.tail(16) - pc.tail(16)).array() != 0.0).all());
  QVERIFY((pa.segment(60, 15).cwiseAbs() - pc.segment(60, 15).cwiseAbs()).norm() <= 1e-14);
  QVERIFY(pa.segment(60, 15) != pc.segment(60, 15));
}

void TestMlp::nguyenWidrowMagnitudes() {
  // initnw for tansig (active input range [-2, 2]) on inputs in [-1, 1]: rows of length
  // 2 * 0.7 * S^(1/R), biases 2 * 0.7 * S^(1/R) * linspace(-1, 1, S) * sign(w(:, 1)).
  for (OutputActivation output : {OutputActivation::Linear, OutputActivation::SatLin}) {
    const std::vector<int> hidden{6, 3};
    MlpOptions o = options(hidden, output);
    o.init = MlpInit::Initnw;
    const Mlp mlp = Mlp::create(4, o, 17);
    const Eigen::VectorXd& w = mlp.parameters();
    Eigen::Index offset = 0;
    int m = 4;
    for (int n : hidden) {
      const double magnitude = 1.4 * std::pow(n, 1.0 / m);
      for (int i = 0; i < n; ++i) {
        const Eigen::VectorXd row = w.segment(offset + i * m, m);
        QVERIFY(std::abs(row.norm() - magnitude) <= 1e-12 * magnitude);
        const double spread = -1.0 + 2.0 * i / (n - 1);
        const double bias = magnitude * spread * (row(0) > 0 ? 1.0 : -1.0);
        QVERIFY(std::abs(w(offset + n * m + i) - bias) <= 1e-12 * magnitude);
      }
      offset += n * (m + 1);
      m = n;
    }
    const Eigen::VectorXd out = w.segment(offset, m);
    const double bias = w(offset + m);
    if (output == OutputActivation::Linear) {
      QVERIFY(out.cwiseAbs().maxCoeff() <= 1.0 && std::abs(bias) <= 1.0);
    } else {
      QVERIFY(std::abs(out.norm() - 0.7) <= 1e-12);
      QCOMPARE(bias, 0.0);
    }
  }
}

void TestMlp::nguyenWidrow1990Magnitudes() {
  // Nguyen & Widrow (1990): rows of length beta = 0.7 S^(1/R), biases in [-beta, beta), a linear
  // output in [-0.5, 0.5); the biases are random (not MATLAB's even spread) and seeded.
  const std::vector<int> hidden{15};
  const Mlp mlp = Mlp::create(4, options(hidden), 5);
  QCOMPARE(mlp.parameters(), Mlp::create(4, options(hidden), 5).parameters());
  QVERIFY(mlp.parameters() != Mlp::create(4, options(hidden), 6).parameters());
  const Eigen::VectorXd& w = mlp.parameters();
  const double beta = 0.7 * std::pow(15.0, 1.0 / 4.0);
  Eigen::VectorXd biases = w.segment(60, 15);
  for (int i = 0; i < 15; ++i) {
    QVERIFY(std::abs(w.segment(4 * i, 4).norm() - beta) <= 1e-12 * beta);
    QVERIFY(std::abs(biases(i)) <= beta);
  }
  // Not evenly spread: the sorted biases are no linspace.
  std::sort(biases.begin(), biases.end());
  QVERIFY((biases - Eigen::VectorXd::LinSpaced(15, -beta, beta)).cwiseAbs().maxCoeff() > 0.05);
  QVERIFY(w.tail(16).cwiseAbs().maxCoeff() <= 0.5);
  const Mlp sat = Mlp::create(4, options(hidden, OutputActivation::SatLin), 5);
  QVERIFY(std::abs(sat.parameters().segment(75, 15).norm() - 0.7) <= 1e-12);
  QVERIFY(std::abs(sat.parameters()(90)) <= 0.7);
  QCOMPARE(std::string(mlpInitName(MlpInit::Initnw)), std::string("initnw"));
  QCOMPARE(parseMlpInit("nguyen-widrow"), std::optional<MlpInit>(MlpInit::NguyenWidrow));
  QVERIFY(!parseMlpInit("glorot"));
}

void TestMlp::tansigMatchesStdTanh() {
  // The vectorised tanh against the C library's, on a dense grid over [-20, 20], around the
  // switch at |x| = 0.01, at tiny and huge arguments and at the special values.
  Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(400001, -20.0, 20.0);
  Eigen::VectorXd near = Eigen::VectorXd::LinSpaced(2001, 0.009, 0.011);
  Eigen::VectorXd all(x.size() + 2 * near.size() + 6);
  all << x, near, -near, 1e-300, -1e-17, 3e-9, 400.0, -800.0, 0.0;
  Eigen::VectorXd t = all;
  tansigInPlace(t);
  double worstAbs = 0.0, worstRel = 0.0;
  for (Eigen::Index i = 0; i < all.size(); ++i) {
    const double expected = std::tanh(all(i));
    const double error = std::abs(t(i) - expected);
    worstAbs = std::max(worstAbs, error);
    if (expected != 0.0) worstRel = std::max(worstRel, error / std::abs(expected));
  }
  QVERIFY2(worstAbs <= 6e-16, QByteArray::number(worstAbs).constData());
  QVERIFY2(worstRel <= 6e-14, QByteArray::number(worstRel).constData());
  Eigen::MatrixXd special(2, 2);
  special << std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
      std::numeric_limits<double>::quiet_NaN(), 0.5;
  tansigInPlace(special);
  QCOMPARE(special(0, 0), 1.0);
  QCOMPARE(special(0, 1), -1.0);
  QVERIFY(std::isnan(special(1, 0)));
  QVERIFY(std::abs(special(1, 1) - std::tanh(0.5)) <= 1e-16);
}

void TestMlp::batchForwardEqualsPerRow_data() {
  QTest::addColumn<int>("inputs");
  QTest::addColumn<std::vector<int>>("hidden");
  QTest::addColumn<int>("rows");
  QTest::newRow("4-15-1, several blocks") << 4 << std::vector<int>{15} << 1000;
  QTest::newRow("3-linear") << 3 << std::vector<int>{} << 7;
  QTest::newRow("5-8-4-1") << 5 << std::vector<int>{8, 4} << 300;
}

void TestMlp::batchForwardEqualsPerRow() {
  QFETCH(int, inputs);
  QFETCH(std::vector<int>, hidden);
  QFETCH(int, rows);
  const Mlp mlp = Mlp::create(inputs, options(hidden), 3);
  Random random(8);
  const Eigen::MatrixXd X = randomMatrix(random, rows, inputs);
  const Eigen::VectorXd batch = mlp.evaluate(X);
  QCOMPARE(batch.size(), Eigen::Index(rows));
  for (Eigen::Index i = 0; i < rows; ++i) {
    const Eigen::VectorXd x = X.row(i).transpose();
    QVERIFY(std::abs(batch(i) - mlp.evaluate(x.data())) <= 1e-13 * (1.0 + std::abs(batch(i))));
  }
  Eigen::VectorXd part;
  mlp.evaluate(X, 3, rows - 2, part);
  QVERIFY(maxDifference(part, batch.segment(3, rows - 5)) <= 1e-14);
}

void TestMlp::satLinClips() {
  Mlp mlp = Mlp::create(2, options({5}, OutputActivation::SatLin), 1);
  Eigen::VectorXd w = mlp.parameters();
  w.tail(6) *= 20.0;  // a large output layer: most outputs clip
  mlp.setParameters(w);
  Random random(5);
  const Eigen::VectorXd y = mlp.evaluate(randomMatrix(random, 200, 2));
  QCOMPARE(y.cwiseAbs().maxCoeff(), 1.0);
  QVERIFY((y.array().abs() < 1.0).any());
}

void TestMlp::jacobianMatchesFiniteDifferences_data() {
  QTest::addColumn<int>("inputs");
  QTest::addColumn<std::vector<int>>("hidden");
  QTest::addColumn<OutputActivation>("output");
  QTest::addColumn<int>("rows");
  QTest::addColumn<bool>("bypass");
  const auto linear = OutputActivation::Linear;
  const auto satlin = OutputActivation::SatLin;
  QTest::newRow("1-1-1") << 1 << std::vector<int>{1} << linear << 20 << false;
  QTest::newRow("4-15-1, across blocks") << 4 << std::vector<int>{15} << linear << 600 << false;
  QTest::newRow("3-linear neuron") << 3 << std::vector<int>{} << linear << 20 << false;
  QTest::newRow("3-5-4-1") << 3 << std::vector<int>{5, 4} << linear << 50 << false;
  QTest::newRow("2-3-6-2-1") << 2 << std::vector<int>{3, 6, 2} << linear << 50 << false;
  QTest::newRow("4-6-1 satlin") << 4 << std::vector<int>{6} << satlin << 300 << false;
  QTest::newRow("2-4-3-1 satlin") << 2 << std::vector<int>{4, 3} << satlin << 300 << false;
  // Issue 18: the linear bypass (direct input-to-output weights).
  QTest::newRow("4-15-1 bypass, across blocks")
      << 4 << std::vector<int>{15} << linear << 600 << true;
  QTest::newRow("3-5-4-1 bypass") << 3 << std::vector<int>{5, 4} << linear << 50 << true;
}

void TestMlp::jacobianMatchesFiniteDifferences() {
  QFETCH(int, inputs);
  QFETCH(std::vector<int>, hidden);
  QFETCH(OutputActivation, output);
  QFETCH(int, rows);
  QFETCH(bool, bypass);
  MlpOptions o = options(hidden, output);
  o.init = MlpInit::Initnw;  // larger weights: some satlin rows clip
  o.bypass = bypass;
  Mlp mlp = Mlp::create(inputs, o, 21);
  QCOMPARE(mlp.hasBypass(), bypass);
  if (bypass) QVERIFY(mlp.parameters().tail(inputs).isZero(0.0));  // it starts at zero
  Random random(6);
  Eigen::VectorXd w = mlp.parameters();
  for (Eigen::Index j = 0; j < w.size(); ++j)
    w(j) += random.uniform(-0.3, 0.3);
  const Eigen::Index outputBlock = hidden.empty() ? inputs + 1 : hidden.back() + 1;
  if (output == OutputActivation::SatLin) w.tail(outputBlock) *= 3.0;  // some rows clip
  mlp.setParameters(w);
  Eigen::MatrixXd X = randomMatrix(random, rows, inputs);

  if (output == OutputActivation::SatLin) {
    // Keep rows whose net input is away from the clip points +-1, where the derivative jumps.
    Mlp linear(inputs, options(hidden));
    linear.setParameters(w);
    const Eigen::VectorXd z = linear.evaluate(X);
    std::vector<Eigen::Index> keep;
    int clipped = 0;
    for (Eigen::Index i = 0; i < rows; ++i) {
      if (std::abs(std::abs(z(i)) - 1.0) < 1e-2) continue;
      keep.push_back(i);
      clipped += std::abs(z(i)) > 1.0;
    }
    QVERIFY(clipped > 0 && clipped < static_cast<int>(keep.size()));
    X = Eigen::MatrixXd(X(keep, Eigen::all));
  }

  Eigen::VectorXd out;
  Eigen::MatrixXd J;
  mlp.jacobian(X, 0, X.rows(), out, J);
  QCOMPARE(J.rows(), X.rows());
  QCOMPARE(J.cols(), mlp.parameterCount());
  QVERIFY((out - mlp.evaluate(X)).cwiseAbs().maxCoeff() <= 1e-13);
  Mlp probe = mlp;
  const Eigen::MatrixXd numeric = centralDifferences(w, X.rows(), [&](const Eigen::VectorXd& v) {
    probe.setParameters(v);
    return probe.evaluate(X);
  });
  const double error = relativeError(J, numeric);
  QVERIFY2(error < 1e-6, qPrintable(QString("relative error %1").arg(error)));
  // Column by column too, so that a small parameter block cannot hide behind a large one.
  for (Eigen::Index j = 0; j < J.cols(); ++j) {
    const double scale = std::max(numeric.col(j).norm(), 1e-3 * numeric.norm());
    QVERIFY2((J.col(j) - numeric.col(j)).norm() < 1e-6 * scale,
             qPrintable(QString("parameter %1").arg(j)));
  }
}

void TestMlp::jacobianOfRowRange() {
  const Mlp mlp = Mlp::create(3, options({7, 5}), 2);
  Random random(1);
  const Eigen::MatrixXd X = randomMatrix(random, 700, 3);
  Eigen::VectorXd all, part;
  Eigen::MatrixXd jAll, jPart;
  mlp.jacobian(X, 0, 700, all, jAll);
  mlp.jacobian(X, 250, 611, part, jPart);
  QVERIFY(maxDifference(part, all.segment(250, 361)) <= 1e-14);
  QVERIFY(maxDifference(jPart, jAll.middleRows(250, 361)) <= 1e-14);
  mlp.jacobian(X, 5, 5, part, jPart);
  QCOMPARE(jPart.rows(), Eigen::Index(0));
}

void TestMlp::problemGradientMatchesFiniteDifferences() {
  // The trainers' gradient J' r of 1/2 sum r^2 against central differences of the loss.
  Mlp mlp = Mlp::create(4, options({8}), 13);
  Random random(12);
  const Eigen::MatrixXd X = randomMatrix(random, 120, 4);
  const Eigen::VectorXd t = randomMatrix(random, 120, 1);
  NarxMlpProblem problem(mlp, X, t);
  QCOMPARE(problem.residualCount(), Eigen::Index(120));
  QCOMPARE(problem.parameterCount(), mlp.parameterCount());
  QVERIFY(problem.rowsIndependent());
  Eigen::VectorXd r;
  Eigen::MatrixXd J;
  problem.evaluate(0, 120, r, &J);
  QVERIFY((r - (mlp.evaluate(X) - t)).cwiseAbs().maxCoeff() <= 1e-13);
  const Eigen::VectorXd gradient = J.transpose() * r;
  const Eigen::VectorXd w = problem.parameters();
  const Eigen::MatrixXd numeric = centralDifferences(w, 1, [&](const Eigen::VectorXd& v) {
    problem.setParameters(v);
    Eigen::VectorXd residuals;
    problem.evaluate(0, 120, residuals, nullptr);
    return Eigen::VectorXd::Constant(1, 0.5 * residuals.squaredNorm());
  });
  problem.setParameters(w);
  const double error = relativeError(gradient, numeric.row(0).transpose());
  QVERIFY2(error < 1e-6, qPrintable(QString("relative error %1").arg(error)));
  QCOMPARE(mlp.parameters(), w);  // the problem writes through to the network
}

void TestMlp::singleRowGradientsMatchFiniteDifferences_data() {
  QTest::addColumn<std::vector<int>>("hidden");
  QTest::addColumn<OutputActivation>("output");
  QTest::newRow("4-15-1") << std::vector<int>{15} << OutputActivation::Linear;
  QTest::newRow("4-5-3-1") << std::vector<int>{5, 3} << OutputActivation::Linear;
  QTest::newRow("4-linear neuron") << std::vector<int>{} << OutputActivation::Linear;
  QTest::newRow("4-6-1 satlin") << std::vector<int>{6} << OutputActivation::SatLin;
  QTest::newRow("4-5-3-1 bypass") << std::vector<int>{5, 3} << OutputActivation::Linear;
}

void TestMlp::singleRowGradientsMatchFiniteDifferences() {
  // d out / d w and d out / d x of one row, against central differences of evaluate().
  QFETCH(std::vector<int>, hidden);
  QFETCH(OutputActivation, output);
  MlpOptions o = options(hidden, output);
  o.bypass = QString(QTest::currentDataTag()).contains("bypass");
  Mlp mlp = Mlp::create(4, o, 31);
  Random random(9);
  if (o.bypass) {  // nonzero bypass weights
    Eigen::VectorXd w = mlp.parameters();
    for (Eigen::Index j = mlp.bypassOffset(); j < w.size(); ++j)
      w(j) = random.uniform(-1, 1);
    mlp.setParameters(w);
  }
  const Eigen::VectorXd x = randomMatrix(random, 4, 1);
  Eigen::VectorXd dw(mlp.parameterCount()), dx(4);
  const double y = mlp.gradients(x.data(), dw.data(), dx.data());
  QVERIFY(std::abs(y - mlp.evaluate(x.data())) <= 1e-15);
  const Eigen::VectorXd w = mlp.parameters();
  const Eigen::MatrixXd numericW = centralDifferences(w, 1, [&](const Eigen::VectorXd& v) {
    mlp.setParameters(v);
    return Eigen::VectorXd::Constant(1, mlp.evaluate(x.data()));
  });
  mlp.setParameters(w);
  const Eigen::MatrixXd numericX = centralDifferences(x, 1, [&](const Eigen::VectorXd& v) {
    return Eigen::VectorXd::Constant(1, mlp.evaluate(v.data()));
  });
  QVERIFY2(relativeError(dw, numericW.row(0).transpose()) < 1e-6,
           qPrintable(QString::number(relativeError(dw, numericW.row(0).transpose()))));
  QVERIFY2(relativeError(dx, numericX.row(0).transpose()) < 1e-6,
           qPrintable(QString::number(relativeError(dx, numericX.row(0).transpose()))));
  // The same numbers as the batch Jacobian's row.
  Eigen::VectorXd out;
  Eigen::MatrixXd J;
  mlp.jacobian(Eigen::MatrixXd(x.transpose()), 0, 1, out, J);
  QVERIFY(relativeError(dw, J.row(0).transpose()) < 1e-13);
}

void TestMlp::problemBlocksAreIndependent() {
  Mlp mlp = Mlp::create(2, options({5}), 4);
  Random random(3);
  NarxMlpProblem problem(mlp, randomMatrix(random, 500, 2), randomMatrix(random, 500, 1));
  Eigen::VectorXd r, r1, r2;
  Eigen::MatrixXd J, J1, J2;
  problem.evaluate(0, 500, r, &J);
  problem.evaluate(0, 317, r1, &J1);
  problem.evaluate(317, 500, r2, &J2);
  QVERIFY(maxDifference(r1, r.head(317)) <= 1e-14);
  QVERIFY(maxDifference(r2, r.tail(183)) <= 1e-14);
  QVERIFY(maxDifference(J1, J.topRows(317)) <= 1e-14);
  QVERIFY(maxDifference(J2, J.bottomRows(183)) <= 1e-14);
  Eigen::VectorXd residualsOnly;
  problem.evaluate(317, 500, residualsOnly, nullptr);
  QVERIFY((residualsOnly - r2).cwiseAbs().maxCoeff() <= 1e-14);
}

// Issue 18's ensembles: Mlp::mean of K networks evaluates to the mean of the K networks'
// outputs, computed one by one, for every shape a NARX MLP takes.
void TestMlp::meanIsTheMembersMean_data() {
  QTest::addColumn<std::vector<int>>("hidden");
  QTest::addColumn<bool>("bypass");
  QTest::addColumn<int>("count");
  QTest::newRow("no hidden layer") << std::vector<int>{} << false << 3;
  QTest::newRow("one layer") << std::vector<int>{5} << false << 4;
  QTest::newRow("one layer, bypass") << std::vector<int>{5} << true << 3;
  QTest::newRow("two layers, bypass") << std::vector<int>{4, 3} << true << 3;
  QTest::newRow("one member") << std::vector<int>{6} << false << 1;
}

void TestMlp::meanIsTheMembersMean() {
  QFETCH(std::vector<int>, hidden);
  QFETCH(bool, bypass);
  QFETCH(int, count);
  MlpOptions o = options(hidden);
  o.bypass = bypass;
  const int inputs = 5;
  std::vector<Mlp> members;
  for (int k = 0; k < count; ++k) {
    members.push_back(Mlp::create(inputs, o, 100 + std::uint64_t(k)));
    if (bypass) {  // a bypass starts at zero: give it weights of its own
      Random random(200 + std::uint64_t(k));
      Eigen::VectorXd w = members.back().parameters();
      for (Eigen::Index i = members.back().bypassOffset(); i < w.size(); ++i)
        w(i) = random.uniform(-1.0, 1.0);
      members.back().setParameters(w);
    }
  }
  std::vector<const Mlp*> pointers;
  for (const Mlp& m : members)
    pointers.push_back(&m);
  const airmotor::Result<Mlp> mean = Mlp::mean(pointers);
  QVERIFY2(mean.ok(), mean.ok() ? "" : mean.message().c_str());
  std::vector<int> widths;
  for (int n : hidden)
    widths.push_back(n * count);
  QCOMPARE(mean->hiddenSizes(), widths);
  QCOMPARE(mean->hasBypass(), bypass);
  Random random(5);
  const Eigen::MatrixXd X = randomMatrix(random, 40, inputs);
  Eigen::VectorXd expected = Eigen::VectorXd::Zero(X.rows());
  for (const Mlp& m : members)
    for (Eigen::Index r = 0; r < X.rows(); ++r) {
      const Eigen::VectorXd x = X.row(r).transpose();
      expected(r) += m.evaluate(x.data()) / count;
    }
  QVERIFY2(
      maxDifference(mean->evaluate(X), expected) <= 1e-12,
      qPrintable(QString("largest difference %1").arg(maxDifference(mean->evaluate(X), expected))));
}

void TestMlp::meanRefusesWhatIsNotAMean() {
  const Mlp a = Mlp::create(3, options({4}), 1);
  const Mlp b = Mlp::create(3, options({5, 2}), 2);  // another number of layers
  const Mlp c = Mlp::create(4, options({4}), 3);
  const Mlp clipped = Mlp::create(3, options({4}, OutputActivation::SatLin), 4);
  const Mlp wide = Mlp::create(3, options({4000}), 5);
  for (const std::vector<const Mlp*>& refused : {std::vector<const Mlp*>{},
                                                 {&a, &b},
                                                 {&a, &c},
                                                 {&clipped, &clipped},
                                                 {&wide, &wide, &wide}}) {
    const airmotor::Result<Mlp> mean = Mlp::mean(refused);
    QVERIFY(!mean.ok());
    QVERIFY2(isSentence(mean.message()), mean.message().c_str());
  }
  QVERIFY(Mlp::mean({&a, &a}).ok());
}

// A search's combination (issue 18): networks of different sizes averaged, each evaluated
// alone as the truth.
void TestMlp::meanOfDifferentSizesIsTheMembersMean() {
  for (bool bypass : {false, true}) {
    std::vector<Mlp> members;
    const std::vector<std::vector<int>> sizes{{3, 2}, {5, 4}, {1, 6}};
    for (std::size_t k = 0; k < sizes.size(); ++k) {
      MlpOptions o = options(sizes[k]);
      o.bypass = bypass;
      members.push_back(Mlp::create(4, o, 300 + k));
      Random random(400 + k);
      Eigen::VectorXd w = members.back().parameters();
      for (Eigen::Index i = members.back().bypassOffset(); i < w.size(); ++i)
        w(i) = random.uniform(-1.0, 1.0);
      members.back().setParameters(w);
    }
    const airmotor::Result<Mlp> mean = Mlp::mean({&members[0], &members[1], &members[2]});
    QVERIFY2(mean.ok(), mean.ok() ? "" : mean.message().c_str());
    QCOMPARE(mean->hiddenSizes(), (std::vector<int>{9, 12}));
    Random random(6);
    const Eigen::MatrixXd X = randomMatrix(random, 30, 4);
    Eigen::VectorXd expected = Eigen::VectorXd::Zero(X.rows());
    for (const Mlp& m : members)
      expected += m.evaluate(X) / 3.0;
    QVERIFY2(maxDifference(mean->evaluate(X), expected) <= 1e-12,
             qPrintable(QString("bypass %1: largest difference %2")
                            .arg(bypass)
                            .arg(maxDifference(mean->evaluate(X), expected))));
  }
}

// Mlp::withInputs: the wider network on x equals the network on the entries it names, whatever
// the other entries hold.
void TestMlp::widenedNetworkReadsItsOwnInputs() {
  for (const std::vector<int>& hidden :
       {std::vector<int>{}, std::vector<int>{4}, std::vector<int>{3, 2}}) {
    MlpOptions o = options(hidden);
    o.bypass = !hidden.empty();
    Mlp narrow = Mlp::create(3, o, 7);
    Eigen::VectorXd w = narrow.parameters();
    Random draws(8);
    for (Eigen::Index i = narrow.bypassOffset(); i < w.size(); ++i)
      w(i) = draws.uniform(-1.0, 1.0);
    narrow.setParameters(w);
    const std::vector<int> position{4, 0, 2};
    const airmotor::Result<Mlp> wide = narrow.withInputs(6, position);
    QVERIFY2(wide.ok(), wide.ok() ? "" : wide.message().c_str());
    QCOMPARE(wide->inputCount(), 6);
    Random random(9);
    const Eigen::MatrixXd X = randomMatrix(random, 25, 6);
    Eigen::MatrixXd picked(X.rows(), 3);
    for (int j = 0; j < 3; ++j)
      picked.col(j) = X.col(position[std::size_t(j)]);
    QVERIFY(maxDifference(wide->evaluate(X), narrow.evaluate(picked)) <= 1e-13);
  }
  const Mlp net = Mlp::create(3, options({2}), 1);
  for (const std::vector<int>& bad : {std::vector<int>{0, 1}, std::vector<int>{0, 1, 1},
                                      std::vector<int>{0, 1, 6}, std::vector<int>{-1, 1, 2}}) {
    const airmotor::Result<Mlp> refused = net.withInputs(6, bad);
    QVERIFY(!refused.ok());
    QVERIFY2(isSentence(refused.message()), refused.message().c_str());
  }
}

namespace {

airmotor::TimeSeries twoInputRecord(int samples, std::uint64_t seed) {
  Random random(seed);
  Eigen::VectorXd u1(samples), u2(samples), y(samples);
  for (int k = 0; k < samples; ++k) {
    u1(k) = random.uniform(-1.0, 1.0);
    u2(k) = random.uniform(0.0, 5.0);
    y(k) = random.uniform(-2.0, 3.0);
  }
  return airmotor::TimeSeries::create(0.1, {{"u1", "V", u1}, {"u2", "bar", u2}}, {{"y", "m", y}})
      .value();
}

}  // namespace

// NarxMlp::mean of members of different lags, delays, sizes: its one-step prediction is the
// mean of the members' own (each on its own regressor), from the wider maxLag on; its free
// run is the recursion of that mean, computed here step by step from the members' networks.
void TestMlp::narxMeanPredictsTheMembersMean() {
  using airmotor::NarxMlp;
  using airmotor::NarxStructure;
  const airmotor::TimeSeries data = twoInputRecord(60, 3);
  const airmotor::Normalisation scaling = airmotor::Normalisation::fit(data);
  const std::vector<NarxStructure> lags{{1, 2, 1, 2}, {3, 1, 2, 2}, {2, 3, 0, 2}};
  const std::vector<int> hidden{3, 5, 2};
  std::vector<NarxMlp> members;
  for (std::size_t k = 0; k < lags.size(); ++k) {
    MlpOptions o = options({hidden[k]});
    o.bypass = true;
    NarxMlp m = NarxMlp::create(lags[k], o, scaling, 50 + k).value();
    Eigen::VectorXd w = m.parameters();
    Random random(60 + k);
    for (Eigen::Index i = m.mlp().bypassOffset(); i < w.size(); ++i)
      w(i) = random.uniform(-0.3, 0.3);
    m.setParameters(w);
    members.push_back(std::move(m));
  }
  const airmotor::Result<NarxMlp> mean = NarxMlp::mean({&members[0], &members[1], &members[2]});
  QVERIFY2(mean.ok(), mean.ok() ? "" : mean.message().c_str());
  // ny the largest (3), nk the least (0), nu to the oldest input lag (nk + nu: 3, 3, 3) -> 3.
  QCOMPARE(mean->structure().ny, 3);
  QCOMPARE(mean->structure().nk, 0);
  QCOMPARE(mean->structure().nu, 3);
  const int lag = mean->structure().maxLag();
  const Eigen::VectorXd osa = mean->predictOsa(data);
  std::vector<Eigen::VectorXd> own;
  for (const NarxMlp& m : members)
    own.push_back(m.predictOsa(data));
  double worst = 0.0;
  for (int k = lag; k < data.size(); ++k) {
    double expected = 0.0;
    for (const Eigen::VectorXd& p : own)
      expected += p(k) / 3.0;
    worst = std::max(worst, std::abs(osa(k) - expected));
  }
  QVERIFY2(worst <= 1e-12, qPrintable(QString("OSA: largest difference %1").arg(worst)));
  // The free run: y(k) = mean of the members' predictions from the fed-back means, each
  // member's regressor filled in by hand (fillNarxRegressor's layout, normalised units).
  const Eigen::VectorXd run = mean->simulate(data);
  Eigen::VectorXd fed = data.y(0);
  for (int k = lag; k < data.size(); ++k) {
    double sum = 0.0;
    for (const NarxMlp& m : members) {
      const NarxStructure& s = m.structure();
      std::vector<double> x;
      for (int i = 1; i <= s.ny; ++i)
        x.push_back(scaling.outputs[0].apply(fed(k - i)));
      for (int c = 0; c < 2; ++c)
        for (int j = 0; j < s.nu; ++j)
          x.push_back(scaling.inputs[std::size_t(c)].apply(data.u(c)(k - s.nk - j)));
      sum += scaling.outputs[0].invert(m.mlp().evaluate(x.data()));
    }
    fed(k) = sum / 3.0;
  }
  const double runDifference =
      (run.tail(data.size() - lag) - fed.tail(data.size() - lag)).cwiseAbs().maxCoeff();
  QVERIFY2(runDifference <= 1e-10,
           qPrintable(QString("free run: largest difference %1").arg(runDifference)));
}

void TestMlp::narxMeanRefusesOtherData() {
  using airmotor::NarxMlp;
  const airmotor::TimeSeries a = twoInputRecord(40, 1), b = twoInputRecord(40, 2);
  const NarxMlp first =
      NarxMlp::create({2, 2, 1, 2}, options({3}), airmotor::Normalisation::fit(a), 1).value();
  const NarxMlp other =
      NarxMlp::create({2, 2, 1, 2}, options({3}), airmotor::Normalisation::fit(b), 2).value();
  for (const std::vector<const NarxMlp*>& refused :
       {std::vector<const NarxMlp*>{}, std::vector<const NarxMlp*>{&first, &other}}) {
    const airmotor::Result<NarxMlp> mean = NarxMlp::mean(refused);
    QVERIFY(!mean.ok());
    QVERIFY2(isSentence(mean.message()), mean.message().c_str());
  }
}

QTEST_APPLESS_MAIN(TestMlp)
#include "test_mlp.moc"
