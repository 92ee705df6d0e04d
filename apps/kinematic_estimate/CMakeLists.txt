pcl_kinematics_add_app(kinematic_estimate
  SOURCES main.cpp run_report.cpp kinematics_stage.cpp
  LIBS pcl_kinematics::topology pcl_kinematics::alignment pcl_kinematics::kinematics pcl_kinematics::io pcl_kinematics::synthetic
       pcl_kinematics_app_support nlohmann_json::nlohmann_json)
