// Model files (io/model_json.h): a saved and reloaded model predicts bit for bit the same.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <limits>

#include "common/random.h"
#include "io/mimo_json.h"
#include "io/model_json.h"
#include "model/arx.h"
#include "model/elman.h"
#include "model/narx_mlp.h"
#include "train/fit.h"

using namespace airmotor;

namespace {

TimeSeries record(Eigen::Index n, std::uint64_t seed) {
  Random random(seed);
  Eigen::VectorXd u(n), y(n);
  double state = 0;
  for (Eigen::Index k = 0; k < n; ++k) {
    u[k] = random.uniform(-850, -650);
    state = 0.9 * state + 0.1 * std::tanh((-u[k] - 700) / 80.0) * 380;
    y[k] = state;
  }
  return TimeSeries::create(0.055, {{"u", "counts", u}}, {{"y", "rev/min", y}}).value();
}

std::unique_ptr<Model> makeModel(const QString& type, const TimeSeries& data) {
  const NarxStructure st{2, 2, 1, 1};
  const Normalisation scaling = Normalisation::fit(data);
  if (type == "narx-mlp") {
    MlpOptions o;
    o.hidden = {7, 3};
    o.output = OutputActivation::SatLin;
    return std::make_unique<NarxMlp>(NarxMlp::create(st, o, scaling, 5).value());
  }
  if (type == "narx-mlp bypass") {  // trained, so that the bypass weights are not zero
    FitOptions o;
    o.structure = st;
    o.hidden = {3};
    o.linear = true;
    o.epochs = 5;
    return std::move(fitModel(data, nullptr, o).value().model);
  }
  if (type == "elman")
    return std::make_unique<ElmanModel>(ElmanModel::create(st, 4, scaling, 5).value());
  if (type == "anfis") {
    // Hybrid-trained for a few epochs, mixed MF kinds, narrow ranges so that the other record
    // is clipped in places.
    FitOptions o;
    o.model = ModelKind::Anfis;
    o.force = true;  // a short record on purpose: past the ANFIS size rule (issue 18)
    o.algorithm = Algorithm::Hybrid;
    o.epochs = 5;
    o.mf = MembershipKind::Gauss;
    return std::move(fitModel(data.slice(0, 150), nullptr, o).value().model);
  }
  return std::make_unique<ArxModel>(ArxModel::fit(st, data).value());
}

}  // namespace

class TestModelJson : public QObject {
  Q_OBJECT

 private slots:
  // Issue 22, item 3: a model of two outputs (an MLP and an ARX member, each reading one input
  // and the other output) goes through its file exactly: the same predictions to the bit, both
  // ways; a one-output reader refuses it by its type, and a broken member is named.
  void aModelOfSeveralOutputsRoundTrips() {
    Random random(2);
    Eigen::VectorXd u(80), y1(80), y2(80);
    for (Eigen::Index k = 0; k < 80; ++k) {
      u(k) = random.uniform(-1, 1);
      y1(k) = random.uniform(0, 2);
      y2(k) = random.uniform(-3, 3);
    }
    const TimeSeries data =
        TimeSeries::create(0.1, {{"u", "V", u}}, {{"y1", "m", y1}, {"y2", "bar", y2}}).value();
    const NarxStructure s{2, 2, 1, 2};
    std::vector<std::unique_ptr<Model>> members;
    MlpOptions shape;
    shape.hidden = {3};
    const TimeSeries first =
        data.withChannels({data.inputs()[0], data.outputs()[1]}, {data.outputs()[0]}).value();
    members.push_back(
        std::make_unique<NarxMlp>(NarxMlp::create(s, shape, Normalisation::fit(first), 9).value()));
    const TimeSeries second =
        data.withChannels({data.inputs()[0], data.outputs()[0]}, {data.outputs()[1]}).value();
    members.push_back(std::make_unique<ArxModel>(ArxModel::fit(s, RecordSet(second)).value()));
    const MimoModel model = MimoModel::create(std::move(members), 1).value();
    const QByteArray json = mimoModelToJson(model, {});
    QVERIFY(isMimoModelJson(json));
    const Result<MimoModel> back = mimoModelFromJson(json, "m.json");
    QVERIFY2(back.ok(), back.ok() ? "" : back.message().c_str());
    QCOMPARE(back->simulate(data), model.simulate(data));
    QCOMPARE(back->predictOsa(data), model.predictOsa(data));
    QVERIFY(mimoTrainingFromJson(json).size() == 2);  // no training given: defaults
    // Each member's training summary comes back (what a project keeps of it).
    TrainingSummary a, b;
    a.reason = StopReason::ValidationChecks;
    a.message = "6 checks";
    a.epochs = 41;
    a.bestEpoch = 35;
    a.seconds = 0.25;
    b.reason = StopReason::Solved;
    const std::vector<TrainingSummary> training =
        mimoTrainingFromJson(mimoModelToJson(model, {a, b}));
    QCOMPARE(training.size(), std::size_t(2));
    QCOMPARE(training[0].reason, a.reason);
    QCOMPARE(training[0].message, a.message);
    QCOMPARE(training[0].epochs, a.epochs);
    QCOMPARE(training[0].bestEpoch, a.bestEpoch);
    QCOMPARE(training[0].seconds, a.seconds);
    QCOMPARE(training[1].reason, StopReason::Solved);
    QVERIFY(mimoTrainingFromJson(modelToJson(model.member(0))).empty());

    const Result<std::unique_ptr<Model>> one = modelFromJson(json, "m.json");
    QVERIFY(!one.ok());
    QVERIFY2(one.message().find("m.json: 'type'") == 0, one.message().c_str());
    QJsonObject root = QJsonDocument::fromJson(json).object();
    QJsonArray list = root["members"].toArray();
    QJsonObject broken = list[1].toObject();
    broken["parameters"] = QJsonArray{1.0};
    list[1] = broken;
    root["members"] = list;
    const Result<MimoModel> bad = mimoModelFromJson(QJsonDocument(root).toJson(), "m.json");
    QVERIFY(!bad.ok());
    QVERIFY2(bad.message().find("members[1]") != std::string::npos, bad.message().c_str());
    root["members"] = QJsonArray{list[0]};
    const Result<MimoModel> lonely = mimoModelFromJson(QJsonDocument(root).toJson(), "m.json");
    QVERIFY(!lonely.ok());
    QVERIFY2(lonely.message().find("'members'") != std::string::npos, lonely.message().c_str());
  }

  void roundTripPredictsIdentically_data() {
    QTest::addColumn<QString>("type");
    QTest::newRow("narx-mlp") << "narx-mlp";
    QTest::newRow("narx-mlp with a linear bypass") << "narx-mlp bypass";
    QTest::newRow("elman") << "elman";
    QTest::newRow("arx") << "arx";
    QTest::newRow("anfis") << "anfis";
  }
  void roundTripPredictsIdentically() {
    QFETCH(QString, type);
    const TimeSeries data = record(300, 1);
    std::unique_ptr<Model> model = makeModel(type, data);
    QTemporaryDir dir;
    const QString path = dir.filePath("m.json");
    TrainingSummary summary;
    summary.epochs = 12;
    QVERIFY(writeModelJson(path, *model, summary).ok());
    Result<std::unique_ptr<Model>> back = readModelJson(path);
    QVERIFY2(back.ok(), back.ok() ? "" : back.message().c_str());
    QCOMPARE(QString::fromStdString((*back)->type()), type.split(' ').front());
    QVERIFY((*back)->parameters() == model->parameters());  // bit for bit
    const TimeSeries other = record(200, 2);
    QVERIFY((*back)->predictOsa(other) == model->predictOsa(other));
    QVERIFY((*back)->simulate(other) == model->simulate(other));
  }

  // Issue 19: the training record's coverage travels with the model in its data block.
  void theDataBlockKeepsTheCoverage() {
    const TimeSeries data = record(300, 1);
    std::unique_ptr<Model> model = makeModel("arx", data);
    const ModelData meta = modelDataOf(data);
    QCOMPARE(int(meta.coverage.inputs.size()), 1);
    QCOMPARE(meta.coverage.inputs[0].min, data.u().minCoeff());
    QTemporaryDir dir;
    const QString path = dir.filePath("m.json");
    QVERIFY(writeModelJson(path, *model, TrainingSummary{}, &meta).ok());
    Result<ModelData> back = readModelData(path);
    QVERIFY2(back.ok(), back.ok() ? "" : back.message().c_str());
    QCOMPARE(back->coverage.inputs[0].counts, meta.coverage.inputs[0].counts);
    QCOMPARE(back->coverage.output.counts, meta.coverage.output.counts);
    QCOMPARE(back->coverage.output.max, meta.coverage.output.max);
    // A damaged block is refused, naming the field.
    Result<ModelData> bad = modelDataFromJson(
        R"({"data": {"coverage": {"inputs": [{"min": 0, "max": 1, "counts": [-1]}],
            "output": {"min": 0, "max": 1, "counts": [3]}}}})",
        "m.json");
    QVERIFY(!bad.ok());
    QVERIFY2(bad.message().find("data.coverage.inputs[0]") != std::string::npos,
             bad.message().c_str());
  }

  // Issue 19: the actuator of the plant the record came from travels with the model, under
  // data.actuator; a record without one gives a model without one, as older files are.
  void theDataBlockKeepsTheActuator() {
    const TimeSeries data = withActuator(record(300, 1), Actuator{-2048.0, 2047.0, 0.5});
    std::unique_ptr<Model> model = makeModel("arx", data);
    const ModelData meta = modelDataOf(data.slice(0, 150));  // the estimation part keeps it
    QVERIFY(meta.actuator == (Actuator{-2048.0, 2047.0, 0.5}));
    const QByteArray json = modelToJson(*model, nullptr, &meta);
    const QJsonObject written =
        QJsonDocument::fromJson(json).object()["data"].toObject()["actuator"].toObject();
    QCOMPARE(written.keys(), QStringList({"max", "min", "rest"}));
    QCOMPARE(written["min"].toDouble(), -2048.0);
    QCOMPARE(written["max"].toDouble(), 2047.0);
    QCOMPARE(written["rest"].toDouble(), 0.5);
    Result<ModelData> back = modelDataFromJson(json, "m.json");
    QVERIFY2(back.ok(), back.ok() ? "" : back.message().c_str());
    QVERIFY(back->actuator == meta.actuator);

    const ModelData none = modelDataOf(record(300, 1));
    QVERIFY(!none.actuator);
    const QByteArray plain = modelToJson(*model, nullptr, &none);
    QVERIFY(!QJsonDocument::fromJson(plain).object()["data"].toObject().contains("actuator"));
    Result<ModelData> old = modelDataFromJson(plain, "m.json");
    QVERIFY(old.ok());
    QVERIFY(!old->actuator);
  }

  // Issue 22: the record's columns, units and split travel with the model (validate, control
  // and export default to them); a file without them (older) reads back without them.
  void theDataBlockKeepsColumnsUnitsAndSplit() {
    const TimeSeries data = record(300, 1);
    std::unique_ptr<Model> model = makeModel("arx", data);
    ModelData meta = modelDataOf(data);
    QCOMPARE(meta.inputColumns, std::vector<std::string>{"u"});
    QCOMPARE(meta.inputUnits, std::vector<std::string>{"counts"});
    QCOMPARE(meta.outputColumns, std::vector<std::string>{"y"});
    QCOMPARE(meta.outputUnits, std::vector<std::string>{"rev/min"});
    QVERIFY(std::isnan(meta.split));
    meta.split = 0.6;
    meta.holdout = 0.2;
    const QByteArray json = modelToJson(*model, nullptr, &meta);
    const QJsonObject written = QJsonDocument::fromJson(json).object().value("data").toObject();
    QCOMPARE(written.value("input_columns").toArray(), QJsonArray({"u"}));
    QCOMPARE(written.value("output_units").toArray(), QJsonArray({"rev/min"}));
    QCOMPARE(written.value("split").toDouble(), 0.6);
    QCOMPARE(written.value("holdout").toDouble(), 0.2);
    Result<ModelData> back = modelDataFromJson(json, "m.json");
    QVERIFY2(back.ok(), back.ok() ? "" : back.message().c_str());
    QCOMPARE(back->inputColumns, meta.inputColumns);
    QCOMPARE(back->inputUnits, meta.inputUnits);
    QCOMPARE(back->outputColumns, meta.outputColumns);
    QCOMPARE(back->outputUnits, meta.outputUnits);
    QCOMPARE(back->split, 0.6);
    QCOMPARE(back->holdout, 0.2);

    meta.split = std::numeric_limits<double>::quiet_NaN();  // a separate test file
    const QByteArray separate = modelToJson(*model, nullptr, &meta);
    QVERIFY(QJsonDocument::fromJson(separate).object()["data"].toObject()["split"].isNull());
    QVERIFY(std::isnan(modelDataFromJson(separate, "m.json")->split));

    Result<ModelData> old = modelDataFromJson(R"({"data": {"ts": 0.055}})", "m.json");
    QVERIFY(old.ok());
    QVERIFY(old->inputColumns.empty() && old->outputColumns.empty());

    for (const char* bad : {R"({"data": {"input_columns": "u", "input_units": []}})",
                            R"({"data": {"input_columns": ["u", 3], "input_units": ["", ""]}})",
                            R"({"data": {"input_columns": ["u"], "input_units": []}})",
                            R"({"data": {"split": 1.5}})", R"({"data": {"holdout": 1}})"}) {
      Result<ModelData> d = modelDataFromJson(bad, "m.json");
      QVERIFY2(!d.ok(), bad);
      QVERIFY2(d.message().rfind("m.json: field", 0) == 0, d.message().c_str());
    }
  }

  // Issue 22, item 2: a model trained on several records lists them under data.records (the
  // key's name is part of the format); one record writes none, so its file is what it was.
  void theDataBlockListsSeveralRecords() {
    const TimeSeries a = record(200, 1);
    const TimeSeries b = record(120, 2);
    const RecordSet records =
        RecordSet::create({Record{a, "run1.csv", 0}, Record{b.slice(20, 100), "run2.csv", 20}})
            .value();
    std::unique_ptr<Model> model = makeModel("arx", a);
    const ModelData meta = modelDataOf(records);
    QCOMPARE(meta.records.size(), std::size_t(2));
    QCOMPARE(meta.coverage.output.total(), 300LL);  // of every record's samples
    const QByteArray json = modelToJson(*model, nullptr, &meta);
    const QJsonArray written =
        QJsonDocument::fromJson(json).object()["data"].toObject()["records"].toArray();
    QCOMPARE(written.size(), 2);
    QCOMPARE(written[1].toObject(),
             QJsonObject({{"name", "run2.csv"}, {"first", 20}, {"samples", 100}}));
    Result<ModelData> back = modelDataFromJson(json, "m.json");
    QVERIFY2(back.ok(), back.ok() ? "" : back.message().c_str());
    QCOMPARE(back->records.size(), std::size_t(2));
    QCOMPARE(back->records[1].name, std::string("run2.csv"));
    QCOMPARE(back->records[1].first, 20LL);
    QCOMPARE(back->records[1].samples, 100LL);

    const ModelData piece = modelDataOf(RecordSet(a, "run1.csv"), true);  // one of several files
    QCOMPARE(piece.records.size(), std::size_t(1));
    QCOMPARE(piece.records[0].samples, 200LL);
    const ModelData one = modelDataOf(RecordSet(a, "run1.csv"));
    QVERIFY(one.records.empty());
    QVERIFY(!QJsonDocument::fromJson(modelToJson(*model, nullptr, &one))
                 .object()["data"]
                 .toObject()
                 .contains("records"));
    QCOMPARE(modelToJson(*model, nullptr, &one), [&] {
      const ModelData single = modelDataOf(a);
      return modelToJson(*model, nullptr, &single);
    }());

    for (const char* bad : {R"({"data": {"records": {"name": "a"}}})",
                            R"({"data": {"records": [{"name": "a", "first": -1, "samples": 3}]}})",
                            R"({"data": {"records": [{"name": "a", "first": 0, "samples": 0}]}})",
                            R"({"data": {"records": [{"name": "a", "first": 0.5, "samples": 3}]}})",
                            R"({"data": {"records": [{"name": 7, "first": 0, "samples": 3}]}})"}) {
      Result<ModelData> d = modelDataFromJson(bad, "m.json");
      QVERIFY2(!d.ok(), bad);
      QVERIFY2(d.message().find("'data.records") != std::string::npos, d.message().c_str());
    }
  }

  // Issue 22: what differs between a record and the model's data, one sentence each.
  void dataMismatchesAreNamed() {
    const TimeSeries data = record(300, 1);
    const ModelData meta = modelDataOf(data);
    QVERIFY(dataMismatches(meta, data, "val.csv").empty());
    QVERIFY(dataMismatches(ModelData{}, data, "val.csv").empty());  // an older file says nothing

    const TimeSeries slower =
        TimeSeries::create(0.1, {{"u", "counts", data.u()}}, {{"y", "rev/min", data.y()}}).value();
    std::vector<std::string> m = dataMismatches(meta, slower, "val.csv");
    QCOMPARE(int(m.size()), 1);
    QCOMPARE(m[0], std::string("val.csv is sampled every 0.1 s, the model's data every 0.055 s"));
    const TimeSeries within =  // 0.05 % off: a rounded ts is no mismatch
        TimeSeries::create(0.055 * 1.0005, {{"u", "counts", data.u()}},
                           {{"y", "rev/min", data.y()}})
            .value();
    QVERIFY(dataMismatches(meta, within, "val.csv").empty());

    const TimeSeries renamed =
        TimeSeries::create(0.055, {{"u_V", "V", data.u()}}, {{"y", "rpm", data.y()}}).value();
    m = dataMismatches(meta, renamed, "val.csv");
    QCOMPARE(int(m.size()), 2);
    QCOMPARE(m[0], std::string("val.csv's input columns are u_V, the model's u"));
    QCOMPARE(m[1], std::string("val.csv's column y is in rpm, the model's in rev/min"));
    const TimeSeries unitless =
        TimeSeries::create(0.055, {{"u", "", data.u()}}, {{"y", "", data.y()}}).value();
    QVERIFY(dataMismatches(meta, unitless, "val.csv").empty());  // unknown units say nothing
  }

  void aBadActuatorNamesTheField_data() {
    QTest::addColumn<QByteArray>("actuator");
    QTest::addColumn<QString>("field");
    QTest::newRow("not an object") << QByteArray("[0, 1, 0]") << "'data.actuator'";
    QTest::newRow("min missing") << QByteArray(R"({"max": 1, "rest": 0})")
                                 << "'data.actuator.min' must be a finite number";
    QTest::newRow("max a string") << QByteArray(R"({"min": 0, "max": "1", "rest": 0})")
                                  << "'data.actuator.max' must be a finite number";
    QTest::newRow("rest NaN as text") << QByteArray(R"({"min": 0, "max": 1, "rest": "nan"})")
                                      << "'data.actuator.rest' must be a finite number";
    QTest::newRow("min = max") << QByteArray(R"({"min": 1, "max": 1, "rest": 1})")
                               << "data.actuator.min 1 must lie below data.actuator.max 1";
    QTest::newRow("min > max") << QByteArray(R"({"min": 2, "max": 1, "rest": 1})")
                               << "data.actuator.min 2 must lie below";
    QTest::newRow("rest above") << QByteArray(R"({"min": -2048, "max": 2047, "rest": 3000})")
                                << "data.actuator.rest 3000 lies outside [";
    QTest::newRow("rest below") << QByteArray(R"({"min": -2048, "max": 2047, "rest": -2049})")
                                << "data.actuator.rest -2049 lies outside";
  }
  void aBadActuatorNamesTheField() {
    QFETCH(QByteArray, actuator);
    QFETCH(QString, field);
    const QByteArray json = R"({"data": {"ts": 0.055, "actuator": )" + actuator + "}}";
    Result<ModelData> d = modelDataFromJson(json, "motor.json");
    QVERIFY(!d.ok());
    QVERIFY2(d.message().rfind("motor.json: ", 0) == 0, d.message().c_str());
    QVERIFY2(QString::fromStdString(d.message()).contains(field), d.message().c_str());
  }

  void badFilesNameTheField_data() {
    QTest::addColumn<QByteArray>("json");
    QTest::addColumn<QString>("expected");
    QTest::newRow("syntax") << QByteArray("{\n\"format\": \"airmotor-model\",\n}") << "m.json:3:";
    QTest::newRow("format") << QByteArray("{\"format\": \"x\"}") << "'format'";
    QTest::newRow("type") << QByteArray(
                                 "{\"format\":\"airmotor-model\",\"version\":1,\"type\":\"svm\","
                                 "\"structure\":{\"ny\":1,\"nu\":1,\"nk\":1,\"inputs\":1},"
                                 "\"normalisation\":{\"inputs\":[],\"outputs\":[]},"
                                 "\"parameters\":[]}")
                          << "'type'";
    QTest::newRow("lags") << QByteArray(
                                 "{\"format\":\"airmotor-model\",\"version\":1,\"type\":\"arx\","
                                 "\"structure\":{\"ny\":1.5,\"nu\":1,\"nk\":1,\"inputs\":1}}")
                          << "'structure.ny'";
    // Issue 17, item 3: sizes beyond their documented ranges are refused before anything is
    // allocated for them (docs/formats.md).
    const QByteArray head = "{\"format\":\"airmotor-model\",\"version\":1,\"type\":\"";
    const QByteArray scaling =
        ",\"normalisation\":{\"inputs\":[{\"x_min\":0,\"x_max\":1,\"y_min\":-1,\"y_max\":1}],"
        "\"outputs\":[{\"x_min\":0,\"x_max\":1,\"y_min\":-1,\"y_max\":1}]},\"parameters\":[]";
    const auto lags = [&](const char* ny, const char* nu, const char* nk, const char* inputs) {
      return head + "arx\",\"structure\":{\"ny\":" + ny + ",\"nu\":" + nu + ",\"nk\":" + nk +
             ",\"inputs\":" + inputs + "}" + scaling + "}";
    };
    const QByteArray one = lags("1", "1", "1", "1");
    QTest::newRow("ny 10001") << lags("10001", "1", "1", "1")
                              << "'structure.ny' must be a whole number from 0 to 10000, is 10001";
    QTest::newRow("nu 0") << lags("1", "0", "1", "1")
                          << "'structure.nu' must be a whole number from 1";
    QTest::newRow("nk 2^31-1") << lags("1", "1", "2147483647", "1")
                               << "'structure.nk' must be a whole number from 0 to 10000";
    QTest::newRow("nk 1e300") << lags("1", "1", "1e300", "1") << "'structure.nk'";
    QTest::newRow("inputs 1001") << lags("1", "1", "1", "1001")
                                 << "'structure.inputs' must be a whole number from 1 to 1000";
    QByteArray elman = one;
    elman.replace("arx", "elman")
        .replace("\"parameters\":[]", "\"parameters\":[],\"network\":{\"hidden\":2001}");
    QTest::newRow("elman hidden 2001")
        << elman << "'network.hidden' must be a whole number from 1 to 2000, is 2001";
    elman.replace("2001", "2000");
    QTest::newRow("elman hidden 2000, no parameters")
        << elman << "'parameters' must have 4008001 values for this network, has 0";
    QByteArray mlp = one;
    mlp.replace("arx", "narx-mlp")
        .replace("\"parameters\":[]",
                 "\"parameters\":[],\"network\":{\"hidden\":[10000, 10001],\"output\":\"linear\"}");
    QTest::newRow("mlp hidden 10001")
        << mlp << "'network.hidden[1]' must be a whole number from 1 to 10000, is 10001";
    mlp.replace("10001", "10000");
    QTest::newRow("mlp hidden 10000 x 10000, no parameters")
        << mlp << "'parameters' must have 100050001 values for this network, has 0";
  }
  // data.ts: 0 (not known) or 1e-6 .. 1e6 s.
  void theDataBlocksSampleTimeHasARange() {
    for (const char* ts : {"0", "1e-6", "0.055", "1e6"})
      QVERIFY2(modelDataFromJson(QByteArray("{\"data\":{\"ts\":") + ts + "}}", "m.json").ok(), ts);
    for (const char* ts : {"1e-9", "-1", "2e6", "\"0.1\""}) {
      Result<ModelData> d =
          modelDataFromJson(QByteArray("{\"data\":{\"ts\":") + ts + "}}", "m.json");
      QVERIFY2(!d.ok(), ts);
      QVERIFY2(d.message().starts_with("m.json: field 'data.ts' must be 0 (not known) or a sample "
                                       "time from 1e-06 to 1000000 s"),
               d.message().c_str());
    }
  }
  void badFilesNameTheField() {
    QFETCH(QByteArray, json);
    QFETCH(QString, expected);
    Result<std::unique_ptr<Model>> m = modelFromJson(json, "m.json");
    QVERIFY(!m.ok());
    QVERIFY2(QString::fromStdString(m.message()).contains(expected), m.message().c_str());
  }

  // A rule naming the largest int as its membership function is refused, and the message counts
  // it without overflowing (UBSan found 2147483647 + 1 under tests/fuzz).
  void aRuleIndexAtTheIntLimitIsRefused() {
    const TimeSeries data = record(300, 1);
    std::unique_ptr<Model> model = makeModel("anfis", data);
    QJsonObject o = QJsonDocument::fromJson(modelToJson(*model)).object();
    QJsonObject anfis = o["anfis"].toObject();
    QJsonArray rules = anfis["rules"].toArray();
    QJsonArray rule = rules[0].toArray();
    rule[rule.size() - 1] = 2147483647;
    rules[0] = rule;
    anfis["rules"] = rules;
    o["anfis"] = anfis;
    Result<std::unique_ptr<Model>> m = modelFromJson(QJsonDocument(o).toJson(), "m.json");
    QVERIFY(!m.ok());
    QVERIFY2(QString::fromStdString(m.message()).contains("membership function 2147483648"),
             m.message().c_str());
  }

  void wrongParameterCountIsRefused_data() {
    QTest::addColumn<QString>("type");
    QTest::addColumn<QByteArray>("from");
    QTest::addColumn<QByteArray>("to");
    QTest::newRow("narx-mlp, one too many")
        << "narx-mlp" << QByteArray("\"parameters\": [") << QByteArray("\"parameters\": [1.5, ");
    QTest::newRow("anfis, one too many")
        << "anfis" << QByteArray("\"parameters\": [") << QByteArray("\"parameters\": [1.5, ");
    QTest::newRow("anfis, none") << "anfis" << QByteArray("\"parameters\": [")
                                 << QByteArray("\"parameters\": [], \"unused\": [");
  }
  void wrongParameterCountIsRefused() {
    QFETCH(QString, type);
    QFETCH(QByteArray, from);
    QFETCH(QByteArray, to);
    const TimeSeries data = record(300, 1);
    std::unique_ptr<Model> model = makeModel(type, data);
    QByteArray json = modelToJson(*model);
    QVERIFY(json.contains(from));
    json.replace(from, to);
    Result<std::unique_ptr<Model>> m = modelFromJson(json, "m.json");
    QVERIFY(!m.ok());
    QVERIFY2(QString::fromStdString(m.message()).contains("'parameters'"), m.message().c_str());
  }
};

QTEST_APPLESS_MAIN(TestModelJson)
#include "test_model_json.moc"
