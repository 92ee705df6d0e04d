# A project outside pcl_kinematics that uses the installed library, as a user's would:
#   cmake -S examples/consumer -B consumer -DCMAKE_PREFIX_PATH=<install prefix>
cmake_minimum_required(VERSION 3.16)
project(pcl_kinematics_consumer LANGUAGES C CXX)

find_package(pcl_kinematics REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE pcl_kinematics::io)
