pcl_kinematics_add_test(common SOURCES test_common.cpp test_surface_denoiser.cpp LIBS pcl_kinematics::common pcl_kinematics::synthetic)
