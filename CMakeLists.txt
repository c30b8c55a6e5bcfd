cmake_minimum_required(VERSION 3.25)
project(seatfe VERSION 0.1.0 LANGUAGES CXX C
  DESCRIPTION "Finite elements for seating comfort")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SEATFE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SEATFE_BUILD_BENCH "Build benchmarks and timing programs" ON)
option(SEATFE_BUILD_HARNESS "Build the command-line tools" ON)
option(SEATFE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SEATFE_WERROR "Treat warnings as errors" OFF)
option(BUILD_SHARED_LIBS "Build libseatfe as a shared library" ON)
option(SEATFE_FUZZ "Build only the libFuzzer targets of the input readers (clang; fuzz/)" OFF)

include(GNUInstallDirs)

# toml++ (TOML files) and nlohmann/json (JSON frames), header-only, behind the io module
find_path(TOMLPP_INCLUDE_DIR toml++/toml.h REQUIRED)
find_path(NLOHMANN_JSON_INCLUDE_DIR nlohmann/json.hpp REQUIRED)

if(SEATFE_FUZZ)
  find_package(Eigen3 3.4 REQUIRED NO_MODULE)
  add_subdirectory(fuzz)
  return()
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
# SUNDIALS (KINSOL) and CHOLMOD stay behind the solve module: private to libseatfe
find_package(SUNDIALS 6 REQUIRED COMPONENTS kinsol nvecserial sunlinsolspfgmr)
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
# LAPACK and the BLAS (OpenBLAS on Debian) for the single-precision factorisation's kernels
find_package(LAPACK REQUIRED)
# Embree (contact search) stays behind the contact module
find_package(embree 3 REQUIRED)
# CGAL (Mesh_3, header-only) stays behind the generate module, in one translation unit
find_package(CGAL REQUIRED)
# zlib for the compressed VTU output, libpng for the pressure maps' images (io module)
find_package(ZLIB REQUIRED)
find_package(PNG REQUIRED)

add_library(seatfe_warnings INTERFACE)
target_compile_options(seatfe_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
  $<$<BOOL:${SEATFE_WERROR}>:-Werror>)
if(SEATFE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(libseatfe)
if(SEATFE_BUILD_HARNESS)
  add_subdirectory(lcmtypes)
  add_subdirectory(harness)
endif()
if(SEATFE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(SEATFE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# ---- install and package config -------------------------------------------
include(CMakePackageConfigHelpers)
install(EXPORT seatfeTargets NAMESPACE seatfe:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/seatfe)
configure_package_config_file(cmake/seatfeConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/seatfeConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/seatfe)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/seatfeConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/seatfeConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/seatfeConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/seatfe)
install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/seatfe)
