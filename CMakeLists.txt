cmake_minimum_required(VERSION 3.25)
project(modsynth VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MODSYNTH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MODSYNTH_BUILD_TESTS "Build the test suite" ON)
option(MODSYNTH_BUILD_BENCH "Build the Google Benchmark programs" ON)
set(MODSYNTH_THREE_JS "${PROJECT_BINARY_DIR}/npm/node_modules/three/build/three.module.min.js" CACHE FILEPATH
    "three.js ES module compiled into design_K.html (scripts/setup installs it; empty: no HTML view)")

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(ModsynthWarnings)
include(ModsynthDependencies)
include(ModsynthEmbed)
include(ModsynthArea)

add_subdirectory(src)
add_subdirectory(apps/modsynth)

if(MODSYNTH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MODSYNTH_BUILD_BENCH)
  add_subdirectory(bench)
endif()
