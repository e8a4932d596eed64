# The state estimator's algorithms are DDS-free: one binary, its cases in parallel.
icosa_add_gtest(test_components_sensing_estimation NO_DDS
  LIBS icosa::components_sensing_estimation
  SOURCES estimation/test_orientation_filter.cpp estimation/test_base_face.cpp
          estimation/test_roll_odometry.cpp estimation/test_state_estimator.cpp
          estimation/test_health.cpp)
