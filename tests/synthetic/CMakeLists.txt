pcl_kinematics_add_test(synthetic SOURCES test_synthetic.cpp test_kinematic_synth.cpp
  LIBS pcl_kinematics::synthetic pcl_kinematics::io)
# The end-to-end test runs the program; build it first when the apps are built.
if(TARGET kinematic_synth)
  add_dependencies(test_synthetic kinematic_synth)
endif()
