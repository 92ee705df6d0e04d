pcl_kinematics_add_benchmark(io
  SOURCES bench_io.cpp
  LIBS pcl_kinematics::io pcl_kinematics::synthetic)
