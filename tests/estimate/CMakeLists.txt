# kinematic_estimate end to end: the program as a user runs it.
pcl_kinematics_add_test(estimate SOURCES test_kinematic_estimate.cpp LIBS pcl_kinematics::io nlohmann_json::nlohmann_json)
