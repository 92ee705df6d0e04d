pcl_kinematics_add_benchmark(geodesic SOURCES bench_geodesic.cpp
  LIBS pcl_kinematics::geodesic pcl_kinematics::io pcl_kinematics::synthetic)
