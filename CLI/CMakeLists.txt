
add_executable(spectral-watermark
  AttackCommand.cxx
  BenchCommand.cxx
  BenchReport.cxx
  BenchRobustness.cxx
  CommandSupport.cxx
  DemoCommand.cxx
  EmbedCommand.cxx
  ExtractCommand.cxx
  MetricsCommand.cxx
  PatchesCommand.cxx
  main.cxx)
target_link_libraries(spectral-watermark
  PRIVATE
    SpectralWatermark::Filters
    swm_core
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::CommonExecutionModel
    CLI11::CLI11
    nlohmann_json::nlohmann_json)
target_compile_definitions(spectral-watermark
  PRIVATE
    SWM_VERSION="${PROJECT_VERSION}"
    SWM_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/Data"
    SWM_SOURCE_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/Utilities/plot_benchmark.py")
target_compile_options(spectral-watermark PRIVATE ${swm_warning_flags})
# Installed, the program finds the module's library beside it, wherever the prefix is.
file(RELATIVE_PATH swm_bin_to_lib "${CMAKE_INSTALL_FULL_BINDIR}" "${CMAKE_INSTALL_FULL_LIBDIR}")
set_property(TARGET spectral-watermark APPEND PROPERTY INSTALL_RPATH "$ORIGIN/${swm_bin_to_lib}")
install(TARGETS spectral-watermark RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
install(FILES "${PROJECT_SOURCE_DIR}/Utilities/plot_benchmark.py"
  DESTINATION "${CMAKE_INSTALL_DATADIR}/SpectralWatermark")
# The bundled meshes: the demo and the benchmark read them.
install(DIRECTORY "${PROJECT_SOURCE_DIR}/Data/"
  DESTINATION "${CMAKE_INSTALL_DATADIR}/SpectralWatermark/Data")
