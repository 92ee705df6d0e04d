# A project outside pcl_kinematics that uses the installed library, as a user's would:
#   cmake -S examples/consumer -B consumer -DCMAKE_PREFIX_PATH=<install prefix>
cmake_minimum_required(VERSION 3.16)
project(pcl_kinematics_consumer LANGUAGES C CXX)

find_package(pcl_kinematics REQUIRED)

add_executable(consumer main.cpp)
# Every module, so that the package is checked to carry each one's dependencies.
target_link_libraries(consumer PRIVATE
  pcl_kinematics::io pcl_kinematics::topology pcl_kinematics::alignment
  pcl_kinematics::kinematics pcl_kinematics::synthetic pcl_kinematics::evaluation
  pcl_kinematics::visualization)
