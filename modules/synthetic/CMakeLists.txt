pcl_kinematics_add_module(synthetic
  SOURCES
    src/primitives.cpp
  PUBLIC_DEPS pcl_kinematics::common)
