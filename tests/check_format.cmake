# Fails, listing the files, when clang-format would change any C++ file of the project.
file(GLOB_RECURSE files RELATIVE ${SOURCE_DIR}
     ${SOURCE_DIR}/core/*.h ${SOURCE_DIR}/core/*.cpp
     ${SOURCE_DIR}/widgets/*.h ${SOURCE_DIR}/widgets/*.cpp
     ${SOURCE_DIR}/app/*.h ${SOURCE_DIR}/app/*.cpp
     ${SOURCE_DIR}/tests/*.h ${SOURCE_DIR}/tests/*.cpp)
# One clang-format for all files (one a file took 28 s, most of it starting processes). It names
# each file it would change in a "FILE:LINE:COL: error: code should be clang-formatted" line.
execute_process(COMMAND ${CLANG_FORMAT} --dry-run --Werror ${files}
                WORKING_DIRECTORY ${SOURCE_DIR} RESULT_VARIABLE rc OUTPUT_QUIET
                ERROR_VARIABLE diagnostics)
string(REGEX MATCHALL "[^\n:]+:[0-9]+:[0-9]+: error: code should be clang-formatted" flagged
       "${diagnostics}")
set(bad "")
foreach(line IN LISTS flagged)
  string(REGEX REPLACE ":[0-9]+:[0-9]+: error: .*" "" f "${line}")
  list(APPEND bad ${f})
endforeach()
list(REMOVE_DUPLICATES bad)
list(LENGTH files n)
if(bad)
  string(REPLACE ";" "\n  " bad_lines "${bad}")
  message(FATAL_ERROR "clang-format would change these files (run clang-format -i on them):\n  ${bad_lines}")
elseif(NOT rc EQUAL 0)
  message(FATAL_ERROR "clang-format failed (exit ${rc}):\n${diagnostics}")
endif()
message(STATUS "clang-format: ${n} files clean")
