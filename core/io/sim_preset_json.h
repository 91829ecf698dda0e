#pragma once

#include <QByteArray>
#include <QString>
#include <string>

#include "common/result.h"
#include "plant/air_motor.h"

namespace airmotor {

// Simulator preset files ("rig preset" JSON for the built-in air motor; docs/formats.md):
//   {"format": "airmotor-rig", "version": 1, "kind": "simulator", "name": ..., "description": ...,
//    "ts": S, "excitation": {"min": A, "max": B}, "speed_region": {"from": F, "to": T},
//    "parameters": {"motor.displacement": ..., ...}}
// Parameters use the keys of plant/air_motor_fields.h; a parameter left out keeps the default
// rig's value.

/// The preset as JSON text (indented, every parameter written).
QByteArray simPresetToJson(const SimPreset& preset);

/// Parses a preset; `fileName` is used in messages. Fails naming the file and the line (for
/// JSON syntax) or the field (wrong type, unknown parameter, value out of range).
Result<SimPreset> simPresetFromJson(const QByteArray& json, const std::string& fileName);

Result<SimPreset> readSimPreset(const QString& path);
/// Writes atomically (temporary file, then rename).
Status writeSimPreset(const QString& path, const SimPreset& preset);

}  // namespace airmotor
