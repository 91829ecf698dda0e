// The Training dock's list of trained models: entries as training and the structure search add
// them, renaming, removing and saving (TrainingDock's model-list functions).
#include <QFileDialog>
#include <QListWidget>
#include <QMessageBox>
#include <QPushButton>

#include "docks/training_dock.h"
#include "io/mimo_json.h"
#include "io/model_json.h"
#include "validate/metrics.h"

namespace airmotor {

TrainingDock::TrainedModel TrainingDock::entryOf(std::shared_ptr<const Model> model,
                                                 const TrainingSummary& summary,
                                                 const RecordSet& test, const ModelData& data,
                                                 const QString& name) const {
  TrainedModel entry;
  entry.model = std::move(model);
  entry.summary = summary;
  entry.data = data;
  entry.testMse =
      predictionMse(test, predictRecordsOsa(*entry.model, test), entry.model->structure().maxLag());
  entry.name = !name.isEmpty() ? name
                               : tr("%1 %2 #%3")
                                     .arg(QString::fromUtf8(entry.model->type().c_str()), dataName_)
                                     .arg(models_.size() + 1);
  return entry;
}

void TrainingDock::addFittedModel(std::unique_ptr<Model> model, const TrainingSummary& summary,
                                  const RecordSplit& parts, const QString& name) {
  Q_ASSERT(model);
  addModel(entryOf(std::shared_ptr<const Model>(std::move(model)), summary, parts.test,
                   modelDataOf(parts.estimation, !more_.empty()), name));
}

void TrainingDock::appendModel(TrainedModel entry) {
  models_.push_back(std::move(entry));
  auto* item = new QListWidgetItem(models_.back().name, list_);
  item->setFlags(item->flags() | Qt::ItemIsEditable);
  list_->setCurrentItem(item);
}

void TrainingDock::addModel(TrainedModel entry) {
  appendModel(std::move(entry));
  updateControls();
  emit modelAdded(int(models_.size()) - 1);
}

void TrainingDock::clearModels() {
  models_.clear();
  list_->clear();
  updateControls();
}

QString TrainingDock::saveModel(int index, const QString& path) const {
  if (index < 0 || index >= int(models_.size())) return tr("No such model.");
  const TrainedModel& m = models_[std::size_t(index)];
  const Status s = m.mimo ? writeMimoModelJson(path, *m.mimo, m.memberTraining, &m.data)
                          : writeModelJson(path, *m.model, m.summary, &m.data);
  return s ? QString() : QString::fromStdString(s.message());
}

bool TrainingDock::renameModel(int index, const QString& name) {
  if (index < 0 || index >= int(models_.size())) return false;
  const QString wanted = name.trimmed();
  const QString old = models_[std::size_t(index)].name;
  if (wanted == old) return true;
  if (wanted.isEmpty()) {
    status_->setText(tr("A model needs a name; it stays \"%1\".").arg(old));
    return false;
  }
  for (const TrainedModel& m : models_) {
    if (m.name == wanted) {
      status_->setText(
          tr("Another model is called \"%1\"; \"%2\" keeps its name.").arg(wanted, old));
      return false;
    }
  }
  models_[std::size_t(index)].name = wanted;
  {
    const QSignalBlocker block(list_);
    list_->item(index)->setText(wanted);
  }
  emit modelRenamed(old, wanted);
  return true;
}

bool TrainingDock::removeModel(int index) {
  if (index < 0 || index >= int(models_.size())) return false;
  const QString name = models_[std::size_t(index)].name;
  models_.erase(models_.begin() + index);
  delete list_->takeItem(index);
  updateControls();
  emit modelRemoved(name);
  return true;
}

void TrainingDock::deleteSelected() {
  removeModel(list_->currentRow());
}

void TrainingDock::saveSelected() {
  const int row = list_->currentRow();
  if (row < 0) return;
  const QString path = QFileDialog::getSaveFileName(
      this, tr("Save model"), models_[std::size_t(row)].name + QStringLiteral(".json"),
      tr("Models (*.json)"));
  if (path.isEmpty()) return;
  if (const QString error = saveModel(row, path); !error.isEmpty())
    QMessageBox::warning(this, tr("Save failed"), error);
}

}  // namespace airmotor
