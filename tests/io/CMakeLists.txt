pcl_kinematics_add_test(io
  SOURCES
    test_mesh_formats.cpp
    test_mesh_errors.cpp
    test_sequence_io.cpp
    test_skeleton_io.cpp
    test_bvh_io.cpp
    test_gltf_io.cpp
    test_rig_io.cpp
    test_kinematic_rig.cpp
    test_pcl_conversions.cpp
    test_point_cloud.cpp
  LIBS pcl_kinematics::io pcl_kinematics::synthetic nlohmann_json::nlohmann_json)
