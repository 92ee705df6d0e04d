pcl_kinematics_add_test(alignment
  SOURCES
    test_arap_deformation.cpp
    test_geodesic_correspondence.cpp
    test_geodesic_aligner.cpp
  LIBS pcl_kinematics::alignment pcl_kinematics::synthetic Threads::Threads)
