pcl_kinematics_add_test(synthetic SOURCES test_synthetic.cpp LIBS pcl_kinematics::synthetic)
