# One Qt Test executable per unit, registered with CTest. GUI tests run offscreen.
# The shared, measured data sets live next to the repository and are read in place.
set(AIRMOTOR_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH
    "Folder of the shared data sets (cascaded-tanks/, silverbox/, ...)")
# The malformed files that once crashed or hung the readers (issue 17), also read in place.
set(AIRMOTOR_SHARED_REPRO "${PROJECT_SOURCE_DIR}/../shared/repro" CACHE PATH
    "Folder of the reproducers of issue 17 (README.md and one file per case)")
if(NOT EXISTS "${AIRMOTOR_SHARED_DATA}/cascaded-tanks/estimation.csv")
  message(WARNING "AIRMOTOR_SHARED_DATA=${AIRMOTOR_SHARED_DATA} does not hold the shared data "
                  "sets; the tests that read them will fail. Set it with -DAIRMOTOR_SHARED_DATA=...")
endif()

# A test's Q_OBJECT class is in its .cpp, which ends with #include "test_x.moc". moc runs on that
# file alone, without include paths: a Qt Test class needs nothing from the headers, and AUTOMOC,
# which preprocesses every Qt and Eigen header the test includes, took 2-3 s a test. So a test
# slot must not sit inside an #if on a macro that a header defines (moc would not see it).
function(airmotor_test_moc target)
  set(dir "${CMAKE_CURRENT_BINARY_DIR}/${target}_moc")
  foreach(source IN LISTS ARGN)
    file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/${source}" qobject REGEX "Q_OBJECT")
    if(NOT qobject)
      continue()
    endif()
    get_filename_component(stem "${source}" NAME_WE)
    add_custom_command(OUTPUT "${dir}/${stem}.moc"
                       COMMAND Qt6::moc "${CMAKE_CURRENT_SOURCE_DIR}/${source}" -o "${dir}/${stem}.moc"
                       DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${source}" Qt6::moc
                       COMMENT "moc ${source}" VERBATIM)
    target_sources(${target} PRIVATE "${dir}/${stem}.moc")
    set_source_files_properties("${dir}/${stem}.moc" TARGET_DIRECTORY ${target}
                                PROPERTIES HEADER_FILE_ONLY ON)
  endforeach()
  target_include_directories(${target} PRIVATE "${dir}")
endfunction()

# Eigen's dense decompositions as the tests' truths (support/dense_truth.h), instantiated once
# here instead of in every test file that uses one (3-10 s of compile time each).
add_library(airmotor_test_truth STATIC support/dense_truth.cpp support/dense_truth.h)
target_link_libraries(airmotor_test_truth PUBLIC Eigen3::Eigen PRIVATE airmotor_warnings)
target_include_directories(airmotor_test_truth PUBLIC ${PROJECT_SOURCE_DIR}/tests)
set_target_properties(airmotor_test_truth PROPERTIES AIRMOTOR_TEST_CODE ON)

function(airmotor_add_test name)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  set_target_properties(${name} PROPERTIES AIRMOTOR_TEST_CODE ON)
  airmotor_test_moc(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} Qt6::Test airmotor_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    AIRMOTOR_SHARED_DATA="${AIRMOTOR_SHARED_DATA}"
    AIRMOTOR_SHARED_REPRO="${AIRMOTOR_SHARED_REPRO}"
    AIRMOTOR_BINARY_DIR="${PROJECT_BINARY_DIR}"
    AIRMOTOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  list(GET ARG_LIBS 0 primary)
  airmotor_test_pch(${name} ${primary})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABEL}"
                       ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 300)
endfunction()

add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(widgets)
add_subdirectory(app)
add_subdirectory(cli)
add_subdirectory(fuzz)
if(AIRMOTOR_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# Formatting is part of the test run: clang-format must not want to change any file.
find_program(AIRMOTOR_CLANG_FORMAT clang-format REQUIRED)
add_test(NAME clang_format
         COMMAND ${CMAKE_COMMAND} -DCLANG_FORMAT=${AIRMOTOR_CLANG_FORMAT}
                 -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_format.cmake)
set_tests_properties(clang_format PROPERTIES LABELS "style")

# The unity-build rule (cmake/unity_build.cmake) checked on every file at once, whatever the
# batches are: no two files of one library may define the same file-local name.
add_test(NAME unity_names COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_unity_names.py
                                  ${PROJECT_SOURCE_DIR})
set_tests_properties(unity_names PROPERTIES LABELS "style")
# The engine cannot include io (issue 20, item 2): with airmotor_core's own include path (and
# Eigen's), "model/model.h" compiles and "io/csv.h" is not found.
add_test(NAME layering_core_cannot_include_io
         COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER}
                 "-DINCLUDES=$<TARGET_PROPERTY:airmotor_core,INCLUDE_DIRECTORIES>;$<TARGET_PROPERTY:Eigen3::Eigen,INTERFACE_INCLUDE_DIRECTORIES>"
                 -DALLOWED=model/model.h -DFORBIDDEN=io/csv.h
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/layering -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)
set_tests_properties(layering_core_cannot_include_io PROPERTIES LABELS "style")
# Each library compiled as one unity batch (issue 20, item 5): a clash between file-local names
# fails at once, whatever the batches of six are today, including the two kinds unity_names cannot
# see. Not a CTest: its 134 s of one core (syntax only, no code) were over half of the release
# suite's time and most of the 20-minute CI budget's overrun. Run it after adding or moving a
# library file: cmake --build --preset release --target one_batch
set(one_batch_commands "")
foreach(lib airmotor_core airmotor_io airmotor_widgets airmotor_study airmotor_workbench_lib
            airmotor_cli_lib)
  list(APPEND one_batch_commands
       COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} -DNAME=${lib}
               "-DSOURCE_DIR=$<TARGET_PROPERTY:${lib},SOURCE_DIR>"
               "-DSOURCES=$<TARGET_PROPERTY:${lib},SOURCES>"
               "-DINCLUDES=$<TARGET_PROPERTY:${lib},INCLUDE_DIRECTORIES>"
               "-DDEFINES=$<TARGET_PROPERTY:${lib},COMPILE_DEFINITIONS>"
               -DWORK=${CMAKE_CURRENT_BINARY_DIR}/one_batch -P ${CMAKE_CURRENT_SOURCE_DIR}/check_one_batch.cmake)
endforeach()
add_custom_target(one_batch ${one_batch_commands} VERBATIM
                  COMMENT "Each library compiled as one batch (file-local name clashes)")
# The app folders' include direction (docs/developer.md): no cycles between them.
add_test(NAME app_layers COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_app_layers.py
                                 ${PROJECT_SOURCE_DIR})
add_test(NAME app_layers_self_test
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_app_layers.py --self-test)
set_tests_properties(app_layers app_layers_self_test PROPERTIES LABELS "style")
add_test(NAME unity_names_self_test
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_unity_names.py --self-test)
set_tests_properties(unity_names_self_test PROPERTIES LABELS "style")
# Every translation finished, its placeholders and accelerator kept, nothing left in English
# that is not a proper name (issue 23, item 8).
add_test(NAME translations_complete
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_translations.py
                 ${PROJECT_SOURCE_DIR}/translations/airmotor_de.ts
                 ${PROJECT_SOURCE_DIR}/translations/airmotor_zh_CN.ts)
add_test(NAME translations_complete_self_test
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_translations.py --self-test)
set_tests_properties(translations_complete translations_complete_self_test PROPERTIES LABELS "style")
