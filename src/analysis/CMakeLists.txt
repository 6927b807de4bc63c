# hvisim_analysis: fragments, projectile, plate holes, debris cloud and energy partition of a
# snapshot (works on snapshot data only, so that any method's output can be analysed), and the
# call of the figure script.
add_library(hvisim_analysis scene.cpp proximity.cpp fragments.cpp plate_hole.cpp projectile.cpp
                            plate_damage.cpp debris_cloud.cpp impact_analysis.cpp figures.cpp)
target_include_directories(hvisim_analysis PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(hvisim_analysis PRIVATE
  HVISIM_FIGURES_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/figures/make_figures.py")
target_link_libraries(hvisim_analysis PUBLIC hvisim_io
                                      PRIVATE tomlplusplus::tomlplusplus fmt::fmt hvisim_warnings)
