# The VTK-free core. It is linked into the VTK module and into the core unit tests.
add_library(swm_core STATIC
  swm/Alignment.cxx
  swm/Attacks.cxx
  swm/ChipSequence.cxx
  swm/Dijkstra.cxx
  swm/Embedding.cxx
  swm/Extraction.cxx
  swm/Geometry.cxx
  swm/KeyFile.cxx
  swm/Kirchhoff.cxx
  swm/MeshGraph.cxx
  swm/MSDM2.cxx
  swm/Message.cxx
  swm/Parallel.cxx
  swm/PatchLayout.cxx
  swm/Resampling.cxx
  swm/SignedDistance.cxx
  swm/Spectrum.cxx
  swm/SpectrumCache.cxx
  swm/SpectrumSlicing.cxx
  swm/SurfaceDistance.cxx
  swm/TriangleBVH.cxx
  swm/WatermarkLayout.cxx)
target_include_directories(swm_core PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
find_package(Threads REQUIRED)
find_package(NLopt REQUIRED CONFIG)
target_link_libraries(swm_core
  PUBLIC Eigen3::Eigen Threads::Threads
  PRIVATE Spectra::Spectra PkgConfig::Sodium NLopt::nlopt)
target_compile_options(swm_core PRIVATE ${swm_warning_flags})
