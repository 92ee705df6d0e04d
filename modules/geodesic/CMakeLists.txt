pcl_kinematics_add_module(geodesic
  SOURCES
    src/geodesic_distance.cpp
    src/farthest_point_sampling.cpp
    src/mu_function.cpp
  PUBLIC_DEPS pcl_kinematics::common
  PRIVATE_DEPS Threads::Threads)
