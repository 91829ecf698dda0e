# The mutation fuzzer of every reader (issue 17, item 4; fuzz_readers.cpp says what it does).
# CTest runs it briefly in every build, the sanitizer build among them; longer by hand:
#   build/asan/tests/fuzz/airmotor-fuzz --seconds 500 --keep /tmp/fuzz   (scripts/fuzz.sh)
add_executable(airmotor-fuzz fuzz_readers.cpp)
set_target_properties(airmotor-fuzz PROPERTIES AIRMOTOR_TEST_CODE ON)
target_link_libraries(airmotor-fuzz PRIVATE airmotor_io airmotor_warnings)
target_compile_definitions(airmotor-fuzz PRIVATE AIRMOTOR_SHARED_REPRO="${AIRMOTOR_SHARED_REPRO}")
airmotor_test_pch(airmotor-fuzz airmotor_io)
# One second a reader, from the valid files made at start and ../shared/repro. Under the
# sanitizers an allocation over 100 MB is a crash (issue 17's bound).
add_test(NAME fuzz_readers
         COMMAND airmotor-fuzz --seconds 1 --seed 1 --keep ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(fuzz_readers PROPERTIES LABELS "fuzz" TIMEOUT 120
  ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:max_allocation_size_mb=100:allocator_may_return_null=0")
