// A control run as a project keeps it (docs/formats.md, "Projects"): its samples as a series with
// the channels r, u, u_unsat (inputs) and y (output), its settings, end, step metrics and live
// changes as metadata text. The project session saves and restores runs with it; the Control
// dock streams a running run into the project file with the same layout.
#pragma once

#include <string>

#include "common/result.h"
#include "docks/control_run_history.h"
#include "io/project_store.h"
#include "plant/plant.h"

namespace airmotor {

/// The finished run `run` as the project's series "run INDEX+1" (complete).
Result<ProjectSeries> runToSeries(const ControlRunRecord& run, int index);

/// A run read back from a project. A series whose run never reported its end (the workbench
/// stopped while the run was being streamed into the project) gets its step metrics computed
/// from its samples and, when it is marked incomplete, ends as failed with a message saying so.
ControlRunRecord runFromSeries(const ProjectSeries& s);

/// The layout of `run` streamed into a project as it runs: no samples yet, the channels r, u,
/// u_unsat, y (rows are appended in that order), the settings known at its start and the
/// plant's actuator as metadata; its end, metrics and changes come with the next save.
Result<TimeSeries> runStreamLayout(const ControlRunRecord& run, const Plant& plant);

}  // namespace airmotor
