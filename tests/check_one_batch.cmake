# Each library as one translation unit (issue 20, item 5): the unity build compiles a library's
# files six at a time, so two file-local definitions that clash, or a file-local one that clashes
# with a header's, compile only while they fall in different batches. This compiles every source
# of one library in one file, for syntax and meaning only (no code), and fails on the first clash.
#   cmake -DCXX=... -DSOURCE_DIR=dir -DSOURCES="a.cpp;b.cpp" -DINCLUDES="..." -DDEFINES="..."
#         -DWORK=dir -DNAME=lib -P check_one_batch.cmake
set(flags -std=c++20 -fsyntax-only -fPIC)
foreach(dir IN LISTS INCLUDES)
  list(APPEND flags "-I${dir}")
endforeach()
foreach(def IN LISTS DEFINES)
  list(APPEND flags "-D${def}")
endforeach()
set(text "")
foreach(source IN LISTS SOURCES)
  if(source MATCHES "\\.cpp$")
    cmake_path(ABSOLUTE_PATH source BASE_DIRECTORY "${SOURCE_DIR}")
    string(APPEND text "#include \"${source}\"\n")
  endif()
endforeach()
file(MAKE_DIRECTORY ${WORK})
file(WRITE ${WORK}/${NAME}_one_batch.cpp "${text}")
execute_process(COMMAND ${CXX} ${flags} ${WORK}/${NAME}_one_batch.cpp RESULT_VARIABLE rc
                OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${NAME} does not compile as one batch (a file-local name clashes):\n${out}")
endif()
message(STATUS "${NAME} compiles as one batch")
