airmotor_add_test(test_cli_excite SOURCES test_cli_excite.cpp LIBS airmotor_io LABEL cli)
target_compile_definitions(test_cli_excite PRIVATE AIRMOTOR_CLI="$<TARGET_FILE:airmotor>")
add_dependencies(test_cli_excite airmotor)
airmotor_add_test(test_cli_acquire SOURCES test_cli_acquire.cpp LIBS airmotor_io Qt6::Sql LABEL cli)
target_compile_definitions(test_cli_acquire PRIVATE AIRMOTOR_CLI="$<TARGET_FILE:airmotor>")
add_dependencies(test_cli_acquire airmotor)
airmotor_add_test(test_cli_train SOURCES test_cli_train.cpp LIBS airmotor_io LABEL cli)
target_compile_definitions(test_cli_train PRIVATE AIRMOTOR_CLI="$<TARGET_FILE:airmotor>")
add_dependencies(test_cli_train airmotor)
airmotor_add_test(test_cli_search SOURCES test_cli_search.cpp LIBS airmotor_io LABEL cli)
target_compile_definitions(test_cli_search PRIVATE AIRMOTOR_CLI="$<TARGET_FILE:airmotor>")
add_dependencies(test_cli_search airmotor)
airmotor_add_test(test_cli_validate SOURCES test_cli_validate.cpp LIBS airmotor_io LABEL cli)
target_compile_definitions(test_cli_validate PRIVATE AIRMOTOR_CLI="$<TARGET_FILE:airmotor>")
add_dependencies(test_cli_validate airmotor)
airmotor_add_test(test_cli_records SOURCES test_cli_records.cpp LIBS airmotor_io LABEL cli)
target_compile_definitions(test_cli_records PRIVATE AIRMOTOR_CLI="$<TARGET_FILE:airmotor>")
add_dependencies(test_cli_records airmotor)
airmotor_add_test(test_cli_columns SOURCES test_cli_columns.cpp LIBS airmotor_io LABEL cli)
target_compile_definitions(test_cli_columns PRIVATE AIRMOTOR_CLI="$<TARGET_FILE:airmotor>")
add_dependencies(test_cli_columns airmotor)
airmotor_add_test(test_cli_control SOURCES test_cli_control.cpp LIBS airmotor_io LABEL cli)
target_compile_definitions(test_cli_control PRIVATE AIRMOTOR_CLI="$<TARGET_FILE:airmotor>")
add_dependencies(test_cli_control airmotor)
airmotor_add_test(test_cli_rig SOURCES test_cli_rig.cpp LIBS airmotor_io LABEL cli)
target_compile_definitions(test_cli_rig PRIVATE AIRMOTOR_CLI="$<TARGET_FILE:airmotor>"
                           AIRMOTOR_RIG="$<TARGET_FILE:airmotor-rig>"
                           AIRMOTOR_LIBMODBUS_PEER="${AIRMOTOR_LIBMODBUS_PEER}")
add_dependencies(test_cli_rig airmotor airmotor-rig)
if(TARGET libmodbus_peer)
  add_dependencies(test_cli_rig libmodbus_peer)
endif()
airmotor_add_test(test_cli_rig_firmata SOURCES test_cli_rig_firmata.cpp LIBS airmotor_io
                  Qt6::Network LABEL cli)
# The emulated Uno with the genuine StandardFirmata (issue 26): scripts/firmware.sh installs it.
target_compile_definitions(test_cli_rig_firmata PRIVATE AIRMOTOR_CLI="$<TARGET_FILE:airmotor>"
                           AIRMOTOR_RIG="$<TARGET_FILE:airmotor-rig>"
                           AIRMOTOR_FIRMWARE_DIR="${PROJECT_SOURCE_DIR}/build/firmware")
add_dependencies(test_cli_rig_firmata airmotor airmotor-rig)
airmotor_add_test(test_cli_safe_stop SOURCES test_cli_safe_stop.cpp LIBS airmotor_io Qt6::Network
                  LABEL cli)
target_compile_definitions(test_cli_safe_stop PRIVATE AIRMOTOR_CLI="$<TARGET_FILE:airmotor>"
                           AIRMOTOR_RIG="$<TARGET_FILE:airmotor-rig>"
                           AIRMOTOR_WORKBENCH="$<TARGET_FILE:airmotor-workbench>")
add_dependencies(test_cli_safe_stop airmotor airmotor-rig airmotor-workbench)
airmotor_add_test(test_cli_mat SOURCES test_cli_mat.cpp LIBS airmotor_io LABEL cli)
target_compile_definitions(test_cli_mat PRIVATE AIRMOTOR_CLI="$<TARGET_FILE:airmotor>")
add_dependencies(test_cli_mat airmotor)
airmotor_add_test(test_cli_export SOURCES test_cli_export.cpp LIBS airmotor_io LABEL cli)
target_compile_definitions(test_cli_export PRIVATE AIRMOTOR_CLI="$<TARGET_FILE:airmotor>")
add_dependencies(test_cli_export airmotor)
airmotor_add_test(test_cli_rig_equivalence SOURCES test_cli_rig_equivalence.cpp LIBS airmotor_io
                  LABEL cli)
target_compile_definitions(test_cli_rig_equivalence PRIVATE AIRMOTOR_CLI="$<TARGET_FILE:airmotor>"
                           AIRMOTOR_RIG="$<TARGET_FILE:airmotor-rig>")
add_dependencies(test_cli_rig_equivalence airmotor airmotor-rig)
airmotor_add_test(test_cli_paper SOURCES test_cli_paper.cpp LIBS airmotor_io LABEL cli)
target_compile_definitions(test_cli_paper PRIVATE AIRMOTOR_CLI="$<TARGET_FILE:airmotor>")
add_dependencies(test_cli_paper airmotor)
airmotor_add_test(test_cli_lab SOURCES test_cli_lab.cpp LIBS airmotor_io LABEL cli)
target_compile_definitions(test_cli_lab PRIVATE AIRMOTOR_CLI="$<TARGET_FILE:airmotor>")
add_dependencies(test_cli_lab airmotor)
airmotor_add_test(test_cli_repro SOURCES test_cli_repro.cpp LIBS airmotor_io LABEL cli)
target_compile_definitions(test_cli_repro PRIVATE AIRMOTOR_CLI="$<TARGET_FILE:airmotor>")
add_dependencies(test_cli_repro airmotor)
airmotor_add_test(test_cli_rtu SOURCES test_cli_rtu.cpp LIBS airmotor_io LABEL cli)
target_compile_definitions(test_cli_rtu PRIVATE AIRMOTOR_CLI="$<TARGET_FILE:airmotor>")
add_dependencies(test_cli_rtu airmotor)

# CTest starts the tests with the highest COST first. These take longest (the whole study, and
# rigs paced in real time), so they must not be the last ones left running on a 2-core machine.
set_tests_properties(test_cli_paper PROPERTIES COST 40)
set_tests_properties(test_cli_rig test_cli_rig_firmata test_cli_rig_equivalence test_cli_safe_stop
                     PROPERTIES COST 12)
# The equivalence test compares closed loops paced in real time with the simulator: a loop more
# than a sample late is another loop. With other tests beside it on two cores (and under the
# sanitizers) every attempt was late, so it runs alone.
set_tests_properties(test_cli_rig_equivalence PROPERTIES RUN_SERIAL TRUE)
