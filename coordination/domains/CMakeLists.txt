# The coordination domains: POI fields (eq. 6.1), POI layouts, the cell grid used as the
# location map (eq. 6.2), and the bar problem (eq. 6.9).
add_library(icosa_coordination_domains bar_problem.cpp cell_grid.cpp poi_field.cpp
                                              poi_layout.cpp vec2.cpp)
add_library(icosa::coordination_domains ALIAS icosa_coordination_domains)
target_include_directories(icosa_coordination_domains PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(icosa_coordination_domains PUBLIC icosa::config)
icosa_strict(icosa_coordination_domains)
