# The state estimator's algorithms are DDS-free: one binary, its cases in parallel.
icosa_add_gtest(test_components_sensing_estimation NO_DDS
  LIBS icosa::components_sensing_estimation icosa::sim_sensors
  SOURCES estimation/test_orientation_filter.cpp estimation/test_base_face.cpp
          estimation/test_roll_odometry.cpp estimation/test_state_estimator.cpp
          estimation/test_health.cpp estimation/test_estimation_in_world.cpp
          estimation/test_shape_reconstruction.cpp)
target_compile_definitions(test_components_sensing_estimation PRIVATE
  ICOSA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The state estimator component over real Fast DDS, and the guard that keeps controllers off
# ground_truth.
icosa_add_gtest(test_state_estimator_component LIBS icosa::components SOURCES
  test_ground_truth_guard.cpp test_state_estimator_component.cpp)
target_compile_definitions(test_state_estimator_component PRIVATE
  ICOSA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The headless sensing trials' report and trial set, without physics.
icosa_add_gtest(test_components_sensing_headless NO_DDS
  LIBS icosa::components_sensing_headless nlohmann_json::nlohmann_json
  SOURCES headless/test_sensing_report.cpp headless/test_sampled_truth_senses.cpp
  headless/test_estimated_senses.cpp)
