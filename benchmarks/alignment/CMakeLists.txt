pcl_kinematics_add_benchmark(alignment
  SOURCES bench_alignment.cpp
  LIBS pcl_kinematics::alignment pcl_kinematics::synthetic pcl_kinematics::io)

# Optional comparison of the global-step solver with CHOLMOD (SuiteSparse, a Ceres dependency
# on Debian). Benchmark only: the library uses Eigen's own SimplicialLDLT.
find_path(PCL_KINEMATICS_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(PCL_KINEMATICS_CHOLMOD_LIBRARY cholmod)
if(PCL_KINEMATICS_CHOLMOD_INCLUDE_DIR AND PCL_KINEMATICS_CHOLMOD_LIBRARY)
  target_include_directories(bench_alignment SYSTEM PRIVATE ${PCL_KINEMATICS_CHOLMOD_INCLUDE_DIR})
  target_link_libraries(bench_alignment PRIVATE ${PCL_KINEMATICS_CHOLMOD_LIBRARY})
  target_compile_definitions(bench_alignment PRIVATE PCL_KINEMATICS_BENCH_CHOLMOD)
endif()

# Optional: ARAP side by side with CGAL's Surface_mesh_deformation (Debian libcgal-dev, not in
# scripts/setup.sh). CGAL is GPL: it is used by this separate benchmark program only and never
# linked into a library. Built only where CGAL is installed.
find_package(CGAL QUIET)
if(CGAL_FOUND)
  include(CGAL_Eigen3_support)
  if(TARGET CGAL::Eigen3_support)
    pcl_kinematics_add_benchmark(alignment_cgal
      SOURCES bench_alignment_cgal.cpp
      LIBS pcl_kinematics::alignment pcl_kinematics::synthetic pcl_kinematics::io CGAL::CGAL CGAL::Eigen3_support)
  endif()
endif()
