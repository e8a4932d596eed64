# Tensegrity robot models from config/robots/*.yaml, validated (no Simbody, no DDS).
icosa_add_library(icosa_sim_model
  SOURCES tensegrity_model.cpp model_origins.cpp model_validation.cpp model_overrides.cpp
          hull_faces.cpp rod_inertia.cpp
  PUBLIC icosa::sim_config icosa::sim_geometry)
