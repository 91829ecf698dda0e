airmotor_add_test(test_main_window SOURCES test_main_window.cpp LIBS airmotor_workbench_lib LABEL app)
airmotor_add_test(test_loop_job SOURCES test_loop_job.cpp LIBS airmotor_workbench_lib LABEL app)
airmotor_add_test(test_acquisition_dock SOURCES test_acquisition_dock.cpp LIBS airmotor_workbench_lib LABEL app)
airmotor_add_test(test_plant_parameters SOURCES test_plant_parameters.cpp LIBS airmotor_workbench_lib LABEL app)
airmotor_add_test(test_training_dock SOURCES test_training_dock.cpp LIBS airmotor_workbench_lib LABEL app)
airmotor_add_test(test_structure_search SOURCES test_structure_search.cpp LIBS airmotor_workbench_lib LABEL app)
airmotor_add_test(test_validation_dock SOURCES test_validation_dock.cpp LIBS airmotor_workbench_lib LABEL app)
airmotor_add_test(test_anfis_dock SOURCES test_anfis_dock.cpp LIBS airmotor_workbench_lib LABEL app)
airmotor_add_test(test_control_dock SOURCES test_control_dock.cpp LIBS airmotor_workbench_lib LABEL app)
airmotor_add_test(test_hardware_docks SOURCES test_hardware_docks.cpp LIBS airmotor_workbench_lib LABEL app)
target_compile_definitions(test_hardware_docks PRIVATE AIRMOTOR_RIG="$<TARGET_FILE:airmotor-rig>"
                           AIRMOTOR_FIRMWARE_DIR="${PROJECT_SOURCE_DIR}/build/firmware")
add_dependencies(test_hardware_docks airmotor-rig)
airmotor_add_test(test_project SOURCES test_project.cpp LIBS airmotor_workbench_lib Qt6::Sql LABEL app)
# (the project lock is held by a real `airmotor acquire` in one test)
target_compile_definitions(test_project PRIVATE AIRMOTOR_CLI="$<TARGET_FILE:airmotor>")
add_dependencies(test_project airmotor)
airmotor_add_test(test_translations SOURCES test_translations.cpp LIBS airmotor_workbench_lib LABEL app)
airmotor_add_test(test_help SOURCES test_help.cpp LIBS airmotor_workbench_lib LABEL app)
airmotor_add_test(test_rig_profile_dialog SOURCES test_rig_profile_dialog.cpp LIBS airmotor_workbench_lib LABEL app)
airmotor_add_test(test_repro_files SOURCES test_repro_files.cpp LIBS airmotor_workbench_lib LABEL app)

# Rigs paced in real time: started early (see tests/cli/CMakeLists.txt).
set_tests_properties(test_hardware_docks PROPERTIES COST 12)
# The longest under the sanitizers (67 s and 25 s there): started first, not left alone at the end.
set_tests_properties(test_main_window PROPERTIES COST 60)
set_tests_properties(test_project PROPERTIES COST 20)
# The event loop's longest stall under the window's own work (issue 21, item 4). Alone, and not
# under the sanitizers, whose instrumented code would measure them instead of the window.
if(NOT AIRMOTOR_SANITIZE)
  airmotor_add_test(test_event_loop SOURCES test_event_loop.cpp LIBS airmotor_workbench_lib LABEL app)
  set_tests_properties(test_event_loop PROPERTIES RUN_SERIAL TRUE)
endif()
