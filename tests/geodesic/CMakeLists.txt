pcl_kinematics_add_test(geodesic SOURCES test_geodesic.cpp test_mu_on_bodies.cpp
  LIBS pcl_kinematics::geodesic pcl_kinematics::synthetic pcl_kinematics::io)
