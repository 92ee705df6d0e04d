# pcl_kinematics_add_module(<name> SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
#
# Builds modules/<name> as target pcl_kinematics_<name> with the alias pcl_kinematics::<name>,
# public headers under modules/<name>/include, and install/export rules.
function(pcl_kinematics_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  set(target pcl_kinematics_${name})
  add_library(${target} ${ARG_SOURCES})
  add_library(pcl_kinematics::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES
    EXPORT_NAME ${name}
    POSITION_INDEPENDENT_CODE ON
    VERSION ${PROJECT_VERSION}
    SOVERSION ${PROJECT_VERSION_MAJOR})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(${target} PUBLIC cxx_std_17)
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  pcl_kinematics_set_warnings(${target})
  install(TARGETS ${target} EXPORT pcl_kinematicsTargets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()

# Installs the exported targets and pcl_kinematicsConfig.cmake so that
# find_package(pcl_kinematics) works against the installed tree.
function(pcl_kinematics_install_package)
  include(CMakePackageConfigHelpers)
  set(config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/pcl_kinematics)
  install(EXPORT pcl_kinematicsTargets NAMESPACE pcl_kinematics:: DESTINATION ${config_dir})
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/pcl_kinematicsConfig.cmake.in
    ${PROJECT_BINARY_DIR}/pcl_kinematicsConfig.cmake INSTALL_DESTINATION ${config_dir})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/pcl_kinematicsConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/pcl_kinematicsConfig.cmake
    ${PROJECT_BINARY_DIR}/pcl_kinematicsConfigVersion.cmake DESTINATION ${config_dir})
endfunction()
