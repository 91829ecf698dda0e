// airmotor: the command line of the workbench (DESIGN.md section 6).
#include <QApplication>
#include <QCoreApplication>
#include <iostream>
#include <string>
#include <vector>

#include "cli/commands.h"

namespace {

const char* kUsage =
    R"(usage: airmotor COMMAND [OPTIONS]   (airmotor COMMAND --help for its options)

Commands:
  excite    write an excitation signal (PRBS, APRBS, step, multisine) as CSV
  acquire   run an excitation through the simulated air motor and record t,u,y
  train     fit a NARX model (MLP, Elman, ARX, ANFIS) to a record and save it as JSON
  search    fit every candidate structure (lags, hidden sizes), pick the best held-out free run
  validate  OSA and free-run metrics and the five correlation tests of a model on a record
  control   a PI step response (anti-windup, limits, auto-tuning) on the simulator or a model
  export    write an ANFIS model as a MATLAB/Octave .fis file
  paper     the study end to end: data, three models, validation, PI, report (PDF/HTML)

Every command accepts --json (one JSON object on stdout). Exit codes: 0 success, 1 failure at
run time (bad file, numerical failure), 2 usage error (unknown option, bad value).
)";

}  // namespace

int main(int argc, char** argv) {
  // paper draws figures with QCustomPlot: it alone gets a QApplication, on the offscreen
  // platform unless one is set, so that it runs on a server; the others stay GUI-free.
  if (argc > 1 && std::string(argv[1]) == "paper") {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    return airmotor::cli::runPaper({argv + 2, argv + argc}, std::cout, std::cerr);
  }
  QCoreApplication app(argc, argv);
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    std::cerr << kUsage;
    return airmotor::cli::kUsage;
  }
  const std::string command = args.front();
  args.erase(args.begin());
  if (command == "--help" || command == "-h" || command == "help") {
    std::cout << kUsage;
    return airmotor::cli::kSuccess;
  }
  if (command == "excite") return airmotor::cli::runExcite(args, std::cout, std::cerr);
  if (command == "acquire") return airmotor::cli::runAcquire(args, std::cout, std::cerr);
  if (command == "train") return airmotor::cli::runTrain(args, std::cout, std::cerr);
  if (command == "search") return airmotor::cli::runSearch(args, std::cout, std::cerr);
  if (command == "validate") return airmotor::cli::runValidate(args, std::cout, std::cerr);
  if (command == "control") return airmotor::cli::runControl(args, std::cout, std::cerr);
  if (command == "export") return airmotor::cli::runExport(args, std::cout, std::cerr);
  std::cerr << "airmotor: unknown command '" << command << "' (airmotor --help lists them)\n";
  return airmotor::cli::kUsage;
}
