# Accuracy and speed of our geodesics against CGAL's exact polyhedral shortest paths and heat
# method. CGAL is GPL: it is used by this measuring program only, never by a library target.
# Built only where CGAL is installed (Debian libcgal-dev, installed by scripts/setup.sh).
find_package(CGAL QUIET)
if(NOT CGAL_FOUND)
  message(STATUS "CGAL not found: geodesic_oracle is not built")
  return()
endif()
add_executable(geodesic_oracle geodesic_oracle.cpp)
target_link_libraries(geodesic_oracle PRIVATE CGAL::CGAL Eigen3::Eigen pcl_kinematics::geodesic pcl_kinematics::io)
target_compile_definitions(geodesic_oracle PRIVATE CGAL_EIGEN3_ENABLED
  PCL_KINEMATICS_DATA_DIR="${PCL_KINEMATICS_DATA_DIR}")
