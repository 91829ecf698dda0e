# airmotor_io: file formats and devices. Core plus QtCore; no widgets.
add_library(airmotor_io STATIC
  # CSV data files: the public API is csv.h; csv_text.h and the other csv_*.h are internal.
  csv.h
  atomic_file.h
  json_text.h
  csv_text.h csv_text.cpp
  exercise.h exercise.cpp
  lab_checks.h lab_checks.cpp
  csv_head.h csv_head.cpp
  csv_columns.h csv_columns.cpp
  csv_rows.h csv_rows.cpp
  csv_timing.h csv_timing.cpp
  time_steps.h time_steps.cpp
  csv_read.cpp
  csv_write.cpp
  csv_stream.h csv_stream.cpp
  record_writer.h
  # The project file (.airmotor): project_store.h is the API, project_db.h internal.
  project_store.h project_store.cpp
  project_db.h project_db.cpp
  project_recorder.h project_recorder.cpp
  project_lock.h project_lock.cpp
  plant_spec.h plant_spec.cpp
  sim_preset_json.h sim_preset_json.cpp
  model_json.h model_json.cpp
  mimo_json.h mimo_json.cpp
  c_header.h c_header.cpp c_header_mimo.cpp
  validation_json.h validation_json.cpp
  step_metrics_json.h step_metrics_json.cpp
  schedule_json.h schedule_json.cpp
  fis.h fis.cpp
  # MATLAB .mat data files through matio.
  mat_file.h mat_detail.h mat_file.cpp
  mat_check.cpp
  mat_sandbox.cpp
  mat_variables.cpp
  mat_read.cpp
  mat_write.cpp
  rig_profile.h rig_profile.cpp
  hardware_plant.h hardware_plant.cpp
  modbus_backend.h modbus_backend.cpp
  backend_uri.h backend_uri.cpp
  firmata.h firmata.cpp
  firmata_backend.h firmata_backend.cpp
  stop_signals.h stop_signals.cpp
)
# Headers are included as "io/csv.h".
target_include_directories(airmotor_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(airmotor_io PUBLIC airmotor_core Qt6::Core PRIVATE Qt6::Sql)
airmotor_unity(airmotor_io)
airmotor_pch(airmotor_io ${airmotor_pch_qtcore} ${airmotor_pch_eigen} ${airmotor_pch_std})
# MATLAB .mat files (mat_*.cpp): Debian's libmatio-dev.
find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)
target_link_libraries(airmotor_io PRIVATE PkgConfig::MATIO)
# zlib: the project file's chunk checksums (CRC-32) and the check of compressed .mat variables.
find_package(ZLIB REQUIRED)
target_link_libraries(airmotor_io PRIVATE ZLIB::ZLIB)
# SerialBus is public: io/modbus_backend.h names its register types.
target_link_libraries(airmotor_io PUBLIC Qt6::SerialBus PRIVATE Qt6::SerialPort)
set_target_properties(airmotor_io PROPERTIES POSITION_INDEPENDENT_CODE ON)
# The shipped rig profiles, read by builtinRigProfile() as ":/rigs/NAME.json".
qt_add_resources(airmotor_io "rigs"
  PREFIX "/rigs"
  BASE "${PROJECT_SOURCE_DIR}/resources/rigs"
  FILES
    "${PROJECT_SOURCE_DIR}/resources/rigs/virtual-modbus.json"
    "${PROJECT_SOURCE_DIR}/resources/rigs/virtual-firmata.json"
    "${PROJECT_SOURCE_DIR}/resources/rigs/arduino-uno.json"
    "${PROJECT_SOURCE_DIR}/resources/rigs/modbus-io.json")
