// A bounded mutation fuzzer for every reader of the workbench (issue 17, item 4): CSV, .mat,
// model JSON, .fis, rig profile, simulator preset and project files. Each target starts from
// valid files made here and the malformed files of ../shared/repro, mutates them (bit flips,
// interesting bytes and numbers, cut, repeated and spliced ranges) and feeds every mutant to
// the reader the command line and the workbench use, then uses what it accepted as they would
// (a model is simulated, stepped and written as a C header; a preset runs as a plant). A reader
// may accept or refuse; it must not crash, hang or allocate without bound. Run under the
// sanitizers (the asan preset) with ASAN_OPTIONS=max_allocation_size_mb=100, any allocation
// over 100 MB is a crash.
//
//   airmotor-fuzz [--target all|csv|mat|model|fis|rig|preset|project] [--seconds S | --runs N]
//                 [--seed K] [--corpus DIR] [--keep DIR] [--hang S] [--verbose N]
//
// Prints one JSON line per target: executions, accepted, refused, unclear (refusals that do not
// name the file, span lines or hold raw bytes; the first five kept as KEEP/unclear-TARGET-N),
// seconds
// (--verbose N: the first N refusals' messages on stderr). A case is written to
// KEEP/current-TARGET (default: the system's temporary folder) before it runs, so after a crash
// that file is the reproducer; a case that runs longer than --hang seconds (default 5) is copied
// to KEEP/hang-TARGET and the process exits with 3. Exit 0 when every case returned and every
// refusal was clear, 1 otherwise.

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <algorithm>
#include <array>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <random>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "io/c_header.h"
#include "io/csv.h"
#include "io/fis.h"
#include "io/mat_file.h"
#include "io/model_json.h"
#include "io/plant_spec.h"
#include "io/project_store.h"
#include "io/rig_profile.h"
#include "io/sim_preset_json.h"
#include "model/narx_anfis.h"
#include "plant/air_motor.h"
#include "signal/records.h"
#include "train/fit.h"

namespace airmotor {
namespace {

using Clock = std::chrono::steady_clock;

struct Target {
  std::string name;
  QString suffix;                                   // of the file a case is written to
  std::vector<QByteArray> seeds;                    // valid files and the repro files of this kind
  std::function<std::string(const QString&)> feed;  // "" accepted (and used), else the refusal
  bool binary = false;
  std::size_t valid = 0;  // seeds[0, valid) are the valid files made here
};

// ---- what a reader's result is used for, as the command line and the workbench use it ----

TimeSeries smallRecord(int inputs, Eigen::Index samples, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  std::vector<Channel> u;
  for (int j = 0; j < inputs; ++j) {
    Eigen::VectorXd x(samples);
    for (Eigen::Index k = 0; k < samples; ++k)
      x[k] = value(random);
    std::string name = "u";  // (appended, not "u" + ...: GCC 12's false -Wstringop-overflow)
    if (inputs > 1) name += std::to_string(j + 1);
    u.push_back({std::move(name), "", x});
  }
  Eigen::VectorXd y(samples);
  for (Eigen::Index k = 0; k < samples; ++k)
    y[k] = value(random);
  return TimeSeries::create(0.05, std::move(u), {{"y", "", y}}).value();
}

// A model that read is simulated, run one step at a time and written as a C header, as
// validate, control and export do; a model with more inputs than a record here has is only
// described (its structure was checked by the reader).
void useModel(const Model& model) {
  const NarxStructure& s = model.structure();
  if (s.inputs > 8 || s.maxLag() > 200) return;
  const TimeSeries data = smallRecord(s.inputs, s.maxLag() + 40, 7);
  const Eigen::VectorXd osa = model.predictOsa(data);
  const Eigen::VectorXd mpo = model.simulate(data);
  (void)osa;
  (void)mpo;
  std::unique_ptr<ModelStepper> stepper = model.stepper();
  std::vector<double> u(std::size_t(s.inputs), 0.1);
  stepper->reset(0.0, u.data());
  for (int k = 0; k < 20; ++k)
    (void)stepper->step(u.data());
  (void)cHeaderText(model, CHeaderOptions{});
}

std::string feedModel(const QString& path) {
  Result<std::unique_ptr<Model>> model = readModelFile(path);
  if (!model) return model.message();
  useModel(**model);
  return {};
}

std::string feedProject(const QString& path) {
  Result<ProjectContents> project = readProject(path);
  if (!project) return project.message();
  for (const ProjectModel& m : project->models)
    if (Result<std::unique_ptr<Model>> model = modelFromJson(m.json, m.name); model)
      useModel(**model);
  return {};
}

std::string feedPreset(const QString& path) {
  std::string spec = "sim:";
  spec += path.toStdString();
  Result<std::unique_ptr<Plant>> plant = openPlant(spec);
  if (!plant) return plant.message();
  (*plant)->reset(1);
  const SignalInfo in = (*plant)->input();
  for (int k = 0; k < 50; ++k)
    (void)(*plant)->step(k % 10 < 5 ? in.min : in.max);
  return {};
}

// Valid UTF-8 without control characters (a tab aside). A replacement character (what a reader
// that decodes its file shows for bytes that are not UTF-8) is text.
bool printable(const std::string& text) {
  const QByteArray bytes = QByteArray::fromStdString(text);
  const QString decoded = QString::fromUtf8(bytes);
  if (decoded.toUtf8() != bytes) return false;
  return std::none_of(decoded.begin(), decoded.end(), [](QChar c) {
    return c != QLatin1Char('\t') && (c.unicode() < 0x20 || c.unicode() == 0x7f);
  });
}

template <class T>
std::string messageOf(const Result<T>& r) {
  return r ? std::string() : r.message();
}

// ---- the valid files every target starts from ----

QByteArray fileBytes(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

struct ValidFiles {
  QByteArray csv, mat, fis, preset, project;
  std::vector<QByteArray> rigs;
  std::vector<QByteArray> models;
};

ValidFiles makeValidFiles(const QString& dir) {
  ValidFiles v;
  const TimeSeries series = smallRecord(1, 120, 3);
  const QString csv = QDir(dir).filePath(QStringLiteral("seed.csv"));
  const QString mat = QDir(dir).filePath(QStringLiteral("seed.mat"));
  if (writeCsv(csv, series)) v.csv = fileBytes(csv);
  // Uncompressed: a changed byte of a zlib stream only ever reaches the inflater.
  MatWriteOptions plain;
  plain.compress = false;
  if (writeMat(mat, series, plain)) v.mat = fileBytes(mat);
  const RecordSet records(series);
  ProjectContents project;
  project.name = "seed";
  project.dataSets.push_back({"seed.csv", series, true});
  for (ModelKind kind : {ModelKind::Arx, ModelKind::Mlp, ModelKind::Elman, ModelKind::Anfis}) {
    FitOptions o;
    o.model = kind;
    // ANFIS on one lag of each: a grid of 2 x 2 rules, well under half the samples.
    o.structure = kind == ModelKind::Anfis ? NarxStructure{1, 1, 1, 1} : NarxStructure{2, 2, 1, 1};
    o.hidden = {3};
    o.epochs = 2;
    o.mfs = 2;
    o.threads = 1;
    if (kind == ModelKind::Anfis) o.algorithm = Algorithm::Hybrid;
    Result<FitResult> fit = fitModel(records, nullptr, o);
    if (!fit) continue;
    const ModelData data = modelDataOf(series);
    v.models.push_back(modelToJson(*fit->model, &fit->summary, &data));
    project.models.push_back({fit->model->type(), v.models.back(), {}});
    const ConcreteModel concrete = std::as_const(*fit->model).concrete();
    if (const auto* anfis = std::get_if<const NarxAnfis*>(&concrete)) v.fis = fisText(**anfis);
  }
  for (const std::string& name : builtinRigProfileNames())
    if (Result<RigProfile> profile = builtinRigProfile(name))
      v.rigs.push_back(rigProfileToJson(*profile));
  if (std::optional<SimPreset> low = simPreset("low")) v.preset = simPresetToJson(*low);
  if (!v.rigs.empty()) project.documents.push_back({"rig-profile", "rig", v.rigs.front()});
  project.state["data/current"] = "seed.csv";
  const QString path = QDir(dir).filePath(QStringLiteral("seed.airmotor"));
  if (saveProject(path, project)) v.project = fileBytes(path);
  return v;
}

// ---- mutations ----

constexpr std::array<const char*, 16> kNumbers = {"0",           "-1",         "1e308",
                                                  "-1e308",      "2147483647", "2147483648",
                                                  "-2147483649", "4294967296", "9007199254740993",
                                                  "1e-320",      "nan",        "inf",
                                                  "100000",      "65536",      "3",
                                                  "1e19"};
constexpr std::array<unsigned char, 8> kBytes = {0x00, 0xff, 0x7f, 0x80, '0', '9', '-', '\n'};

class Mutator {
 public:
  explicit Mutator(std::uint64_t seed) : random_(seed) {}

  QByteArray mutate(const QByteArray& in, const std::vector<QByteArray>& pool, bool binary) {
    QByteArray b = in;
    const int edits = 1 + int(below(4));
    for (int e = 0; e < edits; ++e)
      edit(b, pool, binary);
    if (b.size() > 4 << 20) b.truncate(4 << 20);  // a case stays small
    return b;
  }

 private:
  std::uint64_t below(std::uint64_t n) { return n == 0 ? 0 : random_() % n; }

  void edit(QByteArray& b, const std::vector<QByteArray>& pool, bool binary) {
    const qsizetype n = b.size();
    switch (below(binary ? 7 : 8)) {
      case 0:  // one bit
        if (n > 0) b[qsizetype(below(std::uint64_t(n)))] ^= char(1u << below(8));
        break;
      case 1:  // an interesting byte
        if (n > 0) b[qsizetype(below(std::uint64_t(n)))] = char(kBytes[below(kBytes.size())]);
        break;
      case 2:  // cut a range out
        if (n > 1) {
          const qsizetype at = qsizetype(below(std::uint64_t(n)));
          b.remove(at, qsizetype(1 + below(std::uint64_t(std::min<qsizetype>(n - at, 64)))));
        }
        break;
      case 3:  // repeat a range
        if (n > 1) {
          const qsizetype at = qsizetype(below(std::uint64_t(n)));
          const qsizetype len =
              qsizetype(1 + below(std::uint64_t(std::min<qsizetype>(n - at, 256))));
          b.insert(at, b.mid(at, len));
        }
        break;
      case 4:  // truncate
        if (n > 1) b.truncate(qsizetype(below(std::uint64_t(n))));
        break;
      case 5: {  // splice: a piece of another file of the kind
        const QByteArray& other = pool[below(pool.size())];
        if (other.isEmpty() || n == 0) break;
        const qsizetype from = qsizetype(below(std::uint64_t(other.size())));
        b = b.left(qsizetype(below(std::uint64_t(n)))) + other.mid(from);
        break;
      }
      case 6:  // a 32-bit value (sizes and counts of binary formats)
        if (n >= 4) {
          const std::array<quint32, 6> values = {0u,          1u,          0x7fffffffu,
                                                 0x80000000u, 0xffffffffu, 0x10000u};
          const quint32 v = values[below(values.size())];
          const qsizetype at = qsizetype(below(std::uint64_t(n - 3))) & ~qsizetype(3);
          std::memcpy(b.data() + at, &v, 4);
        }
        break;
      default:  // a number of a text format replaced by an interesting one
        replaceNumber(b);
        break;
    }
  }

  void replaceNumber(QByteArray& b) {
    std::vector<std::pair<qsizetype, qsizetype>> numbers;
    for (qsizetype i = 0; i < b.size();) {
      if (std::isdigit(static_cast<unsigned char>(b[i]))) {
        qsizetype j = i;
        while (j < b.size() && (std::isdigit(static_cast<unsigned char>(b[j])) || b[j] == '.' ||
                                b[j] == 'e' || b[j] == 'E'))
          ++j;
        numbers.emplace_back(i, j - i);
        i = j;
      } else {
        ++i;
      }
    }
    if (numbers.empty()) return;
    const auto [at, len] = numbers[below(numbers.size())];
    b.replace(at, len, kNumbers[below(kNumbers.size())]);
  }

  std::mt19937_64 random_;
};

// ---- the run ----

struct Watch {
  std::atomic<long long> started{0};  // ns since the epoch of Clock; 0 when no case runs
  std::atomic<bool> done{false};
};

void usage() {
  std::fprintf(stderr,
               "usage: airmotor-fuzz [--target all|csv|mat|model|fis|rig|preset|project]\n"
               "                     [--seconds S | --runs N] [--seed K] [--corpus DIR]\n"
               "                     [--keep DIR] [--hang S] [--verbose N]\n");
}

int run(int argc, char** argv) {
  std::string only = "all";
  double seconds = 2.0, hang = 5.0;
  long long runs = -1, verbose = 0;
  std::uint64_t seed = 1;
  QString corpus = QStringLiteral(AIRMOTOR_SHARED_REPRO), keep = QDir::tempPath();
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool more = i + 1 < argc;
    if (a == "--target" && more)
      only = argv[++i];
    else if (a == "--seconds" && more)
      seconds = std::atof(argv[++i]);
    else if (a == "--runs" && more)
      runs = std::atoll(argv[++i]);
    else if (a == "--seed" && more)
      seed = std::strtoull(argv[++i], nullptr, 10);
    else if (a == "--corpus" && more)
      corpus = QString::fromLocal8Bit(argv[++i]);
    else if (a == "--keep" && more)
      keep = QString::fromLocal8Bit(argv[++i]);
    else if (a == "--hang" && more)
      hang = std::atof(argv[++i]);
    else if (a == "--verbose" && more)
      verbose = std::atoll(argv[++i]);
    else {
      usage();
      return 2;
    }
  }
  QTemporaryDir work;
  if (!work.isValid() || !QDir().mkpath(keep)) {
    std::fprintf(stderr, "airmotor-fuzz: no temporary folder, or cannot make %s\n",
                 qPrintable(keep));
    return 1;
  }
  const QString dir = work.path();
  const ValidFiles valid = makeValidFiles(dir);
  std::vector<Target> targets = {
      {"csv",
       QStringLiteral(".csv"),
       {valid.csv},
       [](const QString& p) { return messageOf(readCsv(p)); }},
      {"mat",
       QStringLiteral(".mat"),
       {valid.mat},
       [](const QString& p) { return messageOf(readMat(p)); },
       true},
      {"model", QStringLiteral(".json"), valid.models,
       [](const QString& p) { return feedModel(p); }},
      {"fis", QStringLiteral(".fis"), {valid.fis}, [](const QString& p) { return feedModel(p); }},
      {"rig", QStringLiteral(".json"), valid.rigs,
       [](const QString& p) { return messageOf(readRigProfile(p)); }},
      {"preset",
       QStringLiteral(".json"),
       {valid.preset},
       [](const QString& p) { return feedPreset(p); }},
      {"project",
       QStringLiteral(".airmotor"),
       {valid.project},
       [](const QString& p) { return feedProject(p); },
       true},
  };
  for (Target& t : targets)
    t.valid = t.seeds.size();  // the files made here come first
  // The repro files join the target of their kind (their names begin with it).
  for (const QFileInfo& f : QDir(corpus).entryInfoList(QDir::Files)) {
    const QString name = f.fileName();
    for (Target& t : targets) {
      const bool kind = (t.name == "preset" && name.startsWith(QLatin1String("sim_"))) ||
                        name.startsWith(QString::fromStdString(t.name) + QLatin1Char('_'));
      if (kind && name.endsWith(t.suffix)) t.seeds.push_back(fileBytes(f.filePath()));
    }
  }

  Watch watch;
  std::string running;  // the target whose case runs (read by the watchdog after a stall)
  QString current;
  std::thread watchdog([&] {
    while (!watch.done) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      const long long t0 = watch.started;
      if (t0 == 0) continue;
      const double elapsed = double(Clock::now().time_since_epoch().count() - t0) * 1e-9;
      if (elapsed > hang) {
        const QString to =
            QDir(keep).filePath(QStringLiteral("hang-%1%2")
                                    .arg(QString::fromStdString(running),
                                         QLatin1Char('.') + QFileInfo(current).suffix()));
        QFile::remove(to);
        QFile::copy(current, to);
        std::fprintf(stderr, "airmotor-fuzz: %s: a case ran %.1f s: kept as %s\n", running.c_str(),
                     elapsed, qPrintable(to));
        std::fflush(stderr);
        std::_Exit(3);
      }
    }
  });

  int status = 0;
  for (std::size_t ti = 0; ti < targets.size(); ++ti) {
    Target& t = targets[ti];
    if (only != "all" && only != t.name) continue;
    t.valid = std::size_t(std::count_if(t.seeds.begin(), t.seeds.begin() + std::ptrdiff_t(t.valid),
                                        [](const QByteArray& s) { return !s.isEmpty(); }));
    t.seeds.erase(std::remove_if(t.seeds.begin(), t.seeds.end(),
                                 [](const QByteArray& s) { return s.isEmpty(); }),
                  t.seeds.end());
    if (t.seeds.empty()) {
      std::fprintf(stderr, "airmotor-fuzz: %s: no valid file to start from\n", t.name.c_str());
      status = 1;
      continue;
    }
    running = t.name;
    current = QDir(keep).filePath(
        QStringLiteral("current-%1%2").arg(QString::fromStdString(t.name), t.suffix));
    Mutator mutator(seed * 1000003u + ti);
    long long executions = 0, accepted = 0, unclear = 0;
    const std::string fileName = QFileInfo(current).fileName().toStdString();
    const Clock::time_point begin = Clock::now();
    const auto more = [&] {
      if (runs >= 0) return executions < runs;
      return std::chrono::duration<double>(Clock::now() - begin).count() < seconds;
    };
    // The seeds themselves first, then mutants of them.
    for (std::size_t i = 0; more(); ++i) {
      // Half the mutants from a valid file (deeper into the format), half from any seed.
      const std::size_t pick = i < t.seeds.size() ? i
                               : i % 2 == 0       ? (i / 2) % std::max<std::size_t>(t.valid, 1)
                                                  : (i / 2) % t.seeds.size();
      const QByteArray& from = t.seeds[pick];
      const QByteArray bytes = i < t.seeds.size() ? from : mutator.mutate(from, t.seeds, t.binary);
      {
        QFile f(current);
        if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate) || f.write(bytes) != bytes.size()) {
          std::fprintf(stderr, "airmotor-fuzz: cannot write %s\n", qPrintable(current));
          status = 1;
          break;
        }
      }
      QFile::remove(current + QStringLiteral("-wal"));  // a project's journal from the last case
      QFile::remove(current + QStringLiteral("-shm"));
      watch.started = Clock::now().time_since_epoch().count();
      const std::string refusal = t.feed(current);
      if (refusal.empty()) {
        ++accepted;
      } else {
        // A refusal is one line of text that names the file (the command line's contract): no
        // control character, no byte of the file echoed raw (valid UTF-8 only).
        const bool named = refusal.find(fileName) != std::string::npos;
        const bool oneLine = refusal.find('\n') == std::string::npos;
        const bool text = printable(refusal);
        if (!named || !oneLine || !text) {
          if (unclear++ < 5) {
            const QString kept = QDir(keep).filePath(QStringLiteral("unclear-%1-%2%3")
                                                         .arg(QString::fromStdString(t.name))
                                                         .arg(unclear)
                                                         .arg(t.suffix));
            QFile::remove(kept);
            QFile::copy(current, kept);
            std::fprintf(stderr, "%s: a refusal %s (kept as %s): %s\n", t.name.c_str(),
                         !named     ? "does not name the file"
                         : !oneLine ? "spans lines"
                                    : "holds raw bytes",
                         qPrintable(kept), refusal.c_str());
          }
        }
        if (verbose > 0 && executions - accepted < verbose)
          std::fprintf(stderr, "%s: refused: %s\n", t.name.c_str(), refusal.c_str());
      }
      watch.started = 0;
      ++executions;
    }
    const double took = std::chrono::duration<double>(Clock::now() - begin).count();
    std::printf(
        "{\"target\": \"%s\", \"seeds\": %zu, \"executions\": %lld, \"accepted\": %lld, "
        "\"refused\": %lld, \"unclear\": %lld, \"seconds\": %.2f, \"crashes\": 0, "
        "\"hangs\": 0}\n",
        t.name.c_str(), t.seeds.size(), executions, accepted, executions - accepted, unclear, took);
    if (unclear > 0) status = 1;
    std::fflush(stdout);
    QFile::remove(current);
  }
  watch.done = true;
  watchdog.join();
  return status;
}

}  // namespace
}  // namespace airmotor

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);  // Qt SQL (the project reader) needs one
  return airmotor::run(argc, argv);
}
