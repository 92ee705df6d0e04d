pcl_kinematics_add_module(topology
  SOURCES
    src/histogram_correlation.cpp
    src/topology_segmenter.cpp
  PUBLIC_DEPS pcl_kinematics::geodesic
  PRIVATE_DEPS Threads::Threads)
