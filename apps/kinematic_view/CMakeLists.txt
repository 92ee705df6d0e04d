pcl_kinematics_add_app(kinematic_view SOURCES main.cpp
  LIBS pcl_kinematics::visualization pcl_kinematics::io pcl_kinematics_app_support)
