pcl_kinematics_add_test(evaluation SOURCES test_evaluation.cpp LIBS pcl_kinematics::evaluation)
