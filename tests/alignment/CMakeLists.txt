pcl_kinematics_add_test(alignment
  SOURCES
    test_arap_deformation.cpp
    test_geodesic_correspondence.cpp
    test_geodesic_aligner.cpp
    test_aligner_real_data.cpp
  LIBS pcl_kinematics::alignment pcl_kinematics::synthetic pcl_kinematics::io Threads::Threads)
