// `airmotor export`: a saved model in another format (DESIGN.md section 6): an ANFIS model as a
// MATLAB/Octave .fis file, or any model as a self-contained C header (io/c_header.h).
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QString>

#include "cli/args.h"
#include "cli/commands.h"
#include "io/c_header.h"
#include "io/fis.h"
#include "io/mimo_json.h"
#include "io/model_json.h"
#include "model/narx_anfis.h"

namespace airmotor::cli {

std::string exportUsage() {
  return R"(usage: airmotor export --model MODEL.json|MODEL.fis (--fis FILE.fis | --c FILE.h)
                       [--c-prefix NAME] [--json]

  --fis FILE.fis    an ANFIS model as a MATLAB/Octave Fuzzy Logic Toolbox .fis file (Sugeno,
                    linear outputs), which `airmotor validate --model FILE.fis` and MATLAB's
                    readfis both read
  --c FILE.h        any model (narx-mlp, elman, anfis, arx) as a self-contained C99 header (also
                    valid C++; <math.h> only, no allocation, state in a caller-owned struct):
                    its normalisation, lags and parameters, a one-step-ahead function and a
                    free-run state with init/start/step (docs/formats.md, "Models as C headers");
                    a model of several outputs (train --y y1,y2) as its members' headers and a
                    joint init/step
  --c-prefix NAME   prefix of the header's symbols, a C identifier (default airmotor_model)
  --json            print {"out", "type", "format": "fis", "rules", "inputs"} or
                    {"out", "type", "format": "c", "prefix", "parameters", "inputs", "ny",
                    "nu", "nk"}

A data set as a .mat file instead:
)" + exportDataUsage();
}

int runExport(const std::vector<std::string>& arguments, std::ostream& out, std::ostream& err) {
  // A data set to .mat: export_data_command.cpp.
  for (const std::string& a : arguments)
    if (a == "--data" || a.rfind("--data=", 0) == 0) return runExportData(arguments, out, err);
  const OptionSpec spec{{"model", "fis", "c", "c-prefix"}, {"json", "help"}};
  const auto usageError = [&err](const std::string& message) {
    err << "airmotor export: " << message << '\n';
    return kUsage;
  };
  const auto failure = [&err](const std::string& message) {
    err << "airmotor export: " << message << '\n';
    return kFailure;
  };
  Result<Args> parsed = Args::parse(arguments, spec);
  if (!parsed) return usageError(parsed.message());
  const Args& args = *parsed;
  if (args.flag("help")) {
    out << exportUsage();
    return kSuccess;
  }
  Result<std::string> modelPath = args.required("model");
  if (!modelPath) return usageError(modelPath.message());
  if (args.has("fis") == args.has("c"))
    return usageError("give exactly one of --fis FILE.fis and --c FILE.h");
  if (args.has("c-prefix") && !args.has("c")) return usageError("--c-prefix: needs --c FILE.h");

  if (args.has("c")) {
    Result<std::string> headerPath = args.required("c");
    if (!headerPath) return usageError(headerPath.message());
    CHeaderOptions options;
    Result<std::string> prefix = args.text("c-prefix", options.prefix);
    if (!prefix) return usageError(prefix.message());
    options.prefix = *prefix;
    if (std::string e = options.validate(); !e.empty()) return usageError("--c-prefix: " + e);
    const QString modelFile = QString::fromStdString(*modelPath);
    Result<ModelData> data = readModelData(modelFile);
    if (!data) return failure(data.message());
    // A model file without a "data" block reads as all empty: then the header says so.
    const bool hasData = data->ts > 0 || !data->plant.empty() || !data->inputUnit.empty() ||
                         !data->outputUnit.empty() || !data->inputColumns.empty();
    options.source = QFileInfo(modelFile).fileName().toStdString();
    options.data = hasData ? &data.value() : nullptr;
    if (isMimoModelFile(modelFile)) {  // several outputs (issue 22, item 3)
      Result<MimoModel> mimo = readMimoModelJson(modelFile);
      if (!mimo) return failure(mimo.message());
      if (Result<std::string> text = cHeaderText(*mimo, options); !text)
        return failure(*modelPath + ": " + text.message());
      if (Status st = writeCHeader(QString::fromStdString(*headerPath), *mimo, options); !st)
        return failure(st.message());
      double parameters = 0;
      for (int i = 0; i < mimo->outputCount(); ++i)
        parameters += double(mimo->member(i).parameterCount());
      if (args.flag("json")) {
        const NarxStructure& s = mimo->member(0).structure();
        const QJsonObject o{{"out", QString::fromStdString(*headerPath)},
                            {"type", "mimo"},
                            {"format", "c"},
                            {"prefix", QString::fromStdString(options.prefix)},
                            {"parameters", parameters},
                            {"inputs", mimo->inputCount()},
                            {"outputs", mimo->outputCount()},
                            {"ny", s.ny},
                            {"nu", s.nu},
                            {"nk", s.nk}};
        out << QJsonDocument(o).toJson(QJsonDocument::Compact).toStdString() << '\n';
      } else {
        out << "C header of the model of " << mimo->outputCount() << " outputs (" << parameters
            << " parameters, prefix " << options.prefix << ") written to " << *headerPath << '\n';
      }
      return kSuccess;
    }
    Result<std::unique_ptr<Model>> model = readModelFile(modelFile);
    if (!model) return failure(model.message());
    const Model& m = **model;
    // A model the header cannot express is the model file's fault; a failed write the header's.
    if (Result<std::string> text = cHeaderText(m, options); !text)
      return failure(*modelPath + ": " + text.message());
    if (Status st = writeCHeader(QString::fromStdString(*headerPath), m, options); !st)
      return failure(st.message());
    if (args.flag("json")) {
      const NarxStructure& s = m.structure();
      const QJsonObject o{{"out", QString::fromStdString(*headerPath)},
                          {"type", QString::fromStdString(m.type())},
                          {"format", "c"},
                          {"prefix", QString::fromStdString(options.prefix)},
                          {"parameters", double(m.parameterCount())},
                          {"inputs", s.inputs},
                          {"ny", s.ny},
                          {"nu", s.nu},
                          {"nk", s.nk}};
      out << QJsonDocument(o).toJson(QJsonDocument::Compact).toStdString() << '\n';
    } else {
      out << "C header of the " << m.type() << " model (" << m.parameterCount()
          << " parameters, prefix " << options.prefix << ") written to " << *headerPath << '\n';
    }
    return kSuccess;
  }

  Result<std::string> fisPath = args.required("fis");
  if (!fisPath) return usageError(fisPath.message());
  Result<std::unique_ptr<Model>> model = readModelFile(QString::fromStdString(*modelPath));
  if (!model) return failure(model.message());
  const auto* anfis = dynamic_cast<const NarxAnfis*>(model->get());
  if (!anfis)
    return failure(*modelPath + ": a " + (*model)->type() +
                   " model has no .fis form (only ANFIS models do)");
  if (Status st = writeFis(QString::fromStdString(*fisPath), *anfis); !st)
    return failure(st.message());
  if (args.flag("json")) {
    const QJsonObject o{{"out", QString::fromStdString(*fisPath)},
                        {"type", "anfis"},
                        {"format", "fis"},
                        {"rules", anfis->anfis().ruleCount()},
                        {"inputs", anfis->anfis().inputCount()}};
    out << QJsonDocument(o).toJson(QJsonDocument::Compact).toStdString() << '\n';
  } else {
    out << "ANFIS of " << anfis->anfis().ruleCount() << " rules written to " << *fisPath << '\n';
  }
  return kSuccess;
}

}  // namespace airmotor::cli
