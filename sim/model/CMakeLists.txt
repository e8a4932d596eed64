# Tensegrity robot models from config/robots/*.yaml, validated (no Simbody, no DDS).
add_library(icosa_sim_model tensegrity_model.cpp model_origins.cpp model_validation.cpp
                                   model_overrides.cpp hull_faces.cpp rod_inertia.cpp)
add_library(icosa::sim_model ALIAS icosa_sim_model)
target_include_directories(icosa_sim_model PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(icosa_sim_model PUBLIC icosa::config icosa::sim_geometry)
icosa_strict(icosa_sim_model)
