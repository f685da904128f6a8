# OpenCASCADE 7.6 from Debian: an independent NURBS implementation and IGES
# reader used only as a reference by tests and benchmarks, never linked into
# the application.
# DataExchange needs the other components listed (Debian 12 packaging).
find_package(OpenCASCADE CONFIG QUIET COMPONENTS FoundationClasses ModelingData ModelingAlgorithms Visualization
             ApplicationFramework DataExchange)
if(OpenCASCADE_FOUND AND NOT TARGET spatial_reference_occt)
  add_library(spatial_reference_occt INTERFACE)
  # Its targets carry no include directory; its CXX flags (-std=c++0x) are not used.
  target_include_directories(spatial_reference_occt SYSTEM INTERFACE ${OpenCASCADE_INCLUDE_DIR})
  target_link_libraries(spatial_reference_occt INTERFACE TKernel TKMath TKG3d TKGeomBase)
  add_library(spatial::reference_occt ALIAS spatial_reference_occt)
  add_library(spatial_reference_occt_iges INTERFACE)
  target_link_libraries(spatial_reference_occt_iges INTERFACE spatial_reference_occt TKIGES TKXSBase TKBRep TKTopAlgo TKGeomAlgo TKShHealing)
  add_library(spatial::reference_occt_iges ALIAS spatial_reference_occt_iges)
endif()
