paraview_add_plugin(SpectralWatermark
  VERSION            "${PROJECT_VERSION}"
  MODULES            SpectralWatermark::Filters
  SERVER_MANAGER_XML
    ConnectivityResample.xml
    MeshAlignPowell.xml
    MeshAttacks.xml
    MeshDistortion.xml
    OFFReader.xml
    SpectralWatermarkEmbed.xml
    SpectralWatermarkExtract.xml
    WatermarkPatchFilter.xml)

# ParaView assumes the plugin sits one folder below the libraries; ours is in ParaView's own
# layout (lib/paraview-X.Y/plugins/SpectralWatermark), so the installed plugin is told where
# the module's library is.
# What a packager put in CMAKE_INSTALL_RPATH is kept.
file(RELATIVE_PATH swm_plugin_to_lib
  "${CMAKE_INSTALL_PREFIX}/${SWM_PLUGIN_DESTINATION}/SpectralWatermark"
  "${CMAKE_INSTALL_FULL_LIBDIR}")
set_target_properties(SpectralWatermark PROPERTIES
  INSTALL_RPATH "$ORIGIN/${swm_plugin_to_lib};${CMAKE_INSTALL_RPATH}")
