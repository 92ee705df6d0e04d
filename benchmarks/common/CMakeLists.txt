pcl_kinematics_add_benchmark(common SOURCES bench_common.cpp LIBS pcl_kinematics::common pcl_kinematics::synthetic)
