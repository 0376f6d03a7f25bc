# Every third-party dependency, found once, exposed as a target. Debian 12's packages
# have a few quirks, handled here so the rest of the build only names targets:
# - Ipopt 3.11 ships no CMake config: pkg-config `ipopt` (its link line needs liblapack
#   and libblas, which scripts/setup installs).
# - OMPL 1.5 exports variables only and names boost libraries by path: wrapped in an
#   imported interface target modsynth::ompl.
# - FCL's target is plain `fcl`; urdfdom has no version file (no version asked);
#   NLopt::nlopt serves nlopt.hpp; yaml-cpp's target is plain `yaml-cpp`.
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(NLopt REQUIRED)
find_package(fcl REQUIRED)
find_package(urdfdom REQUIRED)
find_package(assimp REQUIRED)

pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
if(NOT TARGET modsynth::ipopt)
  add_library(modsynth::ipopt INTERFACE IMPORTED)
  target_link_libraries(modsynth::ipopt INTERFACE PkgConfig::IPOPT)
endif()

find_package(ompl REQUIRED)
if(NOT TARGET modsynth::ompl)
  add_library(modsynth::ompl INTERFACE IMPORTED)
  target_include_directories(modsynth::ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(modsynth::ompl INTERFACE ${OMPL_LIBRARIES})
endif()

if(NOT TARGET modsynth::urdfdom)
  add_library(modsynth::urdfdom INTERFACE IMPORTED)
  target_include_directories(modsynth::urdfdom SYSTEM INTERFACE ${urdfdom_INCLUDE_DIRS})
  target_link_libraries(modsynth::urdfdom INTERFACE ${urdfdom_LIBRARIES})
endif()

if(MODSYNTH_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(MODSYNTH_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()
