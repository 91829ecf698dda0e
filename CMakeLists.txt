cmake_minimum_required(VERSION 3.25)
project(AirMotorWorkbench VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Identification, simulation and PI control of a pneumatic air motor")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(AIRMOTOR_BUILD_TESTS "Build the Qt Test suites" ON)
option(AIRMOTOR_BUILD_BENCH "Build the benchmarks in tests/bench (target 'bench')" ON)
option(AIRMOTOR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# The workbench is built where it runs (scripts/run.sh), so by default the numerics use the host's
# vector units (AVX2/FMA: Eigen's products and exp four doubles wide, about 1.5-3x faster
# training). Turn it off for binaries that must run on other machines (packages).
option(AIRMOTOR_NATIVE "Compile for the host CPU (-march=native)" ON)

find_program(AIRMOTOR_CCACHE ccache)
if(AIRMOTOR_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  # ccache caches files compiled with a precompiled header only with this sloppiness (its
  # manual, "Precompiled headers").
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env
      CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime
      ${AIRMOTOR_CCACHE})
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Svg PrintSupport Test)
find_package(Qt6 6.4 REQUIRED COMPONENTS LinguistTools)  # translations/: lrelease
# The hardware backends: Modbus TCP/RTU (QtSerialBus) and serial ports (QtSerialPort); the
# project file (Sql, QSQLITE).
find_package(Qt6 6.4 REQUIRED COMPONENTS Network SerialBus SerialPort Sql)
find_package(QCustomPlotQt6 REQUIRED)

# Warnings and sanitizers apply to our targets only (not to imported ones).
add_library(airmotor_warnings INTERFACE)
target_compile_options(airmotor_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(AIRMOTOR_SANITIZE)
  # The libraries and programs get both sanitizers. A test's own file (a target with the property
  # AIRMOTOR_TEST_CODE) gets AddressSanitizer only: UBSan's instrumentation of QtTest and Eigen
  # templates there doubled the sanitizer build's time, and the code it is there to check is the
  # libraries', which keep it. UBSan leaves out four checks: null and object-size, whose bad
  # accesses AddressSanitizer reports anyway, and alignment and pointer-overflow, undefined
  # behaviour that x86-64 executes as written (a misaligned SIMD load still faults, reported by
  # ASan). Those four were a third of the compile time of an engine batch (41 s against 27 s).
  set(lib_only "$<NOT:$<BOOL:$<TARGET_PROPERTY:AIRMOTOR_TEST_CODE>>>")
  target_compile_options(airmotor_warnings INTERFACE
    -fsanitize=address -fno-omit-frame-pointer
    "$<${lib_only}:-fsanitize=undefined;-fno-sanitize=alignment,null,object-size,pointer-overflow;-fno-sanitize-recover=undefined>")
  target_link_options(airmotor_warnings INTERFACE -fsanitize=address,undefined)
endif()

# GNU gold (binutils) links our 80 executables about 1.4x faster than the default ld.bfd.
include(CheckLinkerFlag)
check_linker_flag(CXX "-fuse-ld=gold" AIRMOTOR_HAS_GOLD)
if(AIRMOTOR_HAS_GOLD)
  target_link_options(airmotor_warnings INTERFACE -fuse-ld=gold)
endif()

if(AIRMOTOR_NATIVE)
  include(CheckCXXCompilerFlag)
  # Not AVX-512: GCC 12 warns falsely (-Wmaybe-uninitialized) inside its AVX-512 intrinsics as
  # Eigen uses them, and it does not pay on the double-pumped AVX-512 of the CPUs we run on.
  set(CMAKE_REQUIRED_FLAGS "-march=native -mno-avx512f")
  check_cxx_compiler_flag("-march=native -mno-avx512f" AIRMOTOR_HAS_MARCH_NATIVE)
  unset(CMAKE_REQUIRED_FLAGS)
  if(AIRMOTOR_HAS_MARCH_NATIVE)
    target_compile_options(airmotor_warnings INTERFACE -march=native -mno-avx512f)
  endif()
endif()

set(CMAKE_AUTOMOC OFF)
include(cmake/precompiled_headers.cmake)
include(cmake/unity_build.cmake)

# Dependency direction: app -> widgets -> io -> core. Each library exposes only its own
# include root, so an include against the arrow is a build error.
add_subdirectory(core/engine)
add_subdirectory(core/io)
add_subdirectory(widgets)
add_subdirectory(app)

if(AIRMOTOR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
