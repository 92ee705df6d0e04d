pcl_kinematics_add_test(topology SOURCES test_topology.cpp
  LIBS pcl_kinematics::topology pcl_kinematics::synthetic)
