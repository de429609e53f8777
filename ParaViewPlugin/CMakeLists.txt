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
