#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace airmotor::cli {

/// Exit codes of every command (DESIGN.md section 6).
enum ExitCode : int { kSuccess = 0, kFailure = 1, kUsage = 2 };

/// `airmotor excite`: writes an excitation signal as CSV. `arguments` are those after the
/// command name. Results go to `out` (one JSON object with --json), errors to `err` as one line.
int runExcite(const std::vector<std::string>& arguments, std::ostream& out, std::ostream& err);
/// The usage text of `airmotor excite`.
std::string exciteUsage();

/// `airmotor acquire`: runs an excitation through a plant, recording t,u,y as it goes.
int runAcquire(const std::vector<std::string>& arguments, std::ostream& out, std::ostream& err);
std::string acquireUsage();

/// `airmotor train`: fits a NARX model (MLP, Elman, ARX) and writes it as JSON.
int runTrain(const std::vector<std::string>& arguments, std::ostream& out, std::ostream& err);
std::string trainUsage();

/// `airmotor search`: a structure search (lags, hidden sizes) scored on a hold-out's free run.
int runSearch(const std::vector<std::string>& arguments, std::ostream& out, std::ostream& err);
std::string searchUsage();

/// `airmotor validate`: OSA/MPO metrics and the five correlation tests of a saved model.
int runValidate(const std::vector<std::string>& arguments, std::ostream& out, std::ostream& err);
std::string validateUsage();

/// `airmotor control`: a PI step response around the simulator or a model, with its metrics.
int runControl(const std::vector<std::string>& arguments, std::ostream& out, std::ostream& err);
std::string controlUsage();

/// `airmotor tune-schedule`: a PI tuned per region, written as a gain schedule (issue 25).
int runTuneSchedule(const std::vector<std::string>& arguments, std::ostream& out,
                    std::ostream& err);
std::string tuneScheduleUsage();

/// `airmotor lab`: lab exercises, `lab new` (a student's project and plant) and `lab grade`.
int runLab(const std::vector<std::string>& arguments, std::ostream& out, std::ostream& err);
std::string labUsage();

/// `airmotor export`: an ANFIS model as a .fis file.
int runExport(const std::vector<std::string>& arguments, std::ostream& out, std::ostream& err);
std::string exportUsage();
/// `airmotor export --data FILE --mat OUT.mat`: a data set (CSV or .mat) as a MATLAB .mat file;
/// runExport hands over to it when --data is among the arguments.
int runExportData(const std::vector<std::string>& arguments, std::ostream& out, std::ostream& err);
std::string exportDataUsage();

/// `airmotor salvage`: whatever a damaged project still holds, saved as a new project.
int runSalvage(const std::vector<std::string>& arguments, std::ostream& out, std::ostream& err);
std::string salvageUsage();

/// `airmotor paper`: the study end to end (data, three models, validation, PI, report) into
/// --out DIR. Needs a QApplication (its figures are QCustomPlot widgets); main() creates one for
/// this command only, with QT_QPA_PLATFORM defaulting to offscreen.
int runPaper(const std::vector<std::string>& arguments, std::ostream& out, std::ostream& err);
std::string paperUsage();

}  // namespace airmotor::cli
