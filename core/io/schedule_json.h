#pragma once
// The gain schedule file (issue 25; docs/formats.md "Gain schedule files"): what `airmotor
// tune-schedule` writes and `airmotor control --schedule` and the Control dock read.

#include <QByteArray>
#include <QString>
#include <string>

#include "common/result.h"
#include "control/gain_schedule.h"

namespace airmotor {

/// A schedule with what it was tuned on (kept in the file, shown to the user).
struct ScheduleFile {
  GainSchedule schedule;
  std::string plant;       ///< what it was tuned on ("sim", a model file), may be empty
  std::string inputUnit;   ///< of the gains' numerator and the ranges, may be empty
  std::string outputUnit;  ///< of `at`, `up_to` and the hysteresis, may be empty
  double ts = 0.0;         ///< s, the sample time the gains were tuned at; 0 = not recorded
  std::vector<std::string> tuning;  ///< per point: how its gains were found (may be empty)
};

/// Reads the file's text; errors name the file, the line for bad JSON, and the field
/// ("FILE: points[1].kp: must be a number").
Result<ScheduleFile> scheduleFromJson(const QByteArray& json, const std::string& fileName);
Result<ScheduleFile> readScheduleFile(const QString& path);
QByteArray scheduleToJson(const ScheduleFile& file);

}  // namespace airmotor
