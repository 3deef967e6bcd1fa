cmake_minimum_required(VERSION 3.25)
project(somod VERSION 0.1.0 DESCRIPTION "Smart object modeler and agent runtime" LANGUAGES CXX)

option(SOMOD_BUILD_RUNTIME "Build the headless runtime and the somod CLI" ON)
option(SOMOD_BUILD_MODELER "Build somod-modeler (Qt 5)" ON)
option(SOMOD_BUILD_TESTS "Build the test suite" ON)
option(SOMOD_BUILD_BENCHMARKS "Build the Google Benchmark suite" OFF)
option(SOMOD_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)
option(SOMOD_BUILD_PYTHON "Build the pybind11 module" OFF)
option(SOMOD_SHARED "Build the libraries shared" ON)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
include(GenerateExportHeader)

# Warnings are errors on project code; dependencies come in as SYSTEM include dirs.
function(somod_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
    -Wnon-virtual-dtor -Wcast-align -Woverloaded-virtual -Wimplicit-fallthrough -Werror)
endfunction()

set(SOMOD_SANITIZE "" CACHE STRING
  "Sanitizers for the project's code and tests: address,undefined or thread (empty: none)")

# Fuzzing instruments the libraries the fuzzers reach (formats, runtime) for coverage, with
# address and undefined behaviour sanitizers, statically linked; the tests, the CLI and the
# modeler are sanitized but not instrumented for coverage, which would make each of their
# files about 1.4 times slower to compile for nothing the fuzzers use. The same build runs
# the whole test suite.
if(SOMOD_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SOMOD_BUILD_FUZZERS needs clang (libFuzzer)")
  endif()
  if(SOMOD_SANITIZE STREQUAL "")
    set(SOMOD_SANITIZE "address,undefined")
  elseif(NOT SOMOD_SANITIZE MATCHES "address")
    message(FATAL_ERROR "SOMOD_BUILD_FUZZERS needs SOMOD_SANITIZE with address")
  endif()
  set(SOMOD_FUZZ_COVERAGE -fsanitize=fuzzer-no-link)
endif()
if(NOT SOMOD_SANITIZE STREQUAL "")
  if(NOT SOMOD_SANITIZE MATCHES "^(address|undefined|thread)(,(address|undefined|thread))*$")
    message(FATAL_ERROR "SOMOD_SANITIZE='${SOMOD_SANITIZE}': expected address, undefined or "
                        "thread, comma-separated")
  endif()
  set(SOMOD_SHARED OFF)
  # Undefined behaviour stops the program (a test fails) instead of printing and going on.
  add_compile_options(-fsanitize=${SOMOD_SANITIZE} -fno-sanitize-recover=all
    -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${SOMOD_SANITIZE})
endif()
if(SOMOD_SHARED)
  set(SOMOD_LIBRARY_TYPE SHARED)
else()
  set(SOMOD_LIBRARY_TYPE STATIC)
endif()

set(SOMOD_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(SOMOD_RESOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/resources)

add_subdirectory(formats)
target_compile_options(somod_formats PRIVATE ${SOMOD_FUZZ_COVERAGE})
if(SOMOD_BUILD_RUNTIME)
  add_subdirectory(runtime)
  target_compile_options(somod_runtime PRIVATE ${SOMOD_FUZZ_COVERAGE})
endif()
if(SOMOD_BUILD_MODELER)
  add_subdirectory(modeler)
endif()
# Use from other programs: the C API, the Python module, then installing and packaging.
if(SOMOD_BUILD_RUNTIME)
  add_subdirectory(runtime/c)
  if(SOMOD_BUILD_PYTHON)
    add_subdirectory(runtime/python)
  endif()
endif()
include(formats/cmake/package.cmake)

if(SOMOD_BUILD_TESTS OR SOMOD_BUILD_BENCHMARKS OR SOMOD_BUILD_FUZZERS)
  enable_testing()
  add_subdirectory(tests)
endif()
