cmake_minimum_required(VERSION 3.20)
project(medialoop VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# MEDIALOOP_SANITIZE=address  -> ASan + UBSan;  =thread -> TSan.
set(MEDIALOOP_SANITIZE "" CACHE STRING "Sanitizer build: '', 'address' or 'thread'")
if(MEDIALOOP_SANITIZE STREQUAL "address")
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
elseif(MEDIALOOP_SANITIZE STREQUAL "thread")
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
elseif(NOT MEDIALOOP_SANITIZE STREQUAL "")
  message(FATAL_ERROR "MEDIALOOP_SANITIZE must be empty, 'address' or 'thread'")
endif()

# MEDIALOOP_FUZZ=ON: libFuzzer targets only (tests/fuzz, clang), ASan + UBSan; see scripts/fuzz.sh.
option(MEDIALOOP_FUZZ "Build only the libFuzzer targets in tests/fuzz (clang)" OFF)
if(MEDIALOOP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "MEDIALOOP_FUZZ=ON needs clang (libFuzzer is part of clang), not "
      "${CMAKE_CXX_COMPILER_ID}: configure a fresh build folder with CC=clang CXX=clang++ (scripts/fuzz.sh does)")
  endif()
  if(NOT MEDIALOOP_SANITIZE STREQUAL "")
    message(FATAL_ERROR "MEDIALOOP_FUZZ=ON brings its own sanitizers: leave MEDIALOOP_SANITIZE empty")
  endif()
  # Coverage instrumentation everywhere; the fuzz executables link libFuzzer's main.
  # float-cast-overflow and signed-integer-overflow stay recoverable only so that
  # tests/fuzz/ubsan.supp can silence two known, harmless reports inside Debian's CGAL
  # (File_scanner_OFF.h casts a negative facet size read as double to size_t, then rejects the
  # file; File_header_OFF_impl.h doubles the unused edge count in int); fuzz.sh halts on every
  # other report (halt_on_error=1), recoverable or not.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fsanitize-recover=float-cast-overflow,signed-integer-overflow -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

option(MEDIALOOP_BUILD_EXPLORER "Build the GLFW/OSMesa explorer" ON)
option(MEDIALOOP_BUILD_TESTS "Build the GoogleTest suite" ON)

# Warnings apply to our targets only; third-party headers are included as SYSTEM.
set(MEDIALOOP_WARNINGS -Wall -Wextra)

# OpenSubdiv through cmake/FindMedialoopOpenSubdiv.cmake (Debian's OpenSubdivConfig.cmake names
# a static library the package does not ship); the installed package uses the same module.
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
find_package(MedialoopOpenSubdiv REQUIRED)
find_package(CGAL REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(Boost REQUIRED)
find_package(TBB REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(core)
if(MEDIALOOP_FUZZ)
  # The fuzz build needs only the core layers: no apps, no tests.
  add_subdirectory(tests/fuzz)
  return()
endif()
add_subdirectory(app)
# The Python module (python/, pybind11): MEDIALOOP_PYTHON, on when pybind11 is found.
add_subdirectory(python)

if(MEDIALOOP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  # The installed package and the Python module, tested from outside the build (issue 24).
  add_subdirectory(examples)
endif()
