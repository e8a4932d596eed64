# The state estimator's algorithms (docs/estimation.md): plain C++ and Eigen, no DDS. A
# component maps its RobotEstimate onto a topic.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
icosa_add_library(icosa_components_sensing_estimation
  SOURCES base_face_detector.cpp body_fit.cpp body_frame_imu.cpp estimation_epoch.cpp hull_geometry.cpp
          orientation_filter.cpp position_filter.cpp rod_tracker.cpp roll_odometry.cpp sensor_health.cpp
          shape_reconstruction.cpp
          estimator_core.cpp estimator_core_ground.cpp state_estimator.cpp
  PUBLIC icosa::sim_model Eigen3::Eigen)
