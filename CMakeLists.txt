cmake_minimum_required(VERSION 3.25)
project(demcal VERSION 0.1.0 DESCRIPTION "DEM material calibration toolchain" LANGUAGES CXX)

# Release unless asked otherwise: calibration runs hundreds of simulations.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# Determinism: no fused multiply-add contraction, so results do not depend on the compiler's choice.
add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-ffp-contract=off> -Wall -Wextra)
# GCC 12 at -O2 flags std::string's own assign and insert with -Wrestrict (GCC bug 105329, a false
# positive inside libstdc++): silenced for that compiler only, so real warnings stay visible.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12
   AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wno-restrict>)
endif()

option(DEMCAL_BUILD_TESTS "Build the Catch2 test suite" ON)
option(DEMCAL_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
include(cmake/DemcalModule.cmake)

find_package(tinyxml2 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Ceres REQUIRED)
find_package(Boost 1.74 REQUIRED)

add_subdirectory(io)
add_subdirectory(refsolver)
add_subdirectory(libcalib)
if(NOT DEMCAL_FUZZ)
  find_package(CLI11 REQUIRED)
  add_subdirectory(tools)
endif()

if(DEMCAL_FUZZ)
  add_subdirectory(tests/fuzz)
elseif(DEMCAL_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()

# The installed CMake package: find_package(demcal) gives demcal::io, demcal::refsolver, demcal::calib.
install(EXPORT demcalTargets NAMESPACE demcal:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/demcal)
configure_package_config_file(cmake/demcalConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/demcalConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/demcal)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/demcalConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/demcalConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/demcalConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/demcal)
