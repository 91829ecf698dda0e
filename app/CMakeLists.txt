# The study's scenarios as data (app/study): `airmotor paper` runs them, the workbench's Tools >
# Set up the study puts them into its docks. Only the engine below it.
add_library(airmotor_study STATIC study/study_scenario.h study/study_scenario.cpp)
target_include_directories(airmotor_study PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(airmotor_study PUBLIC airmotor_core PRIVATE airmotor_warnings)

# The workbench's window and actions live in a library so tests/app can drive them; the
# executables are thin.
add_library(airmotor_workbench_lib STATIC
  workbench/main_window.h workbench/main_window.cpp workbench/main_window_project.cpp workbench/main_window_exercise.cpp
  workbench/main_window_data.cpp
  workbench/main_window_study.cpp
  workbench/project_session.h workbench/project_session.cpp
  workbench/project_report.h workbench/project_report.cpp
  dialogs/csv_import_dialog.h dialogs/csv_import_dialog.cpp
  jobs/job.h jobs/job.cpp
  jobs/loop_job.h jobs/loop_job.cpp
  docks/acquisition_dock.h docks/acquisition_dock.cpp
  docks/training_dock.h docks/training_dock.cpp docks/training_dock_models.cpp
  docks/training_dock_settings.cpp
  docks/structure_search_dialog.h docks/structure_search_dialog.cpp docks/structure_search_form.h docks/structure_search_form.cpp docks/structure_search_table.h docks/structure_search_table.cpp
  docks/exercise_dock.h docks/exercise_dock.cpp
  docks/validation_dock.h docks/validation_dock.cpp docks/validation_results.h docks/validation_results.cpp docks/validation_static_map.h docks/validation_static_map.cpp
  docks/anfis_dock.h docks/anfis_dock.cpp
  docks/control_dock.h docks/control_dock.cpp docks/control_dock_settings.cpp docks/control_dock_runs.cpp
  docks/control_plant_catalogue.h docks/control_plant_catalogue.cpp
  docks/control_loop.h docks/control_loop.cpp
  docks/control_run_history.h docks/control_run_history.cpp
  docks/control_run_series.h docks/control_run_series.cpp
  docks/control_tuning_panel.h docks/control_tuning_panel.cpp
  docks/control_schedule_panel.h docks/control_schedule_panel.cpp
  docks/control_relay_panel.h docks/control_relay_panel.cpp
  docks/hardware_panel.h docks/hardware_panel.cpp
  docks/data_board.h docks/data_board.cpp
  docks/display_names.h docks/display_names.cpp docks/buddy_label.h
  dialogs/static_map_dialog.h dialogs/static_map_dialog.cpp
  dialogs/plant_parameters_dialog.h dialogs/plant_parameters_dialog.cpp
  workbench/language.h workbench/language.cpp
  workbench/settings_dialog.h workbench/settings_dialog.cpp
  dialogs/user_guide_dialog.h dialogs/user_guide_dialog.cpp
  workbench/workbench_menus.h workbench/workbench_menus.cpp
  dialogs/rig_profile_dialog.h dialogs/rig_profile_dialog.cpp dialogs/rig_scaling_editor.h dialogs/rig_scaling_editor.cpp dialogs/rig_device_editor.h dialogs/rig_device_editor.cpp
)
set_target_properties(airmotor_workbench_lib PROPERTIES AUTOMOC ON)
target_include_directories(airmotor_workbench_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(airmotor_workbench_lib PUBLIC airmotor_widgets airmotor_study)
airmotor_unity(airmotor_workbench_lib)
airmotor_pch(airmotor_workbench_lib ${airmotor_pch_qtwidgets} ${airmotor_pch_qtcore}
             ${airmotor_pch_eigen} ${airmotor_pch_std})

add_executable(airmotor-workbench workbench/main.cpp)
target_link_libraries(airmotor-workbench PRIVATE airmotor_workbench_lib airmotor_warnings)
target_compile_definitions(airmotor-workbench PRIVATE AIRMOTOR_VERSION="${PROJECT_VERSION}")
if(AIRMOTOR_PCH)
  target_precompile_headers(airmotor-workbench REUSE_FROM airmotor_workbench_lib)
endif()

add_library(airmotor_cli_lib STATIC
  cli/args.h cli/args.cpp
  cli/commands.h
  cli/signal_options.h cli/signal_options.cpp
  cli/excite_command.cpp
  cli/salvage_command.cpp
  cli/lab_command.cpp
  cli/acquire_command.cpp
  cli/data_options.h cli/data_options.cpp
  cli/fit_options.h cli/fit_options.cpp
  cli/train_command.cpp
  cli/search_command.cpp
  cli/validate_command.cpp
  cli/control_command.cpp
  cli/tune_schedule_command.cpp
  cli/export_command.cpp
  cli/export_data_command.cpp
  cli/hardware_options.h cli/hardware_options.cpp
  cli/paper_command.cpp cli/paper_steps.cpp cli/paper_study.h cli/paper_report.cpp cli/model_plant_file.h cli/model_plant_file.cpp
)
target_include_directories(airmotor_cli_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(airmotor_cli_lib PUBLIC airmotor_io airmotor_widgets airmotor_study)  # widgets: paper
airmotor_unity(airmotor_cli_lib)
airmotor_pch(airmotor_cli_lib ${airmotor_pch_qtwidgets} ${airmotor_pch_qtcore} ${airmotor_pch_eigen}
             ${airmotor_pch_std})

add_executable(airmotor cli/main.cpp)
target_link_libraries(airmotor PRIVATE airmotor_cli_lib airmotor_warnings)
if(AIRMOTOR_PCH)
  target_precompile_headers(airmotor REUSE_FROM airmotor_cli_lib)
endif()

# The virtual rig: the simulator served in real time as a Modbus TCP server (DESIGN.md section 7).
add_executable(airmotor-rig rig/main.cpp rig/rig_server.h rig/rig_server.cpp rig/firmata_rig.h
               rig/firmata_rig.cpp rig/firmata_host_decoder.h rig/firmata_host_decoder.cpp)
target_include_directories(airmotor-rig PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(airmotor-rig PRIVATE airmotor_io Qt6::SerialBus Qt6::Network airmotor_warnings)

# Icons and other files shipped inside the executable (resources/).
qt_add_resources(airmotor-workbench "icons"
  PREFIX "/"
  BASE "${PROJECT_SOURCE_DIR}/resources"
  FILES "${PROJECT_SOURCE_DIR}/resources/icons/airmotor.svg")

# The user guide and the other documents, read by Help > User guide (":/docs/user-guide.md"), and
# the translations of app/ and widgets/ (":/i18n/airmotor_de.qm"; translations/README.md).
file(GLOB airmotor_docs CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/docs/*.md")
qt_add_resources(airmotor_workbench_lib "docs" PREFIX "/" BASE "${PROJECT_SOURCE_DIR}"
                 FILES ${airmotor_docs})
set(airmotor_ts_files "${PROJECT_SOURCE_DIR}/translations/airmotor_de.ts"
                      "${PROJECT_SOURCE_DIR}/translations/airmotor_zh_CN.ts")
qt_add_lrelease(airmotor_workbench_lib TS_FILES ${airmotor_ts_files} NO_GLOBAL_TARGET
                QM_FILES_OUTPUT_VARIABLE airmotor_qm_files)
qt_add_resources(airmotor_workbench_lib "translations" PREFIX "/i18n"
                 BASE "${CMAKE_CURRENT_BINARY_DIR}" FILES ${airmotor_qm_files})
