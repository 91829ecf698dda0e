#include "io/validation_json.h"

#include <QJsonArray>
#include <QSaveFile>
#include <cmath>
#include <complex>
#include <cstdio>
#include <string>
#include <tuple>
#include <utility>

#include "io/csv_text.h"
#include "validate/prediction.h"

namespace airmotor {

namespace {

QJsonValue jsonNumber(double value) {
  return std::isfinite(value) ? QJsonValue(value) : QJsonValue(QJsonValue::Null);
}

QJsonObject testToJson(const CorrelationTest& test) {
  QJsonArray lags, values, outside;
  for (int lag : test.lags)
    lags.append(lag);
  for (double v : test.values)
    values.append(jsonNumber(v));
  for (int lag : test.outside)
    outside.append(lag);
  QJsonObject o{{"lags", lags},
                {"values", values},
                {"band", jsonNumber(test.band)},
                {"pass", test.pass},
                {"outside", outside},
                {"allowed_outside", test.allowed},
                {"limit", jsonNumber(test.limit)}};
  if (!test.notApplicable.empty())
    o.insert("not_applicable", QString::fromStdString(test.notApplicable));
  if (!test.failedBecause.empty()) o.insert("reason", QString::fromStdString(test.failedBecause));
  return o;
}

QJsonObject testsToJson(const CorrelationSuite& suite) {
  QJsonObject tests;
  for (const CorrelationTest& t : suite.tests)
    tests.insert(QString::fromUtf8(correlationKindName(t.kind).data(),
                                   static_cast<qsizetype>(correlationKindName(t.kind).size())),
                 testToJson(t));
  return tests;
}

// [{"input": NAME, "tests": {...}}, ...], or {"input", "error"} for an input whose tests could
// not be computed.
QJsonArray testsByInputToJson(const std::vector<InputCorrelation>& byInput) {
  QJsonArray out;
  for (const InputCorrelation& c : byInput) {
    QJsonObject o{{"input", QString::fromStdString(c.input)}};
    if (c.error.empty())
      o.insert("tests", testsToJson(c.tests));
    else
      o.insert("error", QString::fromStdString(c.error));
    out.append(o);
  }
  return out;
}

// {"n", "itae", ..., "max_abs_error"}: the error metrics of a prediction.
QJsonObject metricsToJson(const ErrorMetrics& m) {
  return QJsonObject{{"n", static_cast<double>(m.n)},
                     {"itae", jsonNumber(m.itae)},
                     {"iae", jsonNumber(m.iae)},
                     {"ise", jsonNumber(m.ise)},
                     {"sse", jsonNumber(m.sse)},
                     {"mse", jsonNumber(m.mse)},
                     {"rmse", jsonNumber(m.rmse)},
                     {"ndei", jsonNumber(m.ndei)},
                     {"fit_percent", jsonNumber(m.fitPercent)},
                     {"r2", jsonNumber(m.r2)},
                     {"max_abs_error", jsonNumber(m.maxAbsError)}};
}

// {"n", "itae", ..., "max_abs_error", "diverged"} of one record's share, or {"error", "diverged"}.
QJsonObject recordPredictionToJson(const RecordPrediction& p) {
  if (!p.ok())
    return QJsonObject{{"error", QString::fromStdString(p.error)}, {"diverged", p.diverged}};
  QJsonObject o = metricsToJson(p.metrics);
  o.insert("diverged", p.diverged);
  return o;
}

QJsonObject setToJson(const SetValidation& set) {
  QJsonObject o{{"osa", predictionToJson(set.osa)}, {"mpo", predictionToJson(set.mpo)}};
  // Several records (issue 22): where each lies and how the predictions did on it.
  if (set.records.size() > 1) {
    QJsonArray records;
    for (const RecordValidation& r : set.records)
      records.append(QJsonObject{{"name", QString::fromStdString(r.name)},
                                 {"first", static_cast<double>(r.first)},
                                 {"samples", static_cast<double>(r.samples)},
                                 {"osa", recordPredictionToJson(r.osa)},
                                 {"mpo", recordPredictionToJson(r.mpo)}});
    o.insert("records", records);
  }
  if (!set.horizons.empty()) {
    // By the horizon's name: "1", "10", "mpo".
    QJsonObject horizons;
    for (const HorizonValidation& h : set.horizons)
      horizons.insert(QString::fromStdString(horizonName(h.horizon)),
                      predictionToJson(h.prediction));
    o.insert("horizons", horizons);
  }
  return o;
}

}  // namespace

QJsonObject predictionToJson(const PredictionValidation& p) {
  if (!p.ok()) {
    QJsonObject o{{"error", QString::fromStdString(p.error)}, {"diverged", p.diverged}};
    if (p.diverged) {
      o.insert("verdict", QString::fromStdString(p.verdict));
      o.insert("tests", testsToJson(p.tests));
      if (!p.testsByInput.empty()) o.insert("tests_by_input", testsByInputToJson(p.testsByInput));
    }
    return o;
  }
  QJsonObject o = metricsToJson(p.metrics);
  o.insert("tests", testsToJson(p.tests));
  o.insert("tests_by_input", testsByInputToJson(p.testsByInput));
  o.insert("diverged", p.diverged);
  if (p.diverged) o.insert("verdict", QString::fromStdString(p.verdict));
  return o;
}

QJsonObject validationToJson(const ModelValidation& v) {
  QJsonObject o{
      {"sets", QJsonObject{{"estimation", setToJson(v.estimation)}, {"test", setToJson(v.test)}}}};
  if (v.poles) {
    QJsonArray poles;
    for (const std::complex<double>& z : v.poles->poles)
      poles.append(QJsonObject{{"re", jsonNumber(z.real())}, {"im", jsonNumber(z.imag())}});
    o.insert("poles", poles);
    o.insert("stable", v.poles->stable);
    if (!v.poles->stable) o.insert("stability", QString::fromStdString(v.poles->verdict));
  }
  return o;
}

Status writeResidualsCsv(const QString& path, const TimeSeries& estimation, const TimeSeries& test,
                         const ModelValidation& validation) {
  return writeResidualsCsv(path, RecordSet(estimation), RecordSet(test), validation);
}

namespace {

// writeResidualsCsv of one output (validations: one) or of several (one per output; then the
// per-output columns after out_<output>...).
Status writeResiduals(const QString& path, const RecordSet& estimation, const RecordSet& test,
                      const std::vector<const ModelValidation*>& validations, bool perOutput) {
  const ModelValidation& validation = *validations.front();
  QSaveFile file(path);
  const auto failed = [&path, &file](const char* what) {
    return Error{path.toStdString() + ": cannot " + what + ": " + file.errorString().toStdString()};
  };
  if (!file.open(QIODevice::WriteOnly)) return failed("write");
  // The first columns as they always were (scripts read them by position too), then scored and
  // every channel of the record: in_<input>..., out_<output>....
  std::string text = "t,set,u,y,osa,mpo,e_osa,e_mpo,scored";
  // Appended piece by piece, not "," + ...: GCC 12 flags that chain with a false
  // -Wstringop-overflow.
  for (const auto& [channels, prefix] : {std::pair{&estimation.front().inputs(), "in_"},
                                         std::pair{&estimation.front().outputs(), "out_"}}) {
    for (const Channel& c : *channels) {
      std::string name(prefix);
      name.append(c.name);
      text.push_back(',');
      text.append(csv_detail::headerName(name));
    }
  }
  // Several outputs: each output's predictions and errors, by its name.
  if (perOutput)
    for (const Channel& c : estimation.front().outputs())
      for (const char* prefix : {"osa_", "mpo_", "e_osa_", "e_mpo_"}) {
        std::string name(prefix);
        name.append(c.name);
        text.push_back(',');
        text.append(csv_detail::headerName(name));
      }
  // Several records (issue 22): which one each sample is of, last (the columns before stay put).
  const bool several = estimation.size() > 1 || test.size() > 1;
  if (several) text.append(",record");
  text.push_back('\n');
  // Written in chunks of about 1 MB; false (the file cancelled) when a write fails.
  const auto flush = [&file, &text] {
    if (file.write(text.data(), static_cast<qint64>(text.size())) !=
        static_cast<qint64>(text.size()))
      return false;
    text.clear();
    return true;
  };
  char number[32];
  const auto append = [&text, &number](double v) {
    std::snprintf(number, sizeof number, ",%.17g", v);
    text += number;
  };
  for (const auto& [records, set, name] :
       {std::tuple<const RecordSet&, const SetValidation&, const char*>{
            estimation, validation.estimation, "estimation"},
        {test, validation.test, "test"}}) {
    const bool isTest = &set == &validation.test;
    Eigen::Index offset = 0;  // of the record's samples in the set's predictions
    for (std::size_t i = 0; i < records.size(); offset += records[i].data.size(), ++i) {
      const TimeSeries& data = records[i].data;
      const std::string recordName = csv_detail::headerName(records.label(i));
      const Eigen::VectorXd t = data.timeVector();
      const Eigen::VectorXd& u = data.u();
      const Eigen::VectorXd& y = data.y();
      for (Eigen::Index k = 0; k < data.size(); ++k) {
        const double osa = set.osa.prediction(offset + k);
        const double mpo = set.mpo.prediction(offset + k);
        std::snprintf(number, sizeof number, "%.17g", t(k));
        text += number;
        text.append(",").append(name);
        for (double v : {u(k), y(k), osa, mpo, y(k) - osa, y(k) - mpo})
          append(v);
        text += k >= set.from ? ",1" : ",0";
        for (const Channel& c : data.inputs())
          append(c.values(k));
        for (const Channel& c : data.outputs())
          append(c.values(k));
        if (perOutput)
          for (std::size_t o = 0; o < validations.size(); ++o) {
            const SetValidation& each = isTest ? validations[o]->test : validations[o]->estimation;
            const double measured = data.outputs()[o].values(k);
            const double osaO = each.osa.prediction(offset + k);
            const double mpoO = each.mpo.prediction(offset + k);
            for (double v : {osaO, mpoO, measured - osaO, measured - mpoO})
              append(v);
          }
        if (several) text.append(",").append(recordName);
        text += '\n';
        if (text.size() > (std::size_t{1} << 20) && !flush()) {
          Error e = failed("write");
          file.cancelWriting();
          return e;
        }
      }
    }
  }
  if (!flush()) {
    Error e = failed("write");
    file.cancelWriting();
    return e;
  }
  if (!file.commit()) return failed("write");
  return {};
}

}  // namespace

Status writeResidualsCsv(const QString& path, const RecordSet& estimation, const RecordSet& test,
                         const ModelValidation& validation) {
  return writeResiduals(path, estimation, test, {&validation}, false);
}

Status writeResidualsCsv(const QString& path, const RecordSet& estimation, const RecordSet& test,
                         const std::vector<ModelValidation>& outputs) {
  std::vector<const ModelValidation*> each;
  for (const ModelValidation& v : outputs)
    each.push_back(&v);
  return writeResiduals(path, estimation, test, each, true);
}

}  // namespace airmotor
