# The coordination domains: POI fields (eq. 6.1), POI layouts, the cell grid used as the
# location map (eq. 6.2), and the bar problem (eq. 6.9).
icosa_add_library(icosa_coordination_domains
  SOURCES bar_problem.cpp cell_grid.cpp poi_field.cpp poi_layout.cpp vec2.cpp
  PUBLIC icosa::sim_config)
