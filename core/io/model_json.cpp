#include "io/model_json.h"
#include "io/atomic_file.h"

#include "io/json_text.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <cmath>
#include <iterator>
#include <limits>
#include <sstream>
#include <variant>

#include "common/numbers.h"
#include "common/overloaded.h"
#include "io/fis.h"
#include "model/arx.h"
#include "model/elman.h"
#include "model/narx_anfis.h"
#include "model/narx_mlp.h"
#include "plant/plant.h"

namespace airmotor {
namespace {

constexpr const char* kModelFormat = "airmotor-model";
// The longest sample time a model file records, s: a day and more (docs/formats.md).
constexpr double kMaxModelTs = 1e6;
constexpr int kModelVersion = 1;

QJsonArray toArray(const Eigen::VectorXd& v) {
  QJsonArray a;
  for (Eigen::Index i = 0; i < v.size(); ++i)
    a.append(v[i]);
  return a;
}

QJsonArray scalings(const std::vector<MinMaxScaling>& list) {
  QJsonArray a;
  for (const MinMaxScaling& s : list)
    a.append(
        QJsonObject{{"x_min", s.xMin}, {"x_max", s.xMax}, {"y_min", s.yMin}, {"y_max", s.yMax}});
  return a;
}

// Readers of one field each; they fail with "FILE: 'path' ...".
struct ModelReader {
  std::string file;

  Error fail(const std::string& path, const std::string& what) const {
    return Error{file + ": '" + path + "' " + what};
  }
  Result<double> number(const QJsonObject& o, const char* key, const std::string& path) const {
    if (!o.value(key).isDouble()) return fail(path, "must be a number");
    return o.value(key).toDouble();
  }
  // A whole number in [min, max], checked as a double before it becomes an int (issue 17: a
  // count beyond int, or one that would size an allocation beyond reach, is refused here).
  Result<int> whole(const QJsonValue& v, const std::string& path, int min, int max) const {
    const double d = v.toDouble(0.5);
    if (!v.isDouble() || d != std::floor(d) || d < min || d > max) {
      std::ostringstream what;
      what << "must be a whole number from " << min << " to " << max;
      if (v.isDouble()) what << ", is " << messageNumber(d);
      return fail(path, what.str());
    }
    return static_cast<int>(d);
  }
  Result<Eigen::VectorXd> vector(const QJsonValue& value, const std::string& path) const {
    if (!value.isArray()) return fail(path, "must be an array of numbers");
    const QJsonArray a = value.toArray();
    Eigen::VectorXd v(a.size());
    for (int i = 0; i < a.size(); ++i) {
      if (!a[i].isDouble()) return fail(path + "[" + std::to_string(i) + "]", "must be a number");
      v[i] = a[i].toDouble();
    }
    return v;
  }
  Result<std::vector<MinMaxScaling>> scalings(const QJsonValue& value,
                                              const std::string& path) const {
    if (!value.isArray()) return fail(path, "must be an array");
    std::vector<MinMaxScaling> list;
    const QJsonArray a = value.toArray();
    for (int i = 0; i < a.size(); ++i) {
      const std::string at = path + "[" + std::to_string(i) + "]";
      const QJsonObject o = a[i].toObject();
      MinMaxScaling s;
      for (auto [key, target] : {std::pair{"x_min", &s.xMin},
                                 {"x_max", &s.xMax},
                                 {"y_min", &s.yMin},
                                 {"y_max", &s.yMax}}) {
        Result<double> v = number(o, key, at + "." + key);
        if (!v) return v.error();
        *target = *v;
      }
      if (!(s.yMin < s.yMax)) return fail(at, "needs y_min < y_max");
      list.push_back(s);
    }
    return list;
  }
};

}  // namespace

ModelData modelDataOf(const TimeSeries& record) {
  ModelData d;
  // A record sampled outside the range a model file keeps (a data file may have any ts > 0) is
  // written as not known, so that the file reads back.
  d.ts = record.ts() >= kMinPlantTs && record.ts() <= kMaxModelTs ? record.ts() : 0.0;
  if (auto it = record.metadata().find("plant"); it != record.metadata().end())
    d.plant = it->second;
  if (!record.inputs().empty()) d.inputUnit = record.inputs().front().unit;
  if (!record.outputs().empty()) d.outputUnit = record.outputs().front().unit;
  if (record.size() > 0 && !record.outputs().empty()) d.coverage = TrainingCoverage::of(record);
  d.actuator = actuatorOf(record);
  for (const Channel& c : record.inputs()) {
    d.inputColumns.push_back(c.name);
    d.inputUnits.push_back(c.unit);
  }
  for (const Channel& c : record.outputs()) {
    d.outputColumns.push_back(c.name);
    d.outputUnits.push_back(c.unit);
  }
  return d;
}

ModelData modelDataOf(const RecordSet& records, bool listRecords) {
  if (records.empty()) return {};
  if (records.size() == 1 && !listRecords) return modelDataOf(records.front());
  ModelData d = modelDataOf(records.joined());
  for (const Record& r : records)
    d.records.push_back(
        {r.name, static_cast<long long>(r.first), static_cast<long long>(r.data.size())});
  return d;
}

std::vector<std::string> dataMismatches(const ModelData& model, const TimeSeries& record,
                                        const std::string& what) {
  std::vector<std::string> found;
  if (model.ts > 0.0 && std::abs(record.ts() - model.ts) > 1e-3 * model.ts) {
    std::ostringstream line;
    line << what << " is sampled every " << record.ts() << " s, the model's data every " << model.ts
         << " s";
    found.push_back(line.str());
  }
  const auto join = [](const std::vector<std::string>& names) {
    std::string text;
    for (const std::string& n : names)
      text += (text.empty() ? "" : ", ") + n;
    return text;
  };
  const auto compare = [&](const char* role, const std::vector<Channel>& channels,
                           const std::vector<std::string>& names,
                           const std::vector<std::string>& units) {
    if (names.empty()) return;
    std::vector<std::string> have, haveUnits;
    for (const Channel& c : channels) {
      have.push_back(c.name);
      haveUnits.push_back(c.unit);
    }
    if (have != names) {
      found.push_back(what + "'s " + role + " columns are " + join(have) + ", the model's " +
                      join(names));
      return;
    }
    for (std::size_t j = 0; j < have.size() && j < units.size(); ++j) {
      if (!units[j].empty() && !haveUnits[j].empty() && units[j] != haveUnits[j])
        found.push_back(what + "'s column " + have[j] + " is in " + haveUnits[j] +
                        ", the model's in " + units[j]);
    }
  };
  compare("input", record.inputs(), model.inputColumns, model.inputUnits);
  compare("output", record.outputs(), model.outputColumns, model.outputUnits);
  return found;
}

ModelPlantOptions modelPlantOptionsOf(const ModelData& data) {
  ModelPlantOptions o;
  o.ts = data.ts;
  o.input.unit = data.inputUnit;
  o.output.unit = data.outputUnit;
  if (data.actuator) o.setActuator(*data.actuator);
  return o;
}

namespace {

QJsonObject coverageChannel(const ChannelCoverage& c) {
  QJsonArray counts;
  for (long long n : c.counts)
    counts.append(double(n));
  return QJsonObject{{"min", c.min}, {"max", c.max}, {"counts", counts}};
}

Result<ChannelCoverage> readCoverageChannel(const QJsonValue& v, const std::string& name,
                                            const std::string& field) {
  const auto bad = [&](const std::string& what) {
    return Error{name + ": field 'data.coverage." + field + "' " + what};
  };
  if (!v.isObject()) return bad("must be an object {\"min\", \"max\", \"counts\"}");
  const QJsonObject o = v.toObject();
  ChannelCoverage c;
  if (!o.value("min").isDouble() || !o.value("max").isDouble())
    return bad("needs numbers min and max");
  c.min = o.value("min").toDouble();
  c.max = o.value("max").toDouble();
  const QJsonArray counts = o.value("counts").toArray();
  if (counts.isEmpty() || counts.size() > 10000) return bad("needs 1 to 10000 counts");
  for (const QJsonValue& n : counts) {
    if (!n.isDouble() || n.toDouble() < 0 || n.toDouble() > 9e15 ||
        n.toDouble() != std::floor(n.toDouble()))
      return bad("counts must be whole numbers >= 0");
    c.counts.push_back(static_cast<long long>(n.toDouble()));
  }
  if (!(c.min <= c.max)) return bad("needs min <= max");
  return c;
}

// data.actuator: {"min", "max", "rest"}, numbers in the input's unit.
Result<Actuator> readActuatorBlock(const QJsonValue& v, const std::string& name) {
  if (!v.isObject())
    return Error{name + ": field 'data.actuator' must be an object {\"min\", \"max\", \"rest\"}"};
  const QJsonObject o = v.toObject();
  Actuator a;
  for (auto [key, target] : {std::pair{"min", &a.min}, {"max", &a.max}, {"rest", &a.rest}}) {
    // JSON has no NaN or infinity (and Qt refuses 1e999); checked all the same, as the message
    // promises a finite number.
    if (!o.value(key).isDouble() || !std::isfinite(o.value(key).toDouble()))
      return Error{name + ": field 'data.actuator." + key + "' must be a finite number"};
    *target = o.value(key).toDouble();
  }
  if (std::string what = actuatorProblem(a, "data.actuator."); !what.empty())
    return Error{name + ": field " + what};
  return a;
}

// "network" of a NARX MLP: its layers, activations and bypass.
QJsonObject mlpNetworkJson(const NarxMlp& model) {
  QJsonArray hidden;
  for (int h : model.mlp().hiddenSizes())
    hidden.append(h);
  QJsonObject network{{"hidden", hidden},
                      {"hidden_activation", "tansig"},
                      {"output", outputActivationName(model.mlp().outputActivation())}};
  if (model.mlp().hasBypass()) network.insert("bypass", true);
  return network;
}

// "anfis" of an ANFIS: the shape (MF kinds per input, the rules' antecedents) and the input
// ranges; the numbers are in "parameters": premises input by input, MF by MF, then the
// consequents rule by rule.
QJsonObject anfisJson(const NarxAnfis& model) {
  QJsonArray inputs;
  for (const auto& mfs : model.anfis().memberships()) {
    QJsonArray kinds;
    for (const Membership& m : mfs)
      kinds.append(QString::fromLatin1(membershipKindName(m.kind)));
    inputs.append(kinds);
  }
  QJsonArray rules;
  for (const Anfis::Rule& r : model.anfis().rules()) {
    QJsonArray mf;
    for (int k : r.mf)
      mf.append(k);
    rules.append(mf);
  }
  // Input ranges (inputs are clipped to them); null for an unbounded end.
  QJsonArray ranges;
  const auto end = [](double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(); };
  for (int j = 0; j < model.anfis().inputCount(); ++j) {
    QJsonArray pair;
    pair.append(end(model.anfis().rangeLow()(j)));
    pair.append(end(model.anfis().rangeHigh()(j)));
    ranges.append(pair);
  }
  return QJsonObject{{"memberships", inputs},
                     {"rules", rules},
                     {"ranges", ranges},
                     {"and", "prod"},
                     {"defuzz", "wtaver"}};
}

}  // namespace

QByteArray modelToJson(const Model& model, const TrainingSummary* training, const ModelData* data) {
  return QJsonDocument(modelJsonObject(model, training, data)).toJson(QJsonDocument::Indented);
}

QJsonObject modelJsonObject(const Model& model, const TrainingSummary* training,
                            const ModelData* data) {
  const NarxStructure& st = model.structure();
  QJsonObject root{
      {"format", kModelFormat},
      {"version", kModelVersion},
      {"type", QString::fromStdString(model.type())},
      {"structure",
       QJsonObject{{"ny", st.ny}, {"nu", st.nu}, {"nk", st.nk}, {"inputs", st.inputs}}},
      {"normalisation", QJsonObject{{"inputs", scalings(model.normalisation().inputs)},
                                    {"outputs", scalings(model.normalisation().outputs)}}},
      {"parameters", toArray(model.parameters())}};
  // The kind's own block: "network" (the ARX model's says it has none), or "anfis".
  std::visit(Overloaded{[&](const NarxMlp* m) { root.insert("network", mlpNetworkJson(*m)); },
                        [&](const ElmanModel* m) {
                          root.insert("network", QJsonObject{{"hidden", m->network().hiddenCount()},
                                                             {"hidden_activation", "tansig"},
                                                             {"output", "linear"}});
                        },
                        [&](const ArxModel*) {
                          root.insert("network", QJsonObject{{"constant", true}});
                        },
                        [&](const NarxAnfis* m) { root.insert("anfis", anfisJson(*m)); }},
             model.concrete());
  if (training) {
    root.insert("training", QJsonObject{{"stop_reason", stopReasonName(training->reason)},
                                        {"message", QString::fromStdString(training->message)},
                                        {"epochs", training->epochs},
                                        {"best_epoch", training->bestEpoch},
                                        {"seconds", training->seconds}});
  }
  if (data) root.insert("data", modelDataJson(*data));
  return root;
}

TrainingSummary trainingSummaryFromJson(const QJsonObject& training) {
  TrainingSummary summary;
  const QString reason = training.value("stop_reason").toString();
  for (int r = 0; r <= int(StopReason::InvalidOptions); ++r)
    if (reason == QLatin1String(stopReasonName(StopReason(r)))) summary.reason = StopReason(r);
  summary.message = training.value("message").toString().toStdString();
  summary.epochs = training.value("epochs").toInt(summary.epochs);
  summary.bestEpoch = training.value("best_epoch").toInt(summary.bestEpoch);
  summary.seconds = training.value("seconds").toDouble(summary.seconds);
  return summary;
}

QJsonObject modelDataJson(const ModelData& d) {
  QJsonObject block{{"ts", d.ts},
                    {"plant", QString::fromStdString(d.plant)},
                    {"input_unit", QString::fromStdString(d.inputUnit)},
                    {"output_unit", QString::fromStdString(d.outputUnit)}};
  if (!d.coverage.empty()) {
    QJsonArray inputs;
    for (const ChannelCoverage& c : d.coverage.inputs)
      inputs.append(coverageChannel(c));
    block.insert("coverage",
                 QJsonObject{{"inputs", inputs}, {"output", coverageChannel(d.coverage.output)}});
  }
  if (const std::optional<Actuator>& a = d.actuator) {
    block.insert("actuator", QJsonObject{{"min", a->min}, {"max", a->max}, {"rest", a->rest}});
  }
  auto strings = [](const std::vector<std::string>& list) {
    QJsonArray a;
    for (const std::string& text : list)
      a.append(QString::fromStdString(text));
    return a;
  };
  if (!d.inputColumns.empty()) {
    block.insert("input_columns", strings(d.inputColumns));
    block.insert("input_units", strings(d.inputUnits));
  }
  if (!d.outputColumns.empty()) {
    block.insert("output_columns", strings(d.outputColumns));
    block.insert("output_units", strings(d.outputUnits));
  }
  block.insert("split",
               std::isfinite(d.split) ? QJsonValue(d.split) : QJsonValue(QJsonValue::Null));
  block.insert("holdout", d.holdout);
  if (!d.records.empty()) {
    QJsonArray records;
    for (const ModelData::RecordPiece& r : d.records)
      records.append(QJsonObject{{"name", QString::fromStdString(r.name)},
                                 {"first", static_cast<double>(r.first)},
                                 {"samples", static_cast<double>(r.samples)}});
    block.insert("records", records);
  }
  return block;
}

namespace {

// What every kind's reader gets: the fields all model files share, already checked, and the
// file's "network" and root objects.
struct ModelParts {
  NarxStructure structure;
  Normalisation scaling;
  Eigen::VectorXd parameters;
  QJsonObject network;
  QJsonObject root;
};

// "type": "narx-mlp"
Result<std::unique_ptr<Model>> readMlpJson(const ModelReader& r, const ModelParts& p) {
  MlpOptions options;
  options.hidden.clear();
  // Absent: no hidden layer, as files have always been read.
  if (p.network.contains("hidden") && !p.network.value("hidden").isArray())
    return r.fail("network.hidden", "must be an array of neuron counts");
  const QJsonArray hidden = p.network.value("hidden").toArray();
  for (int i = 0; i < hidden.size(); ++i) {
    Result<int> n =
        r.whole(hidden[i], "network.hidden[" + std::to_string(i) + "]", 1, MlpOptions::kMaxNeurons);
    if (!n) return n.error();
    options.hidden.push_back(*n);
  }
  const std::optional<OutputActivation> output =
      parseOutputActivation(p.network.value("output").toString().toStdString());
  if (!output) return r.fail("network.output", "must be \"linear\" or \"satlin\"");
  options.output = *output;
  const QJsonValue bypass = p.network.value("bypass");
  if (!bypass.isUndefined() && !bypass.isBool())
    return r.fail("network.bypass", "must be true or false");
  options.bypass = bypass.toBool(false);
  if (options.bypass && options.hidden.empty())
    return r.fail("network.bypass", "needs a hidden layer (without one the network is linear)");
  if (std::string e = options.validate(); !e.empty()) return r.fail("network", e);
  // The count before the network: the file must hold every parameter, so nothing is allocated
  // beyond what it holds.
  const Eigen::Index count = Mlp::parameterCount(p.structure.regressorSize(), options);
  if (count != p.parameters.size()) {
    return r.fail("parameters", "must have " + std::to_string(count) +
                                    " values for this network, has " +
                                    std::to_string(p.parameters.size()));
  }
  Mlp mlp(p.structure.regressorSize(), options);
  mlp.setParameters(p.parameters);
  Result<NarxMlp> m = NarxMlp::fromParts(p.structure, p.scaling, std::move(mlp));
  if (!m) return Error{r.file + ": " + m.message()};
  return std::unique_ptr<Model>(std::make_unique<NarxMlp>(std::move(m).value()));
}

// "type": "elman"
Result<std::unique_ptr<Model>> readElmanJson(const ModelReader& r, const ModelParts& p) {
  Result<int> hidden =
      r.whole(p.network.value("hidden"), "network.hidden", 1, ElmanNetwork::kMaxHidden);
  if (!hidden) return hidden.error();
  // The count before the network, as for the MLP.
  const Eigen::Index count = ElmanNetwork::parameterCount(p.structure.regressorSize(), *hidden);
  if (count != p.parameters.size()) {
    return r.fail("parameters", "must have " + std::to_string(count) +
                                    " values for this network, has " +
                                    std::to_string(p.parameters.size()));
  }
  Result<ElmanModel> m = ElmanModel::create(p.structure, *hidden, p.scaling, 0);
  if (!m) return Error{r.file + ": " + m.message()};
  m->setParameters(p.parameters);
  return std::unique_ptr<Model>(std::make_unique<ElmanModel>(std::move(m).value()));
}

// "type": "arx"
Result<std::unique_ptr<Model>> readArxJson(const ModelReader& r, const ModelParts& p) {
  Result<ArxModel> m = ArxModel::fromParts(p.structure, p.scaling, p.parameters);
  if (!m) return Error{r.file + ": " + m.message()};
  return std::unique_ptr<Model>(std::make_unique<ArxModel>(std::move(m).value()));
}

// "type": "anfis"
Result<std::unique_ptr<Model>> readAnfisJson(const ModelReader& r, const ModelParts& p) {
  const QJsonObject ao = p.root.value("anfis").toObject();
  const QJsonArray inputs = ao.value("memberships").toArray();
  std::vector<std::vector<Membership>> mfs;
  // The shape from "memberships" and "rules", the numbers from "parameters" (premises in
  // shape order, then the consequents rule by rule), so fromParts() validates real values.
  const QJsonArray ruleList = ao.value("rules").toArray();
  Eigen::Index used = 0;
  auto take = [&](Eigen::Index count) -> const double* {
    if (used + count > p.parameters.size()) return nullptr;
    const double* at = p.parameters.data() + used;
    used += count;
    return at;
  };
  const auto tooFew = [&] {
    return r.fail("parameters", "has too few values for this ANFIS (" +
                                    std::to_string(p.parameters.size()) + ")");
  };
  for (int j = 0; j < inputs.size(); ++j) {
    std::vector<Membership> list;
    for (const QJsonValue kind : inputs[j].toArray()) {
      const std::optional<MembershipKind> k = parseMembershipKind(kind.toString().toStdString());
      if (!k)
        return r.fail("anfis.memberships",
                      "must name gbellmf, gaussmf, trimf or trapmf for every function");
      Membership m{*k, {}};
      const double* values = take(m.parameterCount());
      if (!values) return tooFew();
      std::copy(values, values + m.parameterCount(), m.p.begin());
      list.push_back(m);
    }
    mfs.push_back(std::move(list));
  }
  std::vector<Anfis::Rule> rules;
  for (const QJsonValue rule : ruleList) {
    Anfis::Rule rr;
    for (const QJsonValue k : rule.toArray())
      rr.mf.push_back(k.toInt(-1));
    const auto width = Eigen::Index(mfs.size()) + 1;
    const double* c = take(width);
    if (!c) return tooFew();
    rr.consequent = Eigen::Map<const Eigen::VectorXd>(c, width);
    rules.push_back(std::move(rr));
  }
  if (used != p.parameters.size())
    return r.fail("parameters", "must have " + std::to_string(used) +
                                    " values for this ANFIS, has " +
                                    std::to_string(p.parameters.size()));
  Result<Anfis> shape = Anfis::fromParts(std::move(mfs), std::move(rules));
  if (!shape) return r.fail("anfis", shape.message());
  const QJsonArray ranges = ao.value("ranges").toArray();
  if (ranges.size() != shape->inputCount())
    return r.fail("anfis.ranges", "must give [lo, hi] for every input");
  Eigen::VectorXd lo(shape->inputCount()), hi(shape->inputCount());
  for (int j = 0; j < shape->inputCount(); ++j) {
    const QJsonArray pair = ranges[j].toArray();
    if (pair.size() != 2) return r.fail("anfis.ranges", "must give [lo, hi] for every input");
    lo(j) = pair[0].isDouble() ? pair[0].toDouble() : -std::numeric_limits<double>::infinity();
    hi(j) = pair[1].isDouble() ? pair[1].toDouble() : std::numeric_limits<double>::infinity();
  }
  if (Status st = shape->setRanges(lo, hi); !st) return r.fail("anfis.ranges", st.message());
  Result<NarxAnfis> m = NarxAnfis::create(p.structure, std::move(shape).value());
  if (!m) return Error{r.file + ": " + m.message()};
  return std::unique_ptr<Model>(std::make_unique<NarxAnfis>(std::move(m).value()));
}

// The reader of every model kind, by its "type" (Model::type()).
struct ModelKindJson {
  const char* type;
  Result<std::unique_ptr<Model>> (*read)(const ModelReader&, const ModelParts&);
};
constexpr ModelKindJson kModelKindsJson[] = {{"narx-mlp", readMlpJson},
                                             {"elman", readElmanJson},
                                             {"arx", readArxJson},
                                             {"anfis", readAnfisJson}};
static_assert(std::size(kModelKindsJson) == std::variant_size_v<ConcreteModel>,
              "every model kind (ConcreteModel) needs its reader here");

// The "type" values read: "\"narx-mlp\", \"elman\", \"arx\" or \"anfis\"".
std::string modelTypeChoices() {
  std::string list;
  for (std::size_t i = 0; i < std::size(kModelKindsJson); ++i) {
    if (i > 0) list += i + 1 == std::size(kModelKindsJson) ? " or " : ", ";
    list += std::string("\"") + kModelKindsJson[i].type + "\"";
  }
  return list;
}

}  // namespace

Result<QJsonObject> parseModelJsonText(const QByteArray& json, const std::string& fileName) {
  QJsonParseError parseError;
  const QJsonDocument doc = QJsonDocument::fromJson(json, &parseError);
  if (parseError.error != QJsonParseError::NoError) {
    const int line = jsonErrorLine(json, parseError.offset);
    return Error{fileName + ":" + std::to_string(line) + ": " +
                 parseError.errorString().toStdString()};
  }
  return doc.object();
}

Result<std::unique_ptr<Model>> modelFromJson(const QByteArray& json, const std::string& fileName) {
  Result<QJsonObject> root = parseModelJsonText(json, fileName);
  if (!root) return root.error();
  return modelFromJsonObject(*root, fileName);
}

Result<std::unique_ptr<Model>> modelFromJsonObject(const QJsonObject& root,
                                                   const std::string& fileName) {
  const ModelReader r{fileName};
  if (root.value("format").toString() != QLatin1String(kModelFormat))
    return r.fail("format", "must be \"airmotor-model\"");
  if (root.value("version").toInt(-1) != kModelVersion) return r.fail("version", "must be 1");
  const QString type = root.value("type").toString();
  if (type == QLatin1String("mimo"))
    return r.fail("type",
                  "is \"mimo\", a model of several outputs (airmotor train --y y1,y2), "
                  "which airmotor validate takes; this takes a model of one output");

  NarxStructure st;
  const QJsonObject so = root.value("structure").toObject();
  constexpr int kLag = NarxStructure::kMaxLag;
  const struct {
    const char* key;
    int* target;
    int min, max;
  } fields[] = {{"ny", &st.ny, 0, kLag},
                {"nu", &st.nu, 1, kLag},
                {"nk", &st.nk, 0, kLag},
                {"inputs", &st.inputs, 1, NarxStructure::kMaxInputs}};
  for (const auto& f : fields) {
    Result<int> v = r.whole(so.value(f.key), std::string("structure.") + f.key, f.min, f.max);
    if (!v) return v.error();
    *f.target = *v;
  }
  if (std::string e = st.validate(); !e.empty()) return r.fail("structure", "is invalid: " + e);
  Normalisation scaling;
  const QJsonObject no = root.value("normalisation").toObject();
  Result<std::vector<MinMaxScaling>> in = r.scalings(no.value("inputs"), "normalisation.inputs");
  if (!in) return in.error();
  Result<std::vector<MinMaxScaling>> out = r.scalings(no.value("outputs"), "normalisation.outputs");
  if (!out) return out.error();
  scaling.inputs = std::move(in).value();
  scaling.outputs = std::move(out).value();
  Result<Eigen::VectorXd> parameters = r.vector(root.value("parameters"), "parameters");
  if (!parameters) return parameters.error();
  const ModelParts parts{st, std::move(scaling), std::move(parameters).value(),
                         root.value("network").toObject(), root};
  for (const ModelKindJson& kind : kModelKindsJson)
    if (type == QLatin1String(kind.type)) return kind.read(r, parts);
  return r.fail("type", "must be " + modelTypeChoices());
}

Result<std::unique_ptr<Model>> readModelJson(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly))
    return Error{path.toStdString() + ": cannot be read: " + file.errorString().toStdString()};
  return modelFromJson(file.readAll(), path.toStdString());
}

Status writeModelJson(const QString& path, const Model& model, const TrainingSummary& training,
                      const ModelData* data) {
  return writeFileAtomically(path, modelToJson(model, &training, data));
}

Result<std::unique_ptr<Model>> readModelFile(const QString& path) {
  if (path.endsWith(QLatin1String(".fis"), Qt::CaseInsensitive)) {
    Result<NarxAnfis> fis = readFis(path);
    if (!fis) return fis.error();
    return std::unique_ptr<Model>(std::make_unique<NarxAnfis>(std::move(fis).value()));
  }
  return readModelJson(path);
}

Result<ModelData> readModelData(const QString& path) {
  ModelData d;
  if (path.endsWith(QLatin1String(".fis"), Qt::CaseInsensitive)) return d;
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly))
    return Error{path.toStdString() + ": cannot be read: " + file.errorString().toStdString()};
  return modelDataFromJson(file.readAll(), path.toStdString());
}

Result<ModelData> modelDataFromJson(const QByteArray& json, const std::string& name) {
  ModelData d;
  const QJsonObject root = QJsonDocument::fromJson(json).object();
  if (!root.contains("data")) return d;
  if (!root.value("data").isObject()) return Error{name + ": field 'data' must be an object"};
  const QJsonObject o = root.value("data").toObject();
  if (o.contains("ts")) {
    // 0 for a record whose sample time was not known; else the range a plant runs at (issue
    // 17: 1e-9 s asked `control` for 1e10 samples).
    const QJsonValue ts = o.value("ts");
    const double v = ts.toDouble(-1.0);
    if (!ts.isDouble() || !(v == 0.0 || (v >= kMinPlantTs && v <= kMaxModelTs))) {
      std::string what = name + ": field 'data.ts' must be 0 (not known) or a sample time from " +
                         messageNumber(kMinPlantTs) + " to " + messageNumber(kMaxModelTs) + " s";
      if (ts.isDouble()) what.append(", is ").append(messageNumber(v));
      return Error{what};
    }
    d.ts = v;
  }
  for (auto [key, target] : {std::pair{"plant", &d.plant},
                             {"input_unit", &d.inputUnit},
                             {"output_unit", &d.outputUnit}}) {
    if (!o.contains(key)) continue;
    if (!o.value(key).isString())
      return Error{name + ": field 'data." + key + "' must be a string"};
    *target = o.value(key).toString().toStdString();
  }
  if (o.contains("coverage")) {
    const QJsonObject c = o.value("coverage").toObject();
    const QJsonArray inputs = c.value("inputs").toArray();
    if (inputs.isEmpty() || inputs.size() > 1000)
      return Error{name + ": field 'data.coverage.inputs' must list 1 to 1000 channels"};
    for (int j = 0; j < inputs.size(); ++j) {
      Result<ChannelCoverage> ch =
          readCoverageChannel(inputs[j], name, "inputs[" + std::to_string(j) + "]");
      if (!ch) return ch.error();
      d.coverage.inputs.push_back(std::move(ch).value());
    }
    Result<ChannelCoverage> out = readCoverageChannel(c.value("output"), name, "output");
    if (!out) return out.error();
    d.coverage.output = std::move(out).value();
  }
  if (o.contains("actuator")) {
    Result<Actuator> a = readActuatorBlock(o.value("actuator"), name);
    if (!a) return a.error();
    d.actuator = *a;
  }
  for (auto [key, target] : {std::pair{"input_columns", &d.inputColumns},
                             {"input_units", &d.inputUnits},
                             {"output_columns", &d.outputColumns},
                             {"output_units", &d.outputUnits}}) {
    if (!o.contains(key)) continue;
    const QJsonValue v = o.value(key);
    const std::string field = std::string("data.") + key;
    if (!v.isArray() || v.toArray().size() > 1000)
      return Error{name + ": field '" + field + "' must be a list of at most 1000 names"};
    for (const QJsonValue& item : v.toArray()) {
      if (!item.isString()) return Error{name + ": field '" + field + "' must list strings"};
      target->push_back(item.toString().toStdString());
    }
  }
  if (d.inputUnits.size() != d.inputColumns.size() ||
      d.outputUnits.size() != d.outputColumns.size())
    return Error{name +
                 ": fields 'data.input_units' and 'data.output_units' must have one unit "
                 "per column of 'data.input_columns' and 'data.output_columns'"};
  if (o.contains("split") && !o.value("split").isNull()) {
    const double split = o.value("split").toDouble(-1.0);
    if (!(split > 0.0 && split <= 1.0))
      return Error{name + ": field 'data.split' must be a share in (0, 1] or null"};
    d.split = split;
  }
  if (o.contains("holdout")) {
    const double holdout = o.value("holdout").toDouble(-1.0);
    if (!(holdout >= 0.0 && holdout < 1.0))
      return Error{name + ": field 'data.holdout' must be a share in [0, 1)"};
    d.holdout = holdout;
  }
  if (o.contains("records")) {
    const QJsonValue v = o.value("records");
    if (!v.isArray() || v.toArray().size() > 1'000'000)
      return Error{name + ": field 'data.records' must be a list of records"};
    const QJsonArray list = v.toArray();
    for (qsizetype i = 0; i < list.size(); ++i) {
      const std::string field = "data.records[" + std::to_string(i) + "]";
      const QJsonObject r = list[i].toObject();
      const double first = r.value("first").toDouble(-1.0);
      const double samples = r.value("samples").toDouble(-1.0);
      if (!list[i].isObject() || !r.value("name").isString() || !(first >= 0.0) ||
          first != std::floor(first) || first > 9e15 || !(samples >= 1.0) ||
          samples != std::floor(samples) || samples > 9e15)
        return Error{name + ": field '" + field +
                     "' must be {\"name\": text, \"first\": a sample index >= 0, \"samples\": "
                     "a count >= 1}"};
      d.records.push_back({r.value("name").toString().toStdString(), static_cast<long long>(first),
                           static_cast<long long>(samples)});
    }
  }
  return d;
}

}  // namespace airmotor
