# The binary goes to <build>/apps/kinematic_eval. If apps/CMakeLists.txt gives this folder's own
# build files that same path, the link cannot write the binary: skip the program rather than
# break every build (the fix belongs in apps/CMakeLists.txt: add_subdirectory(<dir> <name>.build)).
if(CMAKE_CURRENT_BINARY_DIR STREQUAL "${CMAKE_BINARY_DIR}/apps/kinematic_eval")
  message(WARNING "kinematic_eval is not built: its build folder ${CMAKE_CURRENT_BINARY_DIR} "
                  "is also the path of the binary; apps/CMakeLists.txt must add app folders "
                  "with a separate binary directory")
  return()
endif()

pcl_kinematics_add_app(kinematic_eval SOURCES main.cpp
  LIBS pcl_kinematics::evaluation pcl_kinematics::io pcl_kinematics_app_support
       nlohmann_json::nlohmann_json)
