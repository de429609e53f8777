set(classes
  vtkConnectivityResample
  vtkMeshAlignPowell
  vtkMeshAttack
  vtkMeshDistortion
  vtkMeshFileReader
  vtkMeshFileWriter
  vtkOBJMeshReader
  vtkOFFReader
  vtkOFFWriter
  vtkRobustXMLPolyDataReader
  vtkSpectralWatermarkEmbed
  vtkSpectralWatermarkExtract
  vtkWatermarkPatchFilter)

vtk_module_add_module(SpectralWatermark::Filters
  CLASSES         ${classes}
  SOURCES         swmPLYCheck.cxx swmReference.cxx swmVTKBridge.cxx
  PRIVATE_HEADERS swmPLYCheck.h swmReference.h swmVTKBridge.h)

# The core is compiled into this library; its static archive is a build-time detail only.
vtk_module_link(SpectralWatermark::Filters
  PRIVATE
    "$<BUILD_INTERFACE:swm_core>"
    EXPAT::EXPAT)
vtk_module_compile_options(SpectralWatermark::Filters PRIVATE ${swm_warning_flags})

# Expat 2.6 and its security backports defer reparsing; vtkRobustXMLPolyDataReader turns that
# off where the function exists.
include(CheckSymbolExists)
set(CMAKE_REQUIRED_INCLUDES "${EXPAT_INCLUDE_DIRS}")
set(CMAKE_REQUIRED_LIBRARIES "${EXPAT_LIBRARIES}")
check_symbol_exists(XML_SetReparseDeferralEnabled "expat.h" SWM_HAVE_XML_SETREPARSEDEFERRALENABLED)
unset(CMAKE_REQUIRED_INCLUDES)
unset(CMAKE_REQUIRED_LIBRARIES)
if (SWM_HAVE_XML_SETREPARSEDEFERRALENABLED)
  vtk_module_definitions(SpectralWatermark::Filters
    PRIVATE SWM_HAVE_XML_SETREPARSEDEFERRALENABLED)
endif ()
