# Unity builds of the libraries: CMake compiles a library's .cpp files in batches, each batch as
# one translation unit. Most of a file's compile time here is code generation for the inline Qt
# and Eigen functions it uses, which every file of a batch then shares; with the sanitizers that
# instrumentation is the larger half of the build. So a file-local name (an anonymous namespace,
# a static function, a using-declaration) must be unique within its library, as if the library
# were one file. AIRMOTOR_UNITY=OFF builds file by file (a clean way to find such a clash).
option(AIRMOTOR_UNITY "Compile each library's sources in batches (unity build)" ON)

function(airmotor_unity target)
  if(AIRMOTOR_UNITY)
    # Batches of 6 keep both cores busy to the end of a library.
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 6)
  endif()
endfunction()
