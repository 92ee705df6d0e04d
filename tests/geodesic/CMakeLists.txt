pcl_kinematics_add_test(geodesic SOURCES test_geodesic.cpp
  LIBS pcl_kinematics::geodesic pcl_kinematics::synthetic)
