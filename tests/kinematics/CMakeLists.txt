pcl_kinematics_add_test(kinematics
  SOURCES test_rigid_motion.cpp test_surface_rigid_fit.cpp test_annulus_partition.cpp test_kinematic_cones.cpp test_bone_lengths.cpp test_joint_tree.cpp test_joint_carry.cpp test_rigid_area_split.cpp test_joint_area_split.cpp test_kinematic_estimator.cpp
  LIBS pcl_kinematics::kinematics pcl_kinematics::alignment pcl_kinematics::synthetic pcl_kinematics::evaluation)
