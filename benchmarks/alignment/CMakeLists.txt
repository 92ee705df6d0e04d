pcl_kinematics_add_benchmark(alignment
  SOURCES bench_alignment.cpp
  LIBS pcl_kinematics::alignment pcl_kinematics::synthetic)

# Optional comparison of the global-step solver with CHOLMOD (SuiteSparse, a Ceres dependency
# on Debian). Benchmark only: the library uses Eigen's own SimplicialLDLT.
find_path(PCL_KINEMATICS_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(PCL_KINEMATICS_CHOLMOD_LIBRARY cholmod)
if(PCL_KINEMATICS_CHOLMOD_INCLUDE_DIR AND PCL_KINEMATICS_CHOLMOD_LIBRARY)
  target_include_directories(bench_alignment SYSTEM PRIVATE ${PCL_KINEMATICS_CHOLMOD_INCLUDE_DIR})
  target_link_libraries(bench_alignment PRIVATE ${PCL_KINEMATICS_CHOLMOD_LIBRARY})
  target_compile_definitions(bench_alignment PRIVATE PCL_KINEMATICS_BENCH_CHOLMOD)
endif()
