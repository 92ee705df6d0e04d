pcl_kinematics_add_module(io
  SOURCES
    src/file_access.cpp
    src/ply_format.cpp
    src/obj_format.cpp
    src/off_format.cpp
    src/stl_format.cpp
    src/mesh_io.cpp
    src/sequence_io.cpp
    src/skeleton_io.cpp
    src/skeleton_animation.cpp
    src/bvh_io.cpp
    src/gltf_io.cpp
    src/rig_io.cpp
    src/pcl_conversions.cpp
    src/point_cloud_io.cpp
    src/point_cloud_mesher.cpp
    src/text_file.cpp
  # pcl_conversions.h is a public header that includes PCL's mesh and cloud types, so
  # pcl_common is public; its imported include directories reach users as SYSTEM.
  PUBLIC_DEPS pcl_kinematics::common pcl_common
  PRIVATE_DEPS pcl_io pcl_kdtree pcl_surface nlohmann_json::nlohmann_json Threads::Threads)
