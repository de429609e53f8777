# SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.16)

project(SpectralWatermark
  VERSION 0.1.0
  DESCRIPTION "Robust spectral watermarks for triangle meshes (VTK module, ParaView plugin, Python)"
  LANGUAGES C CXX)

if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# VTK's module system makes static modules unless asked otherwise; the plugin and the
# Python package need shared ones.
option(BUILD_SHARED_LIBS "Build shared libraries" ON)
option(SWM_BUILD_PARAVIEW_PLUGIN "Build the ParaView plugin (needs ParaView 5.11 or later)" ON)
option(SWM_WRAP_PYTHON "Build the spectralwatermark Python package" ON)
option(SWM_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(SWM_SANITIZE
  "Build with AddressSanitizer (leak checks included) and UndefinedBehaviorSanitizer; with clang, also the libFuzzer targets"
  OFF)
include(CTest)

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

set(swm_warning_flags -Wall -Wextra)
if (SWM_WARNINGS_AS_ERRORS)
  list(APPEND swm_warning_flags -Werror)
endif ()

if (SWM_SANITIZE)
  # Everything built here is instrumented; VTK and the other system libraries are not.
  set(swm_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined)
  add_compile_options(${swm_sanitizers} -fno-omit-frame-pointer)
  add_link_options(${swm_sanitizers})
  if (CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    add_compile_options(-fsanitize=fuzzer-no-link)
  endif ()
endif ()

# ParaView brings its own VTK. Its exported VTK::mpi target refers to MPI::MPI_C, so MPI must
# be found first, and naming components keeps ParaView from checking optional ones it lacks.
# CMake 3.31 (Debian 13) warns, inside VTK's vtkModule.cmake, of an empty SUBDIR argument; its
# new behaviour (an empty value rather than none) reads the same there.
if (POLICY CMP0174)
  cmake_policy(SET CMP0174 NEW)
endif ()
include("${CMAKE_CURRENT_SOURCE_DIR}/CMake/swmPythonTargets.cmake")
if (SWM_BUILD_PARAVIEW_PLUGIN)
  swm_define_python_targets(ParaView)
  find_package(MPI COMPONENTS C)
  find_package(ParaView 5.11 REQUIRED COMPONENTS RemotingServerManager RemotingCore)
else ()
  swm_define_python_targets(VTK)
  if (SWM_WRAP_PYTHON)
    # A plain VTK's VTK::Python target links Python3::Module, which its configuration leaves to
    # the project to find (Debian 13's python3-vtk9).
    find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
  endif ()
endif ()
find_package(VTK REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonMisc CommonTransforms
  FiltersCore FiltersGeneral FiltersModeling ParallelCore
  FiltersSources IOCore IOGeometry IOLegacy IOPLY IOXML IOXMLParser
  # `batch` spreads its files over MPI ranks where VTK has MPI (ParaView's does).
  OPTIONAL_COMPONENTS ParallelMPI)
message(STATUS "Building against VTK ${VTK_VERSION}")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Spectra 1.0 REQUIRED)
find_package(EXPAT REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(Sodium REQUIRED IMPORTED_TARGET libsodium>=1.0.12)

add_subdirectory(Core)

# Three VTK modules, as VTK keeps IO apart from algorithms: Common (the filters' base class and
# what the modules share), IO (readers and writers) and Filters (the watermarking filters).
set(swm_module_names SpectralWatermark::Common SpectralWatermark::IO SpectralWatermark::Filters)
# Where the targets, module-properties and package configuration files are installed.
set(swm_cmake_destination "${CMAKE_INSTALL_LIBDIR}/cmake/SpectralWatermark")
vtk_module_scan(
  MODULE_FILES
    "${CMAKE_CURRENT_SOURCE_DIR}/Common/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/IO/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module"
  REQUEST_MODULES  ${swm_module_names}
  PROVIDES_MODULES swm_modules
  ENABLE_TESTS     OFF)
vtk_module_build(
  MODULES             ${swm_modules}
  INSTALL_EXPORT      SpectralWatermark
  ARCHIVE_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/SpectralWatermark"
  CMAKE_DESTINATION   "${swm_cmake_destination}"
  VERSION             "${PROJECT_VERSION}")

# Installed, each module finds the core library beside it: an application's RUNPATH reaches only
# the libraries it links itself, not those its libraries need.
foreach (swm_module_target IN ITEMS Common IO Filters)
  set_property(TARGET "${swm_module_target}" APPEND PROPERTY INSTALL_RPATH "$ORIGIN")
endforeach ()

# find_package(SpectralWatermark) for VTK applications, after `cmake --install` (examples/cxx).
include("${CMAKE_CURRENT_SOURCE_DIR}/CMake/swmPackageConfig.cmake")

if (SWM_BUILD_PARAVIEW_PLUGIN)
  paraview_plugin_scan(
    PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/ParaViewPlugin/paraview.plugin"
    PROVIDES_PLUGINS  swm_plugins
    ENABLE_BY_DEFAULT ON)
  # ParaView's own layout: with the prefix /usr the plugin lands beside Debian's ParaView
  # plugins; elsewhere PV_PLUGIN_PATH names the folder.
  set(SWM_PLUGIN_DESTINATION
    "${CMAKE_INSTALL_LIBDIR}/paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins"
    CACHE STRING "Where the ParaView plugin goes, relative to the build and install prefixes")
  paraview_plugin_build(
    RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
    LIBRARY_DESTINATION "${SWM_PLUGIN_DESTINATION}"
    PLUGINS             ${swm_plugins})
endif ()

if (SWM_WRAP_PYTHON)
  add_subdirectory(Wrapping/Python)
endif ()

add_subdirectory(CLI)
add_subdirectory(Benchmarks)

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
