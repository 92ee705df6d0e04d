# FLANN (Debian libflann-dev): PCL's FindFLANN module, on CMAKE_MODULE_PATH since the top
# level called find_package(PCL), wraps flann's own CMake config as FLANN::FLANN. Found here
# rather than at the top level so that only this module depends on it; the imported targets
# are made global so that static builds can name them from the modules that link this one.
if(NOT TARGET FLANN::FLANN)
  find_package(FLANN REQUIRED)
  foreach(flann_target FLANN::FLANN flann::flann_cpp flann::flann_cpp_s flann::flann flann::flann_s)
    if(TARGET ${flann_target})
      set_target_properties(${flann_target} PROPERTIES IMPORTED_GLOBAL TRUE)
    endif()
  endforeach()
endif()

# Step II (Mukasa et al. 2014, section 5): ARAP, geodesic-coordinate correspondence, leaf
# detection and tracking, closest points on a surface, and the GeodesicAligner on top of them.
pcl_kinematics_add_module(alignment
  SOURCES
    src/arap_deformation.cpp
    src/geodesic_correspondence.cpp
    src/leaf_detection.cpp
    src/surface_projection.cpp
    src/geodesic_aligner.cpp
  PUBLIC_DEPS pcl_kinematics::common pcl_kinematics::geodesic Eigen3::Eigen
  PRIVATE_DEPS FLANN::FLANN)
