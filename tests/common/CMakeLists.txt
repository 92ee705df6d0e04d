pcl_kinematics_add_test(common SOURCES test_common.cpp LIBS pcl_kinematics::common pcl_kinematics::synthetic)
