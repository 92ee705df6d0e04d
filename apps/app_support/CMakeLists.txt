# What every command-line program shares: the progress bar, the error-to-exit-code rule and
# the layout of the sequence folders that programs write.
add_library(pcl_kinematics_app_support STATIC progress_bar.cpp app_main.cpp sequence_output.cpp)
target_include_directories(pcl_kinematics_app_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pcl_kinematics_app_support PUBLIC pcl_kinematics::common CLI11::CLI11)
# --version prints the project's version (project() in the top-level CMakeLists.txt).
target_compile_definitions(pcl_kinematics_app_support PRIVATE PCL_KINEMATICS_VERSION="${PROJECT_VERSION}")
pcl_kinematics_set_warnings(pcl_kinematics_app_support)
