pcl_kinematics_add_app(kinematic_synth SOURCES main.cpp
  LIBS pcl_kinematics::synthetic pcl_kinematics::io pcl_kinematics_app_support)
