# Tensegrity robot models from config/robots/*.yaml, validated (no Simbody, no DDS).
add_library(icosa_sim_model STATIC tensegrity_model.cpp model_origins.cpp model_validation.cpp
                                   model_overrides.cpp hull_faces.cpp rod_inertia.cpp)
add_library(icosa::sim_model ALIAS icosa_sim_model)
target_include_directories(icosa_sim_model PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(icosa_sim_model PUBLIC icosa::config icosa::sim_geometry)
# robots_directory() falls back to the source tree's presets ($ICOSA_CONFIG_DIR overrides).
target_compile_definitions(icosa_sim_model PUBLIC
                           ICOSA_SOURCE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
icosa_strict(icosa_sim_model)
