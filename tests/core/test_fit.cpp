// Fitting end to end (core/train/fit.h): a teacher network is re-learned, ARX is solved, runs
// are deterministic and cancellable.
#include <QtTest>
#include <cmath>

#include "common/random.h"
#include "model/narx_mlp.h"
#include "train/fit.h"

using namespace airmotor;

namespace {

// Noise-free data from a teacher NARX MLP run in free run on a random-step input.
TimeSeries teacherData(const MlpOptions& shape, const NarxStructure& structure, Eigen::Index n) {
  Random random(11);
  Eigen::VectorXd u(n);
  for (Eigen::Index k = 0; k < n; ++k)
    u[k] = k % 7 == 0 || k == 0 ? random.uniform(-1, 1) : u[k - 1];
  const TimeSeries shell =
      TimeSeries::create(0.1, {{"u", "", u}}, {{"y", "", Eigen::VectorXd::Zero(n)}}).value();
  Normalisation identity;
  identity.inputs = {MinMaxScaling{-1, 1, -1, 1}};
  identity.outputs = {MinMaxScaling{-1, 1, -1, 1}};
  const NarxMlp teacher = NarxMlp::create(structure, shape, identity, 7).value();
  const Eigen::VectorXd y = teacher.simulate(shell);
  return TimeSeries::create(0.1, {{"u", "", u}}, {{"y", "", y}}).value();
}

}  // namespace

class TestFit : public QObject {
  Q_OBJECT

 private slots:
  // A network of the teacher's shape can represent the data exactly (the normalisation is affine
  // and is absorbed by the first and last layers), so LM must drive the error to ~0.
  void relearnsATeacherNetwork() {
    MlpOptions shape;
    shape.hidden = {3};
    const NarxStructure structure{1, 1, 1, 1};
    const TimeSeries data = teacherData(shape, structure, 400);
    FitOptions o;
    o.structure = structure;
    o.hidden = shape.hidden;
    o.epochs = 1000;
    o.restarts = 4;
    o.seed = 1;
    Result<FitResult> fit = fitModel(data, nullptr, o);
    QVERIFY2(fit.ok(), fit.ok() ? "" : fit.message().c_str());
    const double mse = fit->summary.history.back().trainMse;
    QVERIFY2(mse < 1e-10, qPrintable(QString("training MSE %1 (%2)")
                                         .arg(mse)
                                         .arg(QString::fromStdString(fit->summary.message))));
    const double osa = predictionMse(data.y(), fit->model->predictOsa(data), 1);
    QVERIFY2(osa < 1e-10, qPrintable(QString::number(osa)));
  }

  void sameSeedSameModel() {
    MlpOptions shape;
    shape.hidden = {4};
    const TimeSeries data = teacherData(shape, {2, 2, 1, 1}, 300);
    FitOptions o;
    o.hidden = {4};
    o.epochs = 30;
    o.seed = 3;
    Result<FitResult> a = fitModel(data, nullptr, o);
    Result<FitResult> b = fitModel(data, nullptr, o);
    QVERIFY(a.ok() && b.ok());
    QVERIFY(a->model->parameters() == b->model->parameters());
    o.seed = 4;
    Result<FitResult> c = fitModel(data, nullptr, o);
    QVERIFY(c->model->parameters() != a->model->parameters());
  }

  // The study's segmented training: 3 segments x 4 epochs is one run of 12 numbered epochs, and
  // progress reports exactly the merged history.
  void segmentsNumberEpochsOn() {
    const TimeSeries data = teacherData(MlpOptions{}, {2, 2, 1, 1}, 600);
    FitOptions o;
    o.hidden = {4};
    o.segments = 3;
    o.epochs = 4;
    std::vector<int> reported;
    Result<FitResult> fit = fitModel(
        data, nullptr, o, [&reported](const EpochRecord& e) { reported.push_back(e.epoch); });
    QVERIFY(fit.ok());
    QCOMPARE(fit->summary.epochs, 12);
    QCOMPARE(int(fit->summary.history.size()), 13);
    for (int i = 0; i < 13; ++i) {
      QCOMPARE(fit->summary.history[std::size_t(i)].epoch, i);
      QCOMPARE(reported[std::size_t(i)], i);
    }
  }

  void cancelsWithinAnEpoch() {
    MlpOptions shape;
    const TimeSeries data = teacherData(shape, {2, 2, 1, 1}, 300);
    FitOptions o;
    o.epochs = 100000;
    std::stop_source stop;
    Result<FitResult> fit = fitModel(
        data, nullptr, o,
        [&stop](const EpochRecord& e) {
          if (e.epoch == 5) stop.request_stop();
        },
        stop.get_token());
    QVERIFY(fit.ok());
    QCOMPARE(fit->summary.reason, StopReason::Cancelled);
    QCOMPARE(fit->summary.epochs, 5);
  }

  void arxIsSolvedAndOptionsAreChecked() {
    const TimeSeries data = teacherData(MlpOptions{}, {2, 2, 1, 1}, 300);
    FitOptions o;
    o.model = ModelKind::Arx;
    Result<FitResult> fit = fitModel(data, nullptr, o);
    QVERIFY(fit.ok());
    QCOMPARE(fit->summary.reason, StopReason::Solved);
    QCOMPARE(std::string(stopReasonName(StopReason::Solved)), std::string("solved"));
    o.model = ModelKind::Elman;
    o.hidden = {3, 3};
    Result<FitResult> bad = fitModel(data, nullptr, o);
    QVERIFY(!bad.ok());
    QVERIFY(bad.message().find("hidden") != std::string::npos);
  }
};

QTEST_APPLESS_MAIN(TestFit)
#include "test_fit.moc"
