# Benchmarks: opt-in, each prints one JSON line per case. `cmake --build --preset release
# --target bench` builds and runs them all. They are not part of the default build (the test
# run does not use them, and CI's time is the test run's): build them with that target before
# `ctest -L bench`, which runs them as CTest tests labelled "bench".
set(AIRMOTOR_BENCHES bench_csv bench_air_motor bench_narx bench_validate bench_anfis
  bench_control bench_gui bench_user_path)

add_executable(bench_csv EXCLUDE_FROM_ALL bench_csv.cpp)
target_link_libraries(bench_csv PRIVATE airmotor_io airmotor_warnings)

add_executable(bench_air_motor EXCLUDE_FROM_ALL bench_air_motor.cpp)
target_link_libraries(bench_air_motor PRIVATE airmotor_core airmotor_warnings)

add_executable(bench_narx EXCLUDE_FROM_ALL bench_narx.cpp)
target_link_libraries(bench_narx PRIVATE airmotor_io airmotor_warnings)
target_compile_definitions(bench_narx PRIVATE AIRMOTOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The engine, the Training dock (its Job, and the dock itself) and the `airmotor train` process
# on bench_narx's problem.
add_executable(bench_user_path EXCLUDE_FROM_ALL bench_user_path.cpp)
target_link_libraries(bench_user_path PRIVATE airmotor_workbench_lib Qt6::Test airmotor_warnings)
target_compile_definitions(bench_user_path PRIVATE AIRMOTOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           AIRMOTOR_CLI="$<TARGET_FILE:airmotor>")
add_dependencies(bench_user_path airmotor)

add_executable(bench_validate EXCLUDE_FROM_ALL bench_validate.cpp)
target_link_libraries(bench_validate PRIVATE airmotor_core airmotor_warnings)

add_executable(bench_anfis EXCLUDE_FROM_ALL bench_anfis.cpp)
target_link_libraries(bench_anfis PRIVATE airmotor_io airmotor_warnings)
target_compile_definitions(bench_anfis PRIVATE AIRMOTOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_control EXCLUDE_FROM_ALL bench_control.cpp)
target_link_libraries(bench_control PRIVATE airmotor_core airmotor_warnings)

add_executable(bench_gui EXCLUDE_FROM_ALL bench_gui.cpp)
target_link_libraries(bench_gui PRIVATE airmotor_workbench_lib Qt6::Test airmotor_warnings)

add_custom_target(bench)
foreach(b IN LISTS AIRMOTOR_BENCHES)
  add_test(NAME ${b} COMMAND ${b})
  set_tests_properties(${b} PROPERTIES LABELS "bench" TIMEOUT 900)
  add_custom_command(TARGET bench POST_BUILD COMMAND ${b} USES_TERMINAL)
  add_dependencies(bench ${b})
endforeach()
