# SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
# SPDX-License-Identifier: BSD-3-Clause
find_package(GTest REQUIRED)
include(GoogleTest)
# The wrapping finds the Python that VTK was built with; without it, any Python runs the
# script tests.
if (NOT Python3_EXECUTABLE)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
endif ()

set(SWM_DATA_DIR "${PROJECT_SOURCE_DIR}/Data")
# Figures the README quotes, written by the tests that measure them (see swmFigures.h).
set(SWM_FIGURES_DIR "${CMAKE_BINARY_DIR}/Testing/Figures")
file(MAKE_DIRECTORY "${SWM_FIGURES_DIR}")
set(SWM_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/Data")

# Core unit tests: the VTK-free algorithms on synthetic meshes with known answers.
add_executable(swmCoreTests
  Core/TestAlignment.cxx
  Core/TestAttacks.cxx
  Core/TestCarrier.cxx
  Core/TestChannelCode.cxx
  Core/TestChannelMeasurement.cxx
  Core/TestChipSequence.cxx
  Core/TestDepartures.cxx
  Core/TestDijkstra.cxx
  Core/TestDistributedFor.cxx
  Core/TestEmbedding.cxx
  Core/TestExtraction.cxx
  Core/TestKeyFile.cxx
  Core/TestMeshGraph.cxx
  Core/TestMessage.cxx
  Core/TestMSDM2.cxx
  Core/TestPatchLayout.cxx
  Core/TestSignedDistance.cxx
  Core/TestSpectrum.cxx
  Core/TestSurfaceDistance.cxx
  Core/TestTriangleBVH.cxx
  Core/TestUniformGrid.cxx)
target_link_libraries(swmCoreTests PRIVATE swm_core GTest::gtest_main)
target_include_directories(swmCoreTests
  PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/Core" "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(swmCoreTests
  PRIVATE SWM_DATA_DIR="${SWM_DATA_DIR}" SWM_FIGURES_DIR="${SWM_FIGURES_DIR}")
target_compile_options(swmCoreTests PRIVATE ${swm_warning_flags})
gtest_discover_tests(swmCoreTests
  TEST_PREFIX "core."
  PROPERTIES LABELS "core")

# Filter-level tests: the VTK classes on the bundled meshes.
add_executable(swmFilterTests
  Cxx/TestAlignmentPipeline.cxx
  Cxx/TestAttackTable.cxx
  Cxx/TestBadInputMatrix.cxx
  Cxx/TestMeshAttack.cxx
  Cxx/TestMeshDistortion.cxx
  Cxx/TestMeshFileIO.cxx
  Cxx/TestOFFMeshReader.cxx
  Cxx/TestPieceMerge.cxx
  Cxx/TestProgressAndAbort.cxx
  Cxx/TestRobustXMLPolyDataReader.cxx
  Cxx/TestSpectralWatermarkEmbed.cxx
  Cxx/TestSpectralWatermarkExtract.cxx
  Cxx/TestThreadDeterminism.cxx
  Cxx/TestWatermarkCarrier.cxx
  Cxx/TestWatermarkPatchFilter.cxx)
target_link_libraries(swmFilterTests
  PRIVATE
    SpectralWatermark::Filters
    SpectralWatermark::IO
    SpectralWatermark::Common
    swm_core
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::CommonExecutionModel
    VTK::FiltersCore
    VTK::FiltersGeneral
    VTK::FiltersModeling
    VTK::FiltersSources
    VTK::IOLegacy
    VTK::IOXML
    VTK::IOXMLParser
    GTest::gtest_main)
target_include_directories(swmFilterTests
  PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/Cxx" "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(swmFilterTests
  PRIVATE
    SWM_DATA_DIR="${SWM_DATA_DIR}"
    SWM_FIGURES_DIR="${SWM_FIGURES_DIR}"
    SWM_TEST_DATA_DIR="${SWM_TEST_DATA_DIR}")
target_compile_options(swmFilterTests PRIVATE ${swm_warning_flags})
# The ParaView proxies generated from the attack table are checked against it.
if (SWM_BUILD_PARAVIEW_PLUGIN)
  target_compile_definitions(swmFilterTests
    PRIVATE SWM_ATTACK_PROXIES_XML="${CMAKE_BINARY_DIR}/ParaViewPlugin/MeshAttacks.xml")
  add_dependencies(swmFilterTests swm_attack_proxies_xml)
endif ()
gtest_discover_tests(swmFilterTests
  TEST_PREFIX "filters."
  PROPERTIES LABELS "filters"
  DISCOVERY_TIMEOUT 60)

# The core's work distribution on real MPI ranks, and the filters that share their patches.
if (TARGET VTK::ParallelMPI AND MPIEXEC_EXECUTABLE)
  add_executable(swmMPITests Cxx/TestControllerDistribution.cxx)
  target_link_libraries(swmMPITests
    PRIVATE
      SpectralWatermark::Filters
      SpectralWatermark::Common
      swm_core
      VTK::CommonCore
      VTK::CommonDataModel
      VTK::FiltersSources
      VTK::ParallelCore
      VTK::ParallelMPI
      GTest::gtest)
  target_compile_options(swmMPITests PRIVATE ${swm_warning_flags})
  add_test(NAME mpi.ControllerDistribution
    COMMAND "${MPIEXEC_EXECUTABLE}" ${MPIEXEC_NUMPROC_FLAG} 2 "$<TARGET_FILE:swmMPITests>")
  set_tests_properties(mpi.ControllerDistribution PROPERTIES
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1" LABELS "mpi"
    TIMEOUT 300)
endif ()

add_subdirectory(Python)
add_subdirectory(CommandLine)
# With or without Python wrapping: the parts that need it are left out then.
add_subdirectory(Install)
add_subdirectory(Docs)
if (SWM_SANITIZE AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  add_subdirectory(Fuzz)
endif ()
