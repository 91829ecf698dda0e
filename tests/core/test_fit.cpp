// Fitting end to end (core/engine/train/fit.h): a teacher network is re-learned, ARX is solved,
// runs are deterministic and cancellable.
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

#include "common/random.h"
#include "model/arx.h"
#include "model/narx.h"
#include "model/narx_anfis.h"
#include "model/narx_mlp.h"
#include "train/anfis_training.h"
#include "train/fit.h"
#include "train/mimo_fit.h"
#include "validate/prediction.h"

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

// teacherData of the default shape and lags 2, 2, 1 on 500 samples, with uniform noise of
// +-0.05 to overfit, so that the validation checks stop the training.
TimeSeries noisyTeacherData(std::uint64_t seed) {
  const TimeSeries data = teacherData(MlpOptions{}, {2, 2, 1, 1}, 500);
  Random noise(seed);
  Eigen::VectorXd y = data.y();
  for (Eigen::Index k = 0; k < y.size(); ++k)
    y[k] += 0.05 * noise.uniform(-1, 1);
  return TimeSeries::create(0.1, {{"u", "", data.u()}}, {{"y", "", y}}).value();
}

// The fit of noisyTeacherData(6) that the free-run checks' tests share: 25 tansig, 200 epochs, a
// hold-out of 0.3, checked on free runs; with `estimation`, on the whole estimation part's.
Result<FitResult> freeRunCheckedFit(const TimeSeries& data, bool estimation) {
  FitOptions o;
  o.structure = {2, 2, 1, 1};
  o.hidden = {25};
  o.epochs = 200;
  o.holdout = 0.3;
  o.freeRunChecks = true;
  o.checkEstimation = estimation;
  return fitModel(data, nullptr, o);
}

// A model's free-run MSE of `part` (lags 2) in its network's normalised units, as the
// validation checks record it.
double normalisedFreeRunMse(const Model& model, const TimeSeries& part) {
  const double scale = model.normalisation().outputs.front().gain();
  return predictionMse(part.y(), model.simulate(part), 2) * scale * scale;
}

// The least validation MSE a training's history recorded.
double leastRecordedCheck(const TrainingSummary& summary) {
  double least = std::numeric_limits<double>::infinity();
  for (const EpochRecord& e : summary.history)
    least = std::min(least, e.validationMse);
  return least;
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

  // The final epochs on the free-run error lower the free-run MSE of the same start (the
  // objective they minimise), on data the model cannot fit exactly: fewer lags and neurons than
  // the teacher, noise on the measured output. Where the model is wrong, the best one-step
  // predictor is not the best simulator.
  void freeRunEpochsLowerTheFreeRunError() {
    MlpOptions shape;
    shape.hidden = {6};
    TimeSeries data = teacherData(shape, {2, 2, 1, 1}, 500);
    Random random(5);
    Eigen::VectorXd noisy = data.y();
    for (Eigen::Index k = 0; k < noisy.size(); ++k)
      noisy[k] += 0.01 * random.uniform(-1, 1);
    data = TimeSeries::create(0.1, {{"u", "", data.u()}}, {{"y", "", noisy}}).value();
    FitOptions o;
    o.hidden = {3};
    o.structure = {1, 1, 1, 1};  // the teacher has two output and two input lags
    o.epochs = 30;
    o.seed = 2;
    Result<FitResult> osaOnly = fitModel(data, nullptr, o);
    o.freeRunEpochs = 25;
    std::vector<EpochRecord> seen;
    Result<FitResult> both =
        fitModel(data, nullptr, o, [&](const EpochRecord& e) { seen.push_back(e); });
    QVERIFY(osaOnly.ok() && both.ok());
    const double before = predictionMse(data.y(), osaOnly->model->simulate(data), 1);
    const double after = predictionMse(data.y(), both->model->simulate(data), 1);
    qInfo("free-run MSE after 30 OSA epochs %.4g, after 25 more on the free-run error %.4g", before,
          after);
    QVERIFY2(after < 0.9 * before, qPrintable(QString("%1 -> %2").arg(before).arg(after)));
    // And not merely because of the 25 extra epochs: 55 OSA epochs drift more in free run.
    FitOptions longer = o;
    longer.freeRunEpochs = 0;
    longer.epochs = 55;
    Result<FitResult> osaLonger = fitModel(data, nullptr, longer);
    QVERIFY(osaLonger.ok());
    const double same = predictionMse(data.y(), osaLonger->model->simulate(data), 1);
    qInfo("free-run MSE after 55 OSA epochs %.4g", same);
    QVERIFY2(after < 0.9 * same, qPrintable(QString("%1 vs %2").arg(after).arg(same)));
    // One history: the OSA epochs, then the free-run ones numbered on.
    const TrainingSummary& s = both->summary;
    QCOMPARE(s.epochs, osaOnly->summary.epochs + 25);
    for (std::size_t i = 0; i < s.history.size(); ++i)
      QCOMPARE(s.history[i].epoch, int(i));
    QCOMPARE(int(seen.size()), s.epochs + 1);
    QVERIFY(QString::fromStdString(s.message).startsWith("Free-run phase"));
  }

  void freeRunEpochsNeedAnMlpWithOutputLags() {
    FitOptions o;
    o.freeRunEpochs = 5;
    o.structure = {0, 1, 0, 1};
    QVERIFY(o.validate().find("ny >= 1") != std::string::npos);
    o.structure = {2, 2, 1, 1};
    o.model = ModelKind::Elman;
    QVERIFY(!o.validate().empty());
    o.model = ModelKind::Mlp;
    QVERIFY(o.validate().empty());
    o.freeRunEpochs = -1;
    QVERIFY(!o.validate().empty());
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

  // Issue 18: the hold-out is the last share of the estimation data; early stopping on it keeps
  // the weights of the best held-out epoch exactly: the kept model's held-out MSE, recomputed
  // here from the split and the model, is the least validation MSE the history recorded.
  void earlyStoppingKeepsTheBestHeldOutEpoch() {
    const TimeSeries data = noisyTeacherData(5);
    FitOptions o;
    o.structure = {2, 2, 1, 1};
    o.hidden = {25};
    o.epochs = 300;
    o.holdout = 0.3;
    Result<FitResult> fit = fitModel(data, nullptr, o);
    QVERIFY2(fit.ok(), fit.ok() ? "" : fit.message().c_str());
    const TrainingSummary& s = fit->summary;
    double least = std::numeric_limits<double>::infinity();
    int leastAt = -1;
    for (const EpochRecord& e : s.history) {
      QVERIFY(e.validationMse >= 0);  // every epoch is checked
      if (e.validationMse < least) {
        least = e.validationMse;
        leastAt = e.epoch;
      }
    }
    QCOMPARE(s.bestEpoch, leastAt);
    const Result<HoldoutSplit> parts = splitHoldout(data, 0.3, 2);
    QVERIFY(parts.ok());
    QCOMPARE(parts->held.size(), Eigen::Index(150));
    QCOMPARE(parts->train.size(), Eigen::Index(350));
    QCOMPARE(parts->held.y()(0), data.y()(350));
    // The history's validation MSE is in the network's normalised units: y scaled by 2 / span.
    const Normalisation& n = fit->model->normalisation();
    const double scale = n.outputs.front().gain();
    const double held =
        predictionMse(parts->held.y(), fit->model->predictOsa(parts->held), 2) * scale * scale;
    QVERIFY2(std::abs(held - least) <= 1e-12 * least,
             qPrintable(QString("held-out MSE %1, least recorded %2").arg(held).arg(least)));
    QCOMPARE(fit->holdoutOsaMse,
             predictionMse(parts->held.y(), fit->model->predictOsa(parts->held), 2));
  }

  // With freeRunChecks (the CLI's and the dock's default) the checks are on the held-out free
  // run: the kept epoch is the least recorded validation MSE, and that is the kept model's
  // free-run MSE on the hold-out, recomputed here.
  void freeRunChecksKeepTheBestHeldOutFreeRun() {
    const TimeSeries data = noisyTeacherData(6);
    Result<FitResult> fit = freeRunCheckedFit(data, false);
    QVERIFY2(fit.ok(), fit.ok() ? "" : fit.message().c_str());
    const double least = leastRecordedCheck(fit->summary);
    const HoldoutSplit parts = splitHoldout(data, 0.3, 2).value();
    const double held = normalisedFreeRunMse(*fit->model, parts.held);
    QVERIFY2(
        std::abs(held - least) <= 1e-10 * least,
        qPrintable(QString("held-out free-run MSE %1, least recorded %2").arg(held).arg(least)));
  }

  // checkEstimation: the checks run on the free run of the training and held-out parts together
  // (each from its own initial conditions), and the kept weights are the best such epoch's: the
  // pooled MSE of the two free runs equals the least recorded check, and the hold-out's alone
  // does not.
  void checksOnEstimationKeepTheBestFreeRunOfBothParts() {
    const TimeSeries data = noisyTeacherData(6);
    Result<FitResult> fit = freeRunCheckedFit(data, true);
    QVERIFY2(fit.ok(), fit.ok() ? "" : fit.message().c_str());
    const double least = leastRecordedCheck(fit->summary);
    const HoldoutSplit parts = splitHoldout(data, 0.3, 2).value();
    const double train = normalisedFreeRunMse(*fit->model, parts.train);
    const double held = normalisedFreeRunMse(*fit->model, parts.held);
    const double nTrain = double(parts.train.size() - 2), nHeld = double(parts.held.size() - 2);
    const double pooled = (train * nTrain + held * nHeld) / (nTrain + nHeld);
    QVERIFY2(
        std::abs(pooled - least) <= 1e-10 * least,
        qPrintable(QString("pooled free-run MSE %1, least recorded %2").arg(pooled).arg(least)));
    QVERIFY2(
        std::abs(held - least) > 1e-6 * least,
        qPrintable(QString("held-out free-run MSE %1, least recorded %2").arg(held).arg(least)));
  }

  // The restarts are chosen on the held-out free run: the kept start has the least score, and
  // the score is the kept model's held-out free-run MSE.
  void restartsAreChosenOnTheHeldOutFreeRun() {
    const TimeSeries data = teacherData(MlpOptions{}, {2, 2, 1, 1}, 400);
    FitOptions o;
    o.structure = {1, 1, 1, 1};  // cannot fit exactly: the starts differ
    o.hidden = {4};
    o.epochs = 30;
    o.restarts = 4;
    o.holdout = 0.25;
    Result<FitResult> fit = fitModel(data, nullptr, o);
    QVERIFY2(fit.ok(), fit.ok() ? "" : fit.message().c_str());
    QCOMPARE(int(fit->startScores.size()), 4);
    const auto least = std::min_element(fit->startScores.begin(), fit->startScores.end());
    QCOMPARE(int(least - fit->startScores.begin()), fit->keptStart);
    const HoldoutSplit parts = splitHoldout(data, 0.25, 1).value();
    QCOMPARE(*least, predictionMse(parts.held.y(), fit->model->simulate(parts.held), 1));
    QCOMPARE(fit->holdoutMpoMse, *least);
    // A hold-out and a validation set together are refused; so is a share out of [0, 1).
    QVERIFY(!fitModel(data, &data, o).ok());
    o.holdout = 1.0;
    QVERIFY(!fitModel(data, nullptr, o).ok());
    o.holdout = 0.001;  // too few held-out samples for the lags
    Result<FitResult> tiny = fitModel(data, nullptr, o);
    QVERIFY(!tiny.ok());
    QVERIFY2(tiny.message().find("holdout") != std::string::npos, tiny.message().c_str());
  }

  // Issue 18, the linear bypass: without hidden neurons the network is the ARX model (its
  // least-squares start is the optimum, so training leaves it there), to 1e-9; with hidden
  // neurons every start begins as that ARX model (the first epoch's training error is ARX's).
  void theLinearBypassStartsAsArx() {
    TimeSeries data = teacherData(MlpOptions{}, {2, 2, 1, 1}, 400);
    FitOptions arxOptions;
    arxOptions.model = ModelKind::Arx;
    arxOptions.structure = {2, 2, 1, 1};
    const Result<FitResult> arx = fitModel(data, nullptr, arxOptions);
    QVERIFY(arx.ok());
    const Eigen::VectorXd arxFree = arx->model->simulate(data);
    const Eigen::VectorXd arxOsa = arx->model->predictOsa(data);

    FitOptions o;
    o.structure = {2, 2, 1, 1};
    o.hidden = {};
    o.linear = true;
    o.epochs = 50;
    const Result<FitResult> lin = fitModel(data, nullptr, o);
    QVERIFY2(lin.ok(), lin.ok() ? "" : lin.message().c_str());
    QCOMPARE(lin->model->parameterCount(), Eigen::Index(5));  // 4 regressors and the constant
    const double scale = data.y().cwiseAbs().maxCoeff();
    QVERIFY((lin->model->predictOsa(data) - arxOsa).cwiseAbs().maxCoeff() <= 1e-9 * scale);
    QVERIFY((lin->model->simulate(data) - arxFree).cwiseAbs().maxCoeff() <= 1e-9 * scale);

    o.hidden = {6};
    o.epochs = 20;
    o.restarts = 2;
    const Result<FitResult> bypass = fitModel(data, nullptr, o);
    QVERIFY2(bypass.ok(), bypass.ok() ? "" : bypass.message().c_str());
    QCOMPARE(bypass->model->parameterCount(), Eigen::Index(6 * 5 + 6 + 1 + 4));
    const double arxMse = bypass->summary.history.front().trainMse;  // epoch 0: the start
    const auto& c = static_cast<const ArxModel&>(*arx->model).coefficients();
    const Normalisation& n = arx->model->normalisation();
    Eigen::MatrixXd X =
        narxRegressors(o.structure, normalisedInputs(n, data), normalisedOutput(n, data));
    const Eigen::VectorXd t = narxTargets(o.structure, normalisedOutput(n, data));
    const double expected =
        (X * c.head(4) + Eigen::VectorXd::Constant(X.rows(), c(4)) - t).squaredNorm() /
        double(t.size());
    QVERIFY2(std::abs(arxMse - expected) <= 1e-12 * expected,
             qPrintable(QString("start MSE %1, ARX's %2").arg(arxMse).arg(expected)));
    QVERIFY(bypass->summary.history.back().trainMse <= arxMse);
    // Only the MLP has a bypass.
    o.model = ModelKind::Elman;
    QVERIFY(!fitModel(data, nullptr, o).ok());
  }

  // Issue 18's ensembles: the model of `--restarts 3 --ensemble` is the mean of the three
  // starts, each trained as it is alone (restarts 1 from its own seed): one step ahead the mean
  // of their predictions, and in free run the mean fed back into every start's output lags,
  // computed here sample by sample from the starts' one-step predictions on that free run.
  void anEnsembleIsTheMeanOfItsStarts() {
    const TimeSeries data = teacherData(MlpOptions{}, {2, 2, 1, 1}, 300);
    FitOptions o;
    o.structure = {2, 2, 1, 1};
    o.hidden = {4};
    o.epochs = 15;
    o.holdout = 0.25;
    o.restarts = 3;
    o.ensemble = true;
    o.seed = 5;
    const Result<FitResult> fit = fitModel(data, nullptr, o);
    QVERIFY2(fit.ok(), fit.ok() ? "" : fit.message().c_str());
    QCOMPARE(fit->members, (std::vector<int>{0, 1, 2}));
    QCOMPARE(fit->model->parameterCount(), Eigen::Index(3 * (4 * 4 + 4) + 3 * 4 + 1));

    std::vector<std::unique_ptr<Model>> starts;
    for (int i = 0; i < 3; ++i) {
      FitOptions one = o;
      one.restarts = 1;
      one.ensemble = false;
      one.seed = o.seed + std::uint64_t(i);
      Result<FitResult> alone = fitModel(data, nullptr, one);
      QVERIFY(alone.ok());
      starts.push_back(std::move(alone->model));
    }
    const Eigen::Index lag = 2, n = data.size();
    Eigen::VectorXd osa = Eigen::VectorXd::Zero(n);
    for (const auto& m : starts)
      osa += m->predictOsa(data) / 3.0;
    const double scale = data.y().cwiseAbs().maxCoeff();
    const Eigen::VectorXd ensembleOsa = fit->model->predictOsa(data);
    QVERIFY((ensembleOsa.tail(n - lag) - osa.tail(n - lag)).cwiseAbs().maxCoeff() <= 1e-12 * scale);

    Eigen::VectorXd free = data.y();
    for (Eigen::Index k = lag; k < n; ++k) {
      const TimeSeries fed = data.withChannels(data.inputs(), {{"y", "", free}}).value();
      double mean = 0.0;
      for (const auto& m : starts)
        mean += m->predictOsa(fed)(k) / 3.0;
      free(k) = mean;
    }
    const Eigen::VectorXd ensembleFree = fit->model->simulate(data);
    QVERIFY2(
        (ensembleFree - free).cwiseAbs().maxCoeff() <= 1e-10 * scale,
        qPrintable(
            QString("largest difference %1").arg((ensembleFree - free).cwiseAbs().maxCoeff())));
    // The held-out figures are the mean's.
    const HoldoutSplit parts = splitHoldout(data, 0.25, 2).value();
    QCOMPARE(fit->holdoutMpoMse,
             predictionMse(parts.held.y(), fit->model->simulate(parts.held), 2));

    // One restart is one network; only MLPs with a linear output are combined.
    o.restarts = 1;
    const Result<FitResult> single = fitModel(data, nullptr, o);
    QVERIFY(single.ok() && single->members.empty());
    o.restarts = 3;
    o.saturatedOutput = true;
    QVERIFY(!fitModel(data, nullptr, o).ok());
    o.saturatedOutput = false;
    o.model = ModelKind::Elman;
    QVERIFY(!fitModel(data, nullptr, o).ok());
  }

  // The ensemble's screens, on bypass networks whose linear part is set by hand (a_1, the
  // bypass's weight on y(k-1)): a start without a finite score is left out; the mean of a_1 =
  // 0.5, 0.6 and 3.0 has a_1 = 1.37, unstable, so the start of the largest pole (3.0) goes and
  // the mean of the first two (0.55) is kept; two unstable starts leave one, and no ensemble;
  // a start scored over 10x the best, on the hold-out or its training data, is left out.
  void anEnsembleLeavesOutWhatWouldMakeItUnstable() {
    Normalisation identity;
    identity.inputs = {MinMaxScaling{-1, 1, -1, 1}};
    identity.outputs = {MinMaxScaling{-1, 1, -1, 1}};
    MlpOptions shape;
    shape.hidden = {2};
    shape.bypass = true;
    const auto network = [&](double a1, std::uint64_t seed) {
      NarxMlp m = NarxMlp::create({1, 1, 1, 1}, shape, identity, seed).value();
      Eigen::VectorXd w = m.parameters();
      w(m.mlp().bypassOffset()) = a1;       // y(k-1)
      w(m.mlp().bypassOffset() + 1) = 0.2;  // u(k-1)
      m.setParameters(w);
      return m;
    };
    const NarxMlp a = network(0.5, 1), b = network(0.6, 2), c = network(3.0, 3),
                  d = network(0.4, 4);
    const auto lags = [](const Model& m) { return m.linearOutputLags()(0); };
    std::vector<int> members;
    const std::unique_ptr<Model> mean =
        ensembleOf({&a, &b, &c, &d}, {1.0, 2.0, 3.0, std::nan("")}, members);
    QVERIFY(mean);
    QCOMPARE(members, (std::vector<int>{0, 1}));
    QVERIFY(std::abs(lags(*mean) - 0.55) <= 1e-15);
    QVERIFY(std::abs(lags(*ensembleOf({&a, &b, &d}, {1.0, 1.0, 1.0}, members)) - 0.5) <= 1e-15);
    QCOMPARE(members, (std::vector<int>{0, 1, 2}));
    // A start scored over kEnsembleScoreScreen (10) times the best is left out; at 10x it stays.
    QVERIFY(ensembleOf({&a, &b, &d}, {2.0, 1.0, 10.0 + 1e-9}, members));
    QCOMPARE(members, (std::vector<int>{0, 1}));
    QVERIFY(ensembleOf({&a, &b, &d}, {2.0, 1.0, 10.0}, members));
    QCOMPARE(members, (std::vector<int>{0, 1, 2}));
    // So is one whose free run of its own training data is over 10x the best start's.
    QVERIFY(ensembleOf({&a, &b, &d}, {1.0, 1.0, 1.0}, members, {3.0, 10.0 * 3.0 + 1e-9, 3.5}));
    QCOMPARE(members, (std::vector<int>{0, 2}));
    QVERIFY(ensembleOf({&a, &b, &d}, {1.0, 1.0, 1.0}, members, {3.0, 30.0, 3.5}));
    QCOMPARE(members, (std::vector<int>{0, 1, 2}));
    const NarxMlp e = network(2.5, 5);
    QVERIFY(!ensembleOf({&a, &c, &e}, {1.0, 1.0, 1.0}, members));
    QVERIFY(members.empty());
    // Keeping one start: the least score among the stable ones (c, a_1 = 3.0, scored best, is
    // passed over), the least of all only when every one is unstable.
    QCOMPARE(bestStart({&c, &b, &a}, {0.5, 2.0, 1.0}), std::size_t(2));
    QCOMPARE(bestStart({&a, &b}, {2.0, 1.0}), std::size_t(1));
    QCOMPARE(bestStart({&c, &e}, {1.0, 0.5}), std::size_t(1));
  }

  // Issue 22, item 3: a model of two outputs. ARX members recover two first-order plants
  // exactly (noise-free data): y1(k) = 0.8 y1(k-1) + 0.5 u1(k-1), and y2(k) = 0.6 y2(k-1) -
  // 0.3 u2(k-1) + c y1(k-1), decoupled (c = 0: every cross coefficient 0) and coupled (c = 0.4).
  // The joint free run equals the plants' own recursion, which feeds y1's prediction into y2.
  void aModelOfTwoOutputsRecoversTwoPlants() {
    for (const double c : {0.0, 0.4}) {
      const Eigen::Index n = 400;
      Random random(3);
      Eigen::VectorXd u1(n), u2(n), y1 = Eigen::VectorXd::Zero(n), y2 = Eigen::VectorXd::Zero(n);
      for (Eigen::Index k = 0; k < n; ++k) {
        u1(k) = k % 9 == 0 || k == 0 ? random.uniform(-1, 1) : u1(k - 1);
        u2(k) = k % 5 == 0 || k == 0 ? random.uniform(-1, 1) : u2(k - 1);
      }
      const auto plants = [&](Eigen::VectorXd& a, Eigen::VectorXd& b, Eigen::Index from) {
        for (Eigen::Index k = from; k < n; ++k) {
          a(k) = 0.8 * a(k - 1) + 0.5 * u1(k - 1);
          b(k) = 0.6 * b(k - 1) - 0.3 * u2(k - 1) + c * a(k - 1);
        }
      };
      y1(0) = 0.3;
      y2(0) = -0.2;
      plants(y1, y2, 1);
      const TimeSeries data = TimeSeries::create(0.1, {{"u1", "V", u1}, {"u2", "V", u2}},
                                                 {{"y1", "m", y1}, {"y2", "m", y2}})
                                  .value();
      FitOptions o;
      o.model = ModelKind::Arx;
      o.structure = {1, 1, 1, 1};
      const Result<MimoFitResult> fit = fitMimo(RecordSet(data), nullptr, o);
      QVERIFY2(fit.ok(), fit.ok() ? "" : fit.message().c_str());
      QCOMPARE(fit->model->outputCount(), 2);
      // Member 1 reads y1(k-1), u1, u2, y2; member 2 y2(k-1), u1, u2, y1; then the constant. The
      // coefficients are on the normalised scale: an output's own lag and a zero are the same
      // on any scale.
      const auto& first = static_cast<const ArxModel&>(fit->model->member(0)).coefficients();
      const auto& second = static_cast<const ArxModel&>(fit->model->member(1)).coefficients();
      QVERIFY2(std::abs(first(0) - 0.8) <= 1e-9 && std::abs(first(2)) <= 1e-9 &&
                   std::abs(first(3)) <= 1e-9,
               qPrintable(QString("c = %1: a %2, u2 %3, y2 %4")
                              .arg(c)
                              .arg(first(0))
                              .arg(first(2))
                              .arg(first(3))));
      QVERIFY(std::abs(second(0) - 0.6) <= 1e-9 && std::abs(second(1)) <= 1e-9);
      QCOMPARE(std::abs(second(3)) <= 1e-9, c == 0.0);
      // The joint free run from the measured initial condition: the plants' own recursion.
      const Eigen::MatrixXd run = fit->model->simulate(data);
      Eigen::VectorXd a = y1, b = y2;
      plants(a, b, 1);
      QVERIFY((run.col(0) - a).cwiseAbs().maxCoeff() <= 1e-9);
      QVERIFY((run.col(1) - b).cwiseAbs().maxCoeff() <= 1e-9);
      // One step ahead each output reads the measured ones: the plants' equations on them.
      const Eigen::MatrixXd osa = fit->model->predictOsa(data);
      for (Eigen::Index k = 1; k < n; ++k) {
        QVERIFY(std::abs(osa(k, 0) - (0.8 * y1(k - 1) + 0.5 * u1(k - 1))) <= 1e-9);
        QVERIFY(std::abs(osa(k, 1) - (0.6 * y2(k - 1) - 0.3 * u2(k - 1) + c * y1(k - 1))) <= 1e-9);
      }
    }
  }

  // k steps ahead with several outputs: k = 1 is the one-step-ahead prediction, the free-run
  // horizon the joint free run, and k = 3 at sample t the joint free run of the record cut to
  // start maxLag - 1 + 3 samples before t (its measured initial conditions there), its last value.
  void aModelOfTwoOutputsPredictsKStepsAhead() {
    const TimeSeries base = teacherData(MlpOptions{}, {2, 2, 1, 1}, 200);
    const TimeSeries data =
        base.withOutput({"y2", "", (base.y().array() * 0.7).sin().matrix() + base.u()}).value();
    FitOptions o;
    o.structure = {2, 2, 1, 1};
    o.hidden = {3};
    o.epochs = 5;
    const Result<MimoFitResult> fit = fitMimo(RecordSet(data), nullptr, o);
    QVERIFY(fit.ok());
    const MimoModel& m = *fit->model;
    const Result<std::vector<Eigen::MatrixXd>> ahead =
        predictAhead(m, RecordSet(data), {1, 3, kFreeRunHorizon});
    QVERIFY2(ahead.ok(), ahead.ok() ? "" : ahead.message().c_str());
    const Eigen::MatrixXd osa = m.predictOsa(data), free = m.simulate(data);
    const Eigen::Index lag = m.maxLag(), n = data.size();
    for (int i = 0; i < 2; ++i) {
      const Eigen::MatrixXd& a = (*ahead)[std::size_t(i)];
      QVERIFY((a.col(0) - osa.col(i)).cwiseAbs().maxCoeff() <= 1e-12);
      QCOMPARE(a.col(2), free.col(i));
      for (Eigen::Index t = lag + 3; t < n; t += 17) {
        const TimeSeries cut = data.slice(t - 3 - lag + 1, lag + 3);
        QVERIFY(std::abs(a(t, 1) - m.simulate(cut)(lag + 2, i)) <= 1e-12);
      }
    }
  }

  // The refusals of a model of several outputs: one output, nk = 0.
  void aModelOfSeveralOutputsRefusesWhatItCannotBe() {
    const TimeSeries one = teacherData(MlpOptions{}, {1, 1, 1, 1}, 100);
    FitOptions o;
    o.model = ModelKind::Arx;
    o.structure = {1, 1, 1, 1};
    QVERIFY(!fitMimo(RecordSet(one), nullptr, o).ok());
    const TimeSeries two =
        one.withOutput({"y2", "", one.y().array().sin().matrix() + one.u()}).value();
    QVERIFY(fitMimo(RecordSet(two), nullptr, o).ok());
    o.structure.nk = 0;
    const Result<MimoFitResult> instant = fitMimo(RecordSet(two), nullptr, o);
    QVERIFY(!instant.ok());
    QVERIFY2(instant.message().find("nk >= 1") != std::string::npos, instant.message().c_str());
  }

  // The linear part a trained bypass network follows far outside its training data, where its
  // tanh neurons saturate (at +-1 by the signs of the lags): started at 1e6 and at 1e9 times the
  // output span with a constant input, its free run y satisfies y(k) - a_1 y(k-1) - a_2 y(k-2)
  // = r(k) with the a of linearOutputLags(), in engineering units, and r bounded by the same
  // figure at both scales (the saturated neurons' output weights): a wrong a would leave an r
  // growing with the scale. Without a bypass a tanh network has no such part.
  void theLinearPartIsWhatTheFreeRunFollowsFarAway() {
    const TimeSeries data = teacherData(MlpOptions{}, {2, 2, 1, 1}, 400);
    FitOptions o;
    o.structure = {2, 2, 1, 1};
    o.hidden = {6};
    o.linear = true;
    o.epochs = 20;
    const Result<FitResult> fit = fitModel(data, nullptr, o);
    QVERIFY2(fit.ok(), fit.ok() ? "" : fit.message().c_str());
    const Eigen::VectorXd a = fit->model->linearOutputLags();
    QCOMPARE(a.size(), Eigen::Index(2));
    const double span = data.y().maxCoeff() - data.y().minCoeff();
    const auto largestRest = [&](double scale) {
      Eigen::VectorXd y = Eigen::VectorXd::Zero(12);
      y(0) = scale * span;
      y(1) = -2 * scale * span;
      const TimeSeries far =
          TimeSeries::create(0.1, {{"u", "", Eigen::VectorXd::Constant(12, 0.3)}}, {{"y", "", y}})
              .value();
      const Eigen::VectorXd run = fit->model->simulate(far);
      double largest = 0;
      for (Eigen::Index k = 2; k < run.size(); ++k)
        largest = std::max(largest, std::abs(run(k) - a(0) * run(k - 1) - a(1) * run(k - 2)));
      return largest;
    };
    const double at6 = largestRest(1e6), at9 = largestRest(1e9);
    QVERIFY2(at6 < 1e3 * span && at9 < 1e3 * span,
             qPrintable(QString("|r| up to %1 and %2 (span %3)").arg(at6).arg(at9).arg(span)));
    // Its poles are the roots of z^2 - a_1 z - a_2.
    const std::vector<std::complex<double>> p = outputPolynomialPoles(a);
    QCOMPARE(int(p.size()), 2);
    for (const std::complex<double>& z : p)
      QVERIFY(std::abs(z * z - a(0) * z - a(1)) <= 1e-12 * (1 + std::norm(z)));

    o.linear = false;
    const Result<FitResult> plain = fitModel(data, nullptr, o);
    QVERIFY(plain.ok());
    QCOMPARE(plain->model->linearOutputLags().size(), Eigen::Index(0));
  }

  // Issue 18: the ANFIS ridge chosen from the data is the candidate whose first least-squares
  // consequents (on the grid start) free-run best on the hold-out; and an ANFIS with more
  // parameters than half the training samples is refused unless forced.
  void anfisChoosesItsRidgeOnTheHoldOut() {
    TimeSeries data = teacherData(MlpOptions{}, {2, 2, 1, 1}, 400);
    FitOptions o;
    o.model = ModelKind::Anfis;
    o.algorithm = Algorithm::Hybrid;
    o.structure = {2, 2, 1, 1};
    o.mfs = 3;  // 81 rules, 441 parameters on 4 regressors: far too many for 280 samples
    o.epochs = 1;
    o.holdout = 0.3;
    o.autoRidge = true;
    Result<FitResult> refused = fitModel(data, nullptr, o);
    QVERIFY(!refused.ok());
    QVERIFY2(refused.message().find("--init subclust") != std::string::npos,
             refused.message().c_str());
    o.mfs = 2;  // 16 rules, 104 parameters
    Result<FitResult> fit = fitModel(data, nullptr, o);
    QVERIFY2(fit.ok(), fit.ok() ? "" : fit.message().c_str());
    const HoldoutSplit parts = splitHoldout(data, 0.3, 2).value();
    const NarxStructure& st = o.structure;
    const Eigen::MatrixXd X = narxRegressors(st, parts.train.inputMatrix(), parts.train.y());
    const Eigen::VectorXd t = narxTargets(st, parts.train.y());
    double bestMse = std::numeric_limits<double>::infinity(), bestRidge = -1;
    for (double ridge : {1e-9, 1e-7, 1e-5, 1e-3, 1e-1}) {
      Anfis start =
          Anfis::grid({2, 2, 2, 2}, MembershipKind::GBell, X.colwise().minCoeff().transpose(),
                      X.colwise().maxCoeff().transpose())
              .value();
      QVERIFY(refitConsequents(start, X, t, ridge).ok());
      const NarxAnfis m = NarxAnfis::create(st, std::move(start)).value();
      const double mse = predictionMse(parts.held.y(), m.simulate(parts.held), 2);
      if (mse < bestMse) {
        bestMse = mse;
        bestRidge = ridge;
      }
    }
    qInfo("ridge chosen %g (free-run MSE %g on the hold-out)", bestRidge, bestMse);
    QCOMPARE(fit->ridge, bestRidge);
    o.autoRidge = false;
    o.ridge = 1e-4;
    QCOMPARE(fitModel(data, nullptr, o)->ridge, 1e-4);
    o.mfs = 3;
    o.force = true;
    QVERIFY(fitModel(data, nullptr, o).ok());
  }

  // Issue 17: degenerate data is refused by every trainer with the same sentence: a constant
  // input or output (nothing to identify) and values beyond what doubles can normalise.
  void degenerateDataIsRefusedByEveryModel_data() {
    QTest::addColumn<int>("kind");
    QTest::newRow("mlp") << int(ModelKind::Mlp);
    QTest::newRow("elman") << int(ModelKind::Elman);
    QTest::newRow("arx") << int(ModelKind::Arx);
    QTest::newRow("anfis") << int(ModelKind::Anfis);
  }
  void degenerateDataIsRefusedByEveryModel() {
    QFETCH(int, kind);
    const TimeSeries good = teacherData(MlpOptions{}, {1, 1, 1, 1}, 200);
    FitOptions o;
    o.model = ModelKind(kind);
    o.algorithm = o.model == ModelKind::Anfis ? Algorithm::Hybrid : Algorithm::Lm;
    o.structure = {1, 1, 1, 1};
    o.epochs = 2;
    o.force = true;
    QVERIFY(fitModel(good, nullptr, o).ok());
    const auto with = [&](Eigen::VectorXd u, Eigen::VectorXd y) {
      return TimeSeries::create(0.1, {{"u", "", u}}, {{"y", "", y}}).value();
    };
    const Eigen::VectorXd constant = Eigen::VectorXd::Constant(200, -650.0);
    Result<FitResult> flat = fitModel(with(constant, good.y()), nullptr, o);
    QVERIFY(!flat.ok());
    QCOMPARE(flat.message(), std::string("the input 'u' is constant (-650.000000) over the "
                                         "estimation data: there is nothing to identify from it"));
    Result<FitResult> flatY = fitModel(with(good.u(), Eigen::VectorXd::Zero(200)), nullptr, o);
    QVERIFY(!flatY.ok());
    QVERIFY(flatY.message().rfind("the output 'y' is constant", 0) == 0);
    Result<FitResult> huge = fitModel(with(good.u() * 1e300, good.y()), nullptr, o);
    QVERIFY(!huge.ok());
    QVERIFY2(huge.message().find("beyond what the normalisation can scale") != std::string::npos,
             huge.message().c_str());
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
