pcl_kinematics_add_test(topology SOURCES test_topology.cpp test_topology_sequences.cpp
  LIBS pcl_kinematics::topology pcl_kinematics::synthetic pcl_kinematics::io)
