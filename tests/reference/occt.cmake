# OpenCASCADE 7.6 from Debian: an independent NURBS implementation used only
# as a reference by tests and benchmarks, never linked into the application.
find_package(OpenCASCADE CONFIG QUIET COMPONENTS FoundationClasses ModelingData)
if(OpenCASCADE_FOUND AND NOT TARGET spatial_reference_occt)
  add_library(spatial_reference_occt INTERFACE)
  # Its targets carry no include directory; its CXX flags (-std=c++0x) are not used.
  target_include_directories(spatial_reference_occt SYSTEM INTERFACE ${OpenCASCADE_INCLUDE_DIR})
  target_link_libraries(spatial_reference_occt INTERFACE TKernel TKMath TKG3d TKGeomBase)
  add_library(spatial::reference_occt ALIAS spatial_reference_occt)
endif()
