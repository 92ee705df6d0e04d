# One folder per command-line program; every binary lands in <build>/apps.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/apps)

# pcl_kinematics_add_app(<name> SOURCES ... LIBS ...)
function(pcl_kinematics_add_app name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} CLI11::CLI11)
  pcl_kinematics_set_warnings(${name})
  install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()

file(GLOB app_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS app_dirs)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    # The binaries go to <build>/apps/<name>, so each folder builds in <name>.build.
    get_filename_component(app ${dir} NAME)
    add_subdirectory(${dir} ${CMAKE_CURRENT_BINARY_DIR}/${app}.build)
  endif()
endforeach()
