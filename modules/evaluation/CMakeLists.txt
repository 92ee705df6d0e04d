pcl_kinematics_add_module(evaluation
  SOURCES
    src/hungarian.cpp
    src/skeleton_metrics.cpp
    src/skeleton_evaluator.cpp
  PUBLIC_DEPS pcl_kinematics::common)
