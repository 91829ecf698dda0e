#pragma once
// The malformed files of ../shared/repro (issue 17, item 3; their README says what each did
// before), one row each, for the command-line test (tests/cli/test_cli_repro.cpp) and the
// workbench's (tests/app/test_repro_files.cpp). Every file must be refused with exit code 1
// and a message naming the file and the field, quickly and without a large allocation; the
// exceptions are said in their rows.

#include <QString>

namespace airmotor::test {

/// Built with AddressSanitizer: its shadow memory and instrumented code raise the resident size
/// and the time a case takes, so the bounds the repro tests check are looser there.
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif

/// How a repro file is run through the command line (the command its README line names).
enum class ReproRun {
  Validate,        ///< validate --model FILE --data RECORD.csv
  ValidateData,    ///< validate --model ARX.json --data FILE
  Control,         ///< control --plant FILE --kp -1 --ki -2 --setpoint 200 --duration 10
  ControlFis,      ///< the same with --ts 0.055 (a .fis records no sample time)
  ControlSim,      ///< control --plant sim:FILE ...
  ExportC,         ///< export --model FILE --c OUT.h
  ExportMat,       ///< export --data FILE --mat OUT.mat
  AcquireSim,      ///< acquire --plant sim:FILE --signal prbs --ts 0.055 --duration 10
  AcquireRig,      ///< acquire --backend modbus-tcp://127.0.0.1:1 --rig FILE ...
  AcquireProject,  ///< acquire --plant sim:low ... --out COPY (a copy of the project)
};

/// Where the workbench reads a repro file: a model (Control dock's Load model), a data file
/// (File > Open data), a project (File > Open project), a simulator preset (Acquisition dock's
/// plant list), a rig profile (Hardware panel).
enum class ReproLoad { Model, Data, Project, Preset, Rig };

struct ReproCase {
  const char* file;   ///< in ../shared/repro
  ReproRun run;       ///< on the command line
  ReproLoad load;     ///< in the workbench
  int exitCode;       ///< of the command
  const char* field;  ///< what the message names besides the file ("" when it says nothing)
};

inline constexpr ReproCase kReproCases[] = {
    {"model_elman_hidden_100000.json", ReproRun::Validate, ReproLoad::Model, 1, "'network.hidden'"},
    {"model_mlp_ny_2000000000.json", ReproRun::Validate, ReproLoad::Model, 1, "'structure.ny'"},
    {"model_arx_nk_2147483647_segv.json", ReproRun::Control, ReproLoad::Model, 1, "'structure.nk'"},
    {"model_arx_nk_2000000000_runaway.json", ReproRun::Control, ReproLoad::Model, 1,
     "'structure.nk'"},
    {"fis_lag_2147483647_segv.fis", ReproRun::ControlFis, ReproLoad::Model, 1,
     "Name 'u(k-2147483647)'"},
    {"fis_lag_2000000000_hang_oom.fis", ReproRun::ControlFis, ReproLoad::Model, 1,
     "Name 'u(k-2000000000)'"},
    {"model_crash_1_17.json", ReproRun::ExportC, ReproLoad::Model, 1, "'network.hidden'"},
    {"model_crash_1_151.json", ReproRun::Validate, ReproLoad::Model, 1, "'structure.nu'"},
    {"model_hang_1_174.json", ReproRun::Control, ReproLoad::Model, 1, "'structure.nk'"},
    {"model_crash_1_326.json", ReproRun::Control, ReproLoad::Model, 1, "'structure.ny'"},
    {"model_crash_1_476.json", ReproRun::ExportC, ReproLoad::Model, 1, "'network.hidden'"},
    {"model_crash_1_485.json", ReproRun::Validate, ReproLoad::Model, 1, "'network.hidden'"},
    {"mat_crash_1_363.mat", ReproRun::ValidateData, ReproLoad::Data, 1, "MATLAB 7.3 (HDF5)"},
    {"model_crash_1_1162.json", ReproRun::Control, ReproLoad::Model, 1, "'structure.nk'"},
    {"model_crash_1_1335.json", ReproRun::Control, ReproLoad::Model, 1, "'data.ts'"},
    {"model_crash_1_1345.json", ReproRun::Validate, ReproLoad::Model, 1, "'structure.nu'"},
    {"model_crash_1_1419.json", ReproRun::Control, ReproLoad::Model, 1, "'structure.nk'"},
    {"model_crash_1_1553.json", ReproRun::Control, ReproLoad::Model, 1, "'structure.nk'"},
    {"model_hang_1_1647.json", ReproRun::Control, ReproLoad::Model, 1, "'structure.nk'"},
    {"model_crash_1_1738.json", ReproRun::Control, ReproLoad::Model, 1, "'data.ts'"},
    {"model_crash_1_1762.json", ReproRun::Control, ReproLoad::Model, 1, "'data.ts'"},
    {"model_crash_1_1913.json", ReproRun::Validate, ReproLoad::Model, 1, "'structure.nk'"},
    {"model_hang_1_1919.json", ReproRun::Validate, ReproLoad::Model, 1, "'structure.ny'"},
    {"mat_hang_1_1422.mat", ReproRun::ExportMat, ReproLoad::Data, 1, "MATLAB 7.3 (HDF5)"},
    {"project_chunk_rows_2e61_gui_abort.airmotor", ReproRun::AcquireProject, ReproLoad::Project, 1,
     "'rows' says 2305843009213693952"},
    // The command appends a data set and leaves the models alone, so it goes on (exit 0); the
    // workbench names the model it cannot read.
    {"project_elman_model_hidden_100000_gui_abort.airmotor", ReproRun::AcquireProject,
     ReproLoad::Project, 0, "'network.hidden'"},
    // A version 1 file has no checksums: its changed samples cannot be told from right ones,
    // so it opens (exit 0) as before. The same damage to a file written since (schema version
    // 2) is refused: TestProjectStore::aDamagedChunkFailsItsChecksum.
    {"project_bitflips_in_samples_opens_silently.airmotor", ReproRun::AcquireProject,
     ReproLoad::Project, 0, ""},
    {"mat_hang_1_1963.mat", ReproRun::ExportMat, ReproLoad::Data, 1, "its name says 3229896704"},
    {"model_mlp_nk_2147483647_validate_segv.json", ReproRun::Validate, ReproLoad::Model, 1,
     "'structure.nk'"},
    {"mat_hang_1_1992.mat", ReproRun::ValidateData, ReproLoad::Data, 1, "MATLAB 7.3 (HDF5)"},
    {"rig_crash_1_1038.json", ReproRun::AcquireRig, ReproLoad::Rig, 1, "ts must be"},
    {"sim_crash_1_61.json", ReproRun::ControlSim, ReproLoad::Preset, 1, "'ts'"},
    {"sim_hang_1_460.json", ReproRun::AcquireSim, ReproLoad::Preset, 1, "integration.maxStep"},
    {"sim_crash_1_583.json", ReproRun::ControlSim, ReproLoad::Preset, 1, "'ts'"},
    {"sim_crash_1_894.json", ReproRun::ControlSim, ReproLoad::Preset, 1, "'ts'"},
    {"sim_hang_1_1038.json", ReproRun::AcquireSim, ReproLoad::Preset, 1, "integration.maxStep"},
    {"sim_hang_1_1408.json", ReproRun::AcquireSim, ReproLoad::Preset, 1, "integration.maxStep"},
    {"fis_numinputs_1e9_badalloc_under_6GB.fis", ReproRun::ControlFis, ReproLoad::Model, 1,
     "NumInputs"},
    {"sim_hang_1_1483.json", ReproRun::AcquireSim, ReproLoad::Preset, 1, "integration.maxStep"},
};

/// The folder of the repro files: ../shared/repro beside the source tree.
inline QString reproFile(const char* name) {
  return QStringLiteral(AIRMOTOR_SHARED_REPRO "/") + QLatin1String(name);
}

}  // namespace airmotor::test
