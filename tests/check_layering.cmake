# The layering of the libraries (issue 20): compiles two probes with exactly the include path a
# library's own code gets, and fails unless the allowed include compiles and the forbidden one
# stops at its missing header.
#   cmake -DCXX=... -DINCLUDES="a;b" -DALLOWED=model/model.h -DFORBIDDEN=io/csv.h -DWORK=dir -P
set(flags -std=c++20 -fsyntax-only)
foreach(dir IN LISTS INCLUDES)
  list(APPEND flags "-I${dir}")
endforeach()
file(MAKE_DIRECTORY ${WORK})
foreach(kind ALLOWED FORBIDDEN)
  file(WRITE ${WORK}/${kind}.cpp "#include \"${${kind}}\"\nint main() { return 0; }\n")
  execute_process(COMMAND ${CXX} ${flags} ${WORK}/${kind}.cpp RESULT_VARIABLE rc_${kind}
                  OUTPUT_VARIABLE out_${kind} ERROR_VARIABLE out_${kind})
endforeach()
if(NOT rc_ALLOWED EQUAL 0)
  message(FATAL_ERROR "the probe including ${ALLOWED} does not compile:\n${out_ALLOWED}")
endif()
if(rc_FORBIDDEN EQUAL 0)
  message(FATAL_ERROR "${FORBIDDEN} can be included with this library's include path")
endif()
if(NOT out_FORBIDDEN MATCHES "${FORBIDDEN}: No such file")
  message(FATAL_ERROR "the probe including ${FORBIDDEN} failed for another reason:\n${out_FORBIDDEN}")
endif()
message(STATUS "${ALLOWED} compiles, ${FORBIDDEN} is not on the include path")
