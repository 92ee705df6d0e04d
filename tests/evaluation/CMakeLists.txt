pcl_kinematics_add_test(evaluation
  SOURCES test_evaluation.cpp test_kinematic_eval.cpp
  LIBS pcl_kinematics::evaluation nlohmann_json::nlohmann_json)
# test_kinematic_eval.cpp runs the built program.
if(TARGET kinematic_eval)
  add_dependencies(test_evaluation kinematic_eval)
endif()
