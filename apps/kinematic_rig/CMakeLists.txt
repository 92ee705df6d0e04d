pcl_kinematics_add_app(kinematic_rig SOURCES main.cpp LIBS pcl_kinematics::io pcl_kinematics_app_support)
