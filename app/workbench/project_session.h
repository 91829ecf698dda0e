#pragma once

#include "io/project_store.h"

namespace airmotor {

class MainWindow;
class ValidationDock;

/// What the workbench keeps in a project file (docs/formats.md, "Project"), taken from the
/// window and its docks: the data sets, the trained models with their training history, the
/// Control dock's settings and runs, the Hardware panels' URI and rig profile, the last
/// validation's results (JSON as `airmotor validate
/// --json` prints them), the dock layout and which data set is on display. Documents kept from
/// the opened file (MainWindow::keptDocuments) go back in unless this session replaced them.
ProjectContents collectProject(const MainWindow& window);

/// Puts a project's contents into the window: replaces its data sets, models and control runs,
/// applies the control settings and the dock layout, and shows the current data set. Returns
/// the messages of what could not be restored (the records readProject left out, a model that
/// does not parse); the rest is restored regardless.
QStringList applyProject(MainWindow& window, const ProjectContents& contents);
/// The validation results the Validation dock shows, as project documents (one per model, with
/// the data set, estimation share and lags they were made with).
std::vector<ProjectDocument> validationDocuments(const ValidationDock& validation);
/// Shows again the kept validation results (MainWindow::keptDocuments) made on the data set on
/// display: validated anew with their settings. False when there are none (or it cannot start).
bool restoreValidations(MainWindow& window);

}  // namespace airmotor
