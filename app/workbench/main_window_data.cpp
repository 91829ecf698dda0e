#include "workbench/main_window.h"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QMessageBox>
#include <QStackedWidget>
#include <QStatusBar>
#include <algorithm>

#include "dialogs/csv_import_dialog.h"
#include "docks/anfis_dock.h"
#include "docks/data_board.h"
#include "docks/training_dock.h"
#include "docks/validation_dock.h"
#include "io/csv.h"
#include "io/mat_file.h"
#include "plot/time_series_plot.h"
#include "settings/preference.h"
#include "workbench/project_session.h"

// The data sets of the window: opening files, the one on display, the data board's roles and
// names (issue 23, item 2), saving one.

namespace airmotor {
namespace {

const Preference<QString> kDataDir{QStringLiteral("MainWindow/dataDirectory")};

QString describe(const TimeSeries& s) {
  auto names = [](const std::vector<Channel>& channels) {
    QStringList list;
    for (const Channel& c : channels)
      list << channelLabel(c);
    return list.isEmpty() ? QObject::tr("none") : list.join(QStringLiteral(", "));
  };
  return MainWindow::tr("%1 samples, Ts %2 s, %3 s long; inputs: %4; outputs: %5")
      .arg(s.size())
      .arg(s.ts())
      .arg(double(s.size()) * s.ts())
      .arg(names(s.inputs()), names(s.outputs()));
}

}  // namespace

void MainWindow::openDataInteractively() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Open data"), kDataDir.get(),
                                                    tr("Data (*.csv *.txt *.mat);;All files (*)"));
  if (path.isEmpty()) return;
  kDataDir.set(QFileInfo(path).absolutePath());
  openDataFile(path);
}

void MainWindow::openDataFile(const QString& path) {
  Result<CsvHeader> header = isMatPath(path) ? readMatHeader(path) : readCsvHeader(path);
  if (!header) {
    emit loadFailed(QString::fromStdString(header.message()));
    QMessageBox::warning(this, tr("Cannot open data"), QString::fromStdString(header.message()));
    return;
  }
  CsvImportDialog dialog(path, *header, this);
  if (dialog.exec() != QDialog::Accepted) return;
  loadData(path, dialog.options());
}

void MainWindow::loadData(const QString& path, const CsvReadOptions& options) {
  loader_.stopAndWait();  // a file still being read is opened first
  loadingPath_ = path;
  dataInfo_->setText(tr("Reading %1...").arg(QDir::toNativeSeparators(path)));
  startTask(
      loader_,
      [path, options] { return isMatPath(path) ? readMat(path, options) : readCsv(path, options); },
      [this](Result<TimeSeries>&& read) { finishLoad(std::move(read)); });
}

void MainWindow::finishLoad(Result<TimeSeries> result) {
  if (!result) {
    const QString message = QString::fromStdString(result.message());
    dataInfo_->setText(tr("Could not read %1").arg(QFileInfo(loadingPath_).fileName()));
    emit loadFailed(message);
    auto* box = new QMessageBox(QMessageBox::Warning, tr("Cannot open data"), message,
                                QMessageBox::Ok, this);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
    return;
  }
  showDataSet(std::move(result).value(), QFileInfo(loadingPath_).fileName());
  emit dataLoaded(loadingPath_);
}

void MainWindow::showDataSet(TimeSeries data, const QString& name) {
  const std::string key = name.toStdString();
  auto same = std::find_if(dataSets_.begin(), dataSets_.end(),
                           [&key](const ProjectSeries& s) { return s.name == key; });
  if (same == dataSets_.end()) {
    dataSets_.push_back({key, data, true});
  } else {
    same->data = data;
  }
  setModified(true);
  showCurrent({key, std::move(data), true});
}

void MainWindow::showCurrent(const ProjectSeries& series) {
  const QString name = QString::fromStdString(series.name);
  data_ = series.data;
  dataName_ = name;
  plot_->setSeries(data_, name);
  centre_->setCurrentWidget(plot_);
  dataInfo_->setText(QStringLiteral("%1: %2").arg(name, describe(data_)));
  updateTitle();
  saveData_->setEnabled(true);
  training_->setData(data_, name);
  validation_->setData(data_, name);
  anfis_->setData(data_, training_->split());
  refreshBoard();
}

void MainWindow::refreshBoard() {
  std::vector<DataBoard::Row> rows;
  const auto labels = [](const std::vector<Channel>& channels) {
    QStringList list;
    for (const Channel& c : channels)
      list << channelLabel(c);
    return list.join(QStringLiteral(", "));
  };
  for (const ProjectSeries& s : dataSets_)
    rows.push_back({QString::fromStdString(s.name), static_cast<long long>(s.data.size()),
                    s.data.ts(), labels(s.data.inputs()), labels(s.data.outputs()), s.complete});
  board_->setRows(std::move(rows), dataName_, training_->testDataName(),
                  training_->moreDataNames());
}

bool MainWindow::setMoreDataSet(const QString& name, bool on) {
  QStringList names = training_->moreDataNames();
  names.removeAll(name);
  if (on) names << name;
  if (on && training_->testDataName() == name) training_->clearTestFile();  // one role each
  const bool ok = setMoreDataSets(names);
  if (!ok) statusBar()->showMessage(training_->statusText(), 10000);
  if (ok) setModified(true);
  refreshBoard();
  return ok;
}

bool MainWindow::setMoreDataSets(const QStringList& names) {
  std::vector<std::pair<QString, TimeSeries>> more;
  bool all = true;
  for (const QString& name : names) {
    const std::string key = name.toStdString();
    const auto it = std::find_if(dataSets_.begin(), dataSets_.end(),
                                 [&key](const ProjectSeries& s) { return s.name == key; });
    if (it == dataSets_.end() || name == dataName_) {
      all = false;
      continue;
    }
    more.emplace_back(name, it->data);
  }
  if (!training_->setMoreData(more)) return false;
  refreshBoard();
  return all;
}

bool MainWindow::showDataSetNamed(const QString& name) {
  const std::string key = name.toStdString();
  const auto it = std::find_if(dataSets_.begin(), dataSets_.end(),
                               [&key](const ProjectSeries& s) { return s.name == key; });
  if (it == dataSets_.end()) return false;
  if (training_->testDataName() == name) training_->clearTestFile();  // one role each
  // The results shown keep the data set they were made on (in the kept documents, as a save
  // would write them); those kept for this one come back, validated anew (issue 23, item 2).
  for (ProjectDocument& d : validationDocuments(*validation_)) {
    const auto same = std::find_if(
        keptDocuments_.begin(), keptDocuments_.end(),
        [&d](const ProjectDocument& k) { return k.kind == d.kind && k.name == d.name; });
    if (same != keptDocuments_.end())
      *same = std::move(d);
    else
      keptDocuments_.push_back(std::move(d));
  }
  showCurrent(*it);
  if (!validation_->isRunning()) restoreValidations(*this);
  return true;
}

bool MainWindow::setTestDataSet(const QString& name) {
  if (name.isEmpty()) {
    if (!training_->testDataName().isEmpty()) training_->clearTestFile();
    refreshBoard();
    return true;
  }
  const std::string key = name.toStdString();
  const auto it = std::find_if(dataSets_.begin(), dataSets_.end(),
                               [&key](const ProjectSeries& s) { return s.name == key; });
  if (training_->moreDataNames().contains(name)) {  // one role each
    QStringList more = training_->moreDataNames();
    more.removeAll(name);
    setMoreDataSets(more);
  }
  bool ok = it != dataSets_.end() && name != dataName_ && training_->setTestData(it->data, name);
  if (!ok && it != dataSets_.end())
    statusBar()->showMessage(name == dataName_
                                 ? tr("%1 estimates; choose another data set to test on.").arg(name)
                                 : training_->statusText(),
                             10000);
  if (ok) setModified(true);
  refreshBoard();
  return ok;
}

bool MainWindow::renameDataSet(const QString& from, const QString& to) {
  const std::string oldKey = from.toStdString(), newKey = to.trimmed().toStdString();
  const auto named = [this](const std::string& key) {
    return std::find_if(dataSets_.begin(), dataSets_.end(),
                        [&key](const ProjectSeries& s) { return s.name == key; });
  };
  const auto it = named(oldKey);
  QString refusal;
  if (it == dataSets_.end())
    refusal = tr("There is no data set %1.").arg(from);
  else if (newKey.empty())
    refusal = tr("A data set needs a name.");
  else if (newKey != oldKey && named(newKey) != dataSets_.end())
    refusal = tr("There is already a data set %1.").arg(to.trimmed());
  if (!refusal.isEmpty()) {
    statusBar()->showMessage(refusal, 10000);
    refreshBoard();  // the old name back in the board
    return false;
  }
  const QString name = QString::fromStdString(newKey);
  it->name = newKey;
  // The validation results kept with the project name the data set they were made on.
  for (ProjectDocument& d : keptDocuments_) {
    if (d.kind != "validation") continue;
    QJsonObject o = QJsonDocument::fromJson(d.json).object();
    if (o.value(QStringLiteral("data")).toString() != from) continue;
    o.insert(QStringLiteral("data"), name);
    d.json = QJsonDocument(o).toJson(QJsonDocument::Compact);
  }
  if (training_->testDataName() == from) training_->setTestData(it->data, name);
  if (QStringList more = training_->moreDataNames(); more.contains(from)) {
    for (QString& n : more)
      if (n == from) n = name;
    setMoreDataSets(more);
  }
  if (dataName_ == from) {
    dataName_ = name;
    plot_->setSeries(data_, name);
    dataInfo_->setText(QStringLiteral("%1: %2").arg(name, describe(data_)));
    training_->setData(data_, name);
    validation_->setData(data_, name);
    updateTitle();
  }
  setModified(true);
  refreshBoard();
  statusBar()->showMessage(tr("Renamed %1 to %2.").arg(from, name), 10000);
  return true;
}

void MainWindow::saveDataInteractively() {
  QString filter;
  QString path = QFileDialog::getSaveFileName(
      this, tr("Save data"), QDir(kDataDir.get()).filePath(QFileInfo(dataName_).completeBaseName()),
      tr("CSV data (*.csv);;MATLAB data (*.mat)"), &filter);
  if (path.isEmpty()) return;
  if (QFileInfo(path).suffix().isEmpty())
    path +=
        filter.contains(QLatin1String("*.mat")) ? QStringLiteral(".mat") : QStringLiteral(".csv");
  if (Status s = isMatPath(path) ? writeMat(path, data_) : writeCsv(path, data_); !s) {
    QMessageBox::warning(this, tr("Save failed"), QString::fromStdString(s.message()));
    return;
  }
  statusBar()->showMessage(tr("Saved %1").arg(QDir::toNativeSeparators(path)), 10000);
}

void MainWindow::setDataSets(std::vector<ProjectSeries> dataSets, const QString& current) {
  dataSets_ = std::move(dataSets);
  const auto it = std::find_if(dataSets_.begin(), dataSets_.end(), [&current](const auto& s) {
    return s.name == current.toStdString();
  });
  if (it != dataSets_.end()) {
    showCurrent(*it);
  } else if (!dataSets_.empty()) {
    showCurrent(dataSets_.front());
  } else {
    data_ = TimeSeries();
    dataName_.clear();
    centre_->setCurrentIndex(0);
    dataInfo_->setText(tr("No data set"));
    saveData_->setEnabled(false);
    updateTitle();
  }
  // The estimation group and a test data set the project no longer has are dropped.
  setMoreDataSets(training_->moreDataNames());
  const std::string test = training_->testDataName().toStdString();
  if (!test.empty() && std::none_of(dataSets_.begin(), dataSets_.end(),
                                    [&test](const auto& s) { return s.name == test; }))
    training_->clearTestFile();
  refreshBoard();
}

}  // namespace airmotor
