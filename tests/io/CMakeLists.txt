airmotor_add_test(test_csv SOURCES test_csv.cpp LIBS airmotor_io LABEL io)
airmotor_add_test(test_csv_stream SOURCES test_csv_stream.cpp LIBS airmotor_io LABEL io)
airmotor_add_test(test_sim_preset_json SOURCES test_sim_preset_json.cpp LIBS airmotor_io LABEL io)
airmotor_add_test(test_model_json SOURCES test_model_json.cpp LIBS airmotor_io LABEL io)
airmotor_add_test(test_fis SOURCES test_fis.cpp LIBS airmotor_io LABEL io)
airmotor_add_test(test_firmata SOURCES test_firmata.cpp LIBS airmotor_io LABEL io)
airmotor_add_test(test_firmata_backend SOURCES test_firmata_backend.cpp LIBS airmotor_io LABEL io)
airmotor_add_test(test_rig_profile SOURCES test_rig_profile.cpp LIBS airmotor_io LABEL io)
airmotor_add_test(test_hardware_plant SOURCES test_hardware_plant.cpp LIBS airmotor_io LABEL io)
# The second independent Modbus peer, on Debian's libmodbus (libmodbus-dev, which scripts/setup.sh
# installs); without it the cases that need it skip, saying so (and fail under AIRMOTOR_NO_SKIP).
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(LIBMODBUS QUIET IMPORTED_TARGET libmodbus)
endif()
if(LIBMODBUS_FOUND)
  add_executable(libmodbus_peer libmodbus_peer.cpp)
  target_link_libraries(libmodbus_peer PRIVATE PkgConfig::LIBMODBUS)
  set(AIRMOTOR_LIBMODBUS_PEER "$<TARGET_FILE:libmodbus_peer>" CACHE INTERNAL "")
else()
  set(AIRMOTOR_LIBMODBUS_PEER "" CACHE INTERNAL "")
endif()
airmotor_add_test(test_modbus_backend SOURCES test_modbus_backend.cpp LIBS airmotor_io Qt6::Network LABEL io)
target_compile_definitions(test_modbus_backend PRIVATE
  AIRMOTOR_MODBUS_PEER="${CMAKE_CURRENT_SOURCE_DIR}/modbus_peer_server.py"
  AIRMOTOR_LIBMODBUS_PEER="${AIRMOTOR_LIBMODBUS_PEER}")
if(LIBMODBUS_FOUND)
  add_dependencies(test_modbus_backend libmodbus_peer)
endif()
airmotor_add_test(test_project_store SOURCES test_project_store.cpp LIBS airmotor_io Qt6::Sql LABEL io)
target_compile_definitions(test_project_store PRIVATE
  AIRMOTOR_PROJECT_PEER="${CMAKE_CURRENT_SOURCE_DIR}/project_peer.py")
# MATLAB .mat files; the truth is scipy.io run by mat_peer.py (skipped without scipy).
airmotor_add_test(test_mat_file SOURCES test_mat_file.cpp LIBS airmotor_io LABEL io)
target_compile_definitions(test_mat_file PRIVATE
  AIRMOTOR_MAT_PEER="${CMAKE_CURRENT_SOURCE_DIR}/mat_peer.py")
airmotor_add_test(test_c_header SOURCES test_c_header.cpp LIBS airmotor_io LABEL io)
