pcl_kinematics_add_app(kinematic_eval SOURCES main.cpp
  LIBS pcl_kinematics::evaluation pcl_kinematics::io pcl_kinematics_app_support
       nlohmann_json::nlohmann_json)
