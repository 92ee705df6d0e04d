pcl_kinematics_add_benchmark(kinematics SOURCES bench_kinematics.cpp
  LIBS pcl_kinematics::kinematics pcl_kinematics::synthetic)
