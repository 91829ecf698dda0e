// airmotor: the command line of the workbench (DESIGN.md section 6).
#include <QApplication>
#include <QCoreApplication>
#include <algorithm>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include "cli/commands.h"

namespace {

using Run = int (*)(const std::vector<std::string>&, std::ostream&, std::ostream&);

struct Command {
  const char* name;
  const char* summary;  ///< one line of the top-level help
  Run run;
};

// Every command: the dispatch and the top-level help are made from this table, so that the help
// cannot leave one out (issue 20).
const Command kCommands[] = {
    {"excite", "write an excitation signal (PRBS, multi-level PRBS, APRBS, step, multisine) as CSV",
     airmotor::cli::runExcite},
    {"acquire",
     "run an excitation through the simulated air motor or a rig (Modbus TCP/RTU, Firmata) and "
     "record t,u,y",
     airmotor::cli::runAcquire},
    {"train", "fit a NARX model (MLP, Elman, ARX, ANFIS) to a record and save it as JSON",
     airmotor::cli::runTrain},
    {"search",
     "fit every candidate structure (lags, hidden sizes), pick the best free run over the "
     "estimation part",
     airmotor::cli::runSearch},
    {"validate", "OSA and free-run metrics and the five correlation tests of a model on a record",
     airmotor::cli::runValidate},
    {"control",
     "a PI step response (anti-windup, limits, auto-tuning) on the simulator, a model or a rig",
     airmotor::cli::runControl},
    {"tune-schedule",
     "a PI tuned at each region's operating point (low, medium, high), written as a gain "
     "schedule for control --schedule",
     airmotor::cli::runTuneSchedule},
    {"export",
     "write an ANFIS model as a MATLAB/Octave .fis file, a model as a C header (--c), or a data "
     "set as a MATLAB .mat file (--data)",
     airmotor::cli::runExport},
    {"paper", "the study end to end: data, three models, validation, PI, report (PDF/HTML)",
     airmotor::cli::runPaper},
    {"salvage", "save whatever a damaged project still holds as a new project",
     airmotor::cli::runSalvage},
    {"lab",
     "lab exercises: a student's own project and plant from an exercise (new), and the grades of "
     "a folder of projects, every check re-run (grade)",
     airmotor::cli::runLab},
};

// The top-level help: the table's commands, each summary wrapped at 96 columns under its name.
std::string usage() {
  std::string text =
      "usage: airmotor COMMAND [OPTIONS]   (airmotor COMMAND --help for its "
      "options)\n\nCommands:\n";
  constexpr std::size_t kIndent = 17, kWidth = 96;
  for (const Command& c : kCommands) {
    std::string line = "  " + std::string(c.name);
    line.resize(kIndent, ' ');
    std::size_t column = kIndent;
    std::string_view rest = c.summary;
    while (!rest.empty()) {
      const std::size_t space = rest.find(' ');
      const std::string_view word = rest.substr(0, space);
      if (column > kIndent && column + 1 + word.size() > kWidth) {
        text += line + "\n";
        line = std::string(kIndent, ' ');
        column = kIndent;
      }
      if (column > kIndent) {
        line += ' ';
        ++column;
      }
      line += word;
      column += word.size();
      rest = space == std::string_view::npos ? std::string_view{} : rest.substr(space + 1);
    }
    text += line + "\n";
  }
  text +=
      "\nEvery command accepts --json (one JSON object on stdout). Exit codes: 0 success, 1 "
      "failure "
      "at\nrun time (bad file, numerical failure), 2 usage error (unknown option, bad value).\n";
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  // paper draws figures with QCustomPlot, and lab grade --report lays out PDFs (fonts): they
  // alone get a QApplication, on the offscreen platform unless one is set, so that they run on
  // a server; the others stay GUI-free.
  const bool paper = argc > 1 && std::string(argv[1]) == "paper";
  const bool reports =
      argc > 1 && std::string(argv[1]) == "lab" &&
      std::any_of(argv + 2, argv + argc, [](const char* a) {
        return std::string_view(a) == "--report" || std::string_view(a).rfind("--report=", 0) == 0;
      });
  if (paper || reports) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    return (paper ? airmotor::cli::runPaper : airmotor::cli::runLab)({argv + 2, argv + argc},
                                                                     std::cout, std::cerr);
  }
  QCoreApplication app(argc, argv);
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    std::cerr << usage();
    return airmotor::cli::kUsage;
  }
  const std::string command = args.front();
  args.erase(args.begin());
  if (command == "--help" || command == "-h" || command == "help") {
    std::cout << usage();
    return airmotor::cli::kSuccess;
  }
  for (const Command& c : kCommands)
    if (command == c.name) return c.run(args, std::cout, std::cerr);
  std::cerr << "airmotor: unknown command '" << command << "' (airmotor --help lists them)\n";
  return airmotor::cli::kUsage;
}
