#include "dialogs/csv_import_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileInfo>
#include <QFontDatabase>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QVBoxLayout>
#include <algorithm>

namespace airmotor {
namespace {

QListWidget* columnList(const CsvHeader& header) {
  auto* list = new QListWidget;
  for (const std::string& c : header.columns) {
    auto* item = new QListWidgetItem(QString::fromStdString(c), list);
    item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsUserCheckable);
    item->setCheckState(Qt::Unchecked);
  }
  list->setMaximumHeight(list->fontMetrics().lineSpacing() * 7);  // in the user's font
  return list;
}

std::vector<std::string> checked(const QListWidget* list) {
  std::vector<std::string> names;
  for (int i = 0; i < list->count(); ++i)
    if (list->item(i)->checkState() == Qt::Checked)
      names.push_back(list->item(i)->text().toStdString());
  return names;
}

void check(QListWidget* list, const std::vector<std::string>& names) {
  for (int i = 0; i < list->count(); ++i) {
    const bool on =
        std::find(names.begin(), names.end(), list->item(i)->text().toStdString()) != names.end();
    list->item(i)->setCheckState(on ? Qt::Checked : Qt::Unchecked);
  }
}

QString fileHead(const QString& path, int lines) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly | QIODevice::Text)) return {};
  QStringList head;
  while (head.size() < lines && !file.atEnd())
    head << QString::fromUtf8(file.readLine()).trimmed();
  return head.join(QLatin1Char('\n'));
}

}  // namespace

CsvImportDialog::CsvImportDialog(const QString& path, const CsvHeader& header, QWidget* parent)
    : QDialog(parent),
      header_(header),
      time_(new QComboBox),
      inputs_(columnList(header)),
      outputs_(columnList(header)),
      ts_(new QDoubleSpinBox),
      resample_(new QCheckBox(tr("Resample to a regular grid (linear interpolation)"))),
      problem_(new QLabel),
      head_(new QPlainTextEdit) {
  setWindowTitle(tr("Open data: %1").arg(QFileInfo(path).fileName()));
  time_->addItem(tr("(none: regular samples)"), QString());
  for (const std::string& c : header.columns)
    time_->addItem(QString::fromStdString(c), QString::fromStdString(c));
  ts_->setRange(0, 1e5);
  ts_->setDecimals(6);
  ts_->setSuffix(tr(" s"));
  ts_->setSpecialValueText(tr("from the file"));
  resample_->setToolTip(
      tr("Real loggers jitter: accept an irregular time column by interpolating "
         "it onto a regular grid at the median step (or the sample time given)."));
  time_->setToolTip(tr("The column holding the time in seconds, or none for regular samples"));
  ts_->setToolTip(tr("Sample time in seconds; 0 takes it from the time column"));
  inputs_->setToolTip(tr("The columns to use as inputs u (check one or more)"));
  outputs_->setToolTip(tr("The columns to use as outputs y (check one or more)"));
  problem_->setStyleSheet(QStringLiteral("color: #b00020"));
  problem_->setWordWrap(true);
  head_->setReadOnly(true);
  head_->setPlainText(fileHead(path, 12));
  head_->setLineWrapMode(QPlainTextEdit::NoWrap);
  head_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  head_->setMaximumHeight(head_->fontMetrics().lineSpacing() * 10);

  auto* form = new QFormLayout;
  form->addRow(tr("Time column"), time_);
  form->addRow(tr("Sample time"), ts_);
  form->addRow(tr("Inputs"), inputs_);
  form->addRow(tr("Outputs"), outputs_);
  form->addRow(QString(), resample_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Open | QDialogButtonBox::Cancel);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);

  auto* layout = new QVBoxLayout(this);
  layout->addWidget(new QLabel(tr("First lines of %1:").arg(QDir::toNativeSeparators(path))));
  layout->addWidget(head_);
  layout->addLayout(form);
  layout->addWidget(problem_);
  layout->addWidget(buttons);

  setOptions(guessColumns(header));
  connect(time_, &QComboBox::currentIndexChanged, this, &CsvImportDialog::updateState);
  connect(inputs_, &QListWidget::itemChanged, this, &CsvImportDialog::updateState);
  connect(outputs_, &QListWidget::itemChanged, this, &CsvImportDialog::updateState);
  updateState();
}

CsvReadOptions CsvImportDialog::options() const {
  CsvReadOptions o;
  o.timeColumn = time_->currentData().toString().toStdString();
  o.inputColumns = checked(inputs_);
  o.outputColumns = checked(outputs_);
  o.ts = ts_->value();
  o.resample = resample_->isChecked() ? Resampling::Linear : Resampling::Off;
  return o;
}

void CsvImportDialog::setOptions(const CsvReadOptions& o) {
  const int t = time_->findData(QString::fromStdString(o.timeColumn));
  time_->setCurrentIndex(t >= 0 ? t : 0);
  check(inputs_, o.inputColumns);
  check(outputs_, o.outputColumns);
  ts_->setValue(o.ts);
  resample_->setChecked(o.resample != Resampling::Off);
  updateState();
}

void CsvImportDialog::updateState() {
  const CsvReadOptions o = options();
  QString problem;
  if (o.inputColumns.empty() && o.outputColumns.empty())
    problem = tr("Choose at least one input or output column.");
  for (const std::string& name : o.inputColumns) {
    if (std::find(o.outputColumns.begin(), o.outputColumns.end(), name) != o.outputColumns.end())
      problem = tr("Column '%1' cannot be both an input and an output.")
                    .arg(QString::fromStdString(name));
    if (name == o.timeColumn)
      problem = tr("Column '%1' is the time column.").arg(QString::fromStdString(name));
  }
  for (const std::string& name : o.outputColumns)
    if (name == o.timeColumn)
      problem = tr("Column '%1' is the time column.").arg(QString::fromStdString(name));
  const bool hasTs = header_.metadata.count("ts") > 0;
  if (o.timeColumn.empty() && !hasTs && o.ts <= 0)
    problem = tr("Without a time column, give the sample time (the file has no '# ts=' line).");
  problem_->setText(problem);
  problem_->setVisible(!problem.isEmpty());
  if (auto* box = findChild<QDialogButtonBox*>())
    box->button(QDialogButtonBox::Open)->setEnabled(problem.isEmpty());
}

}  // namespace airmotor
