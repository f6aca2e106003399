# fsdyn_flex: the flexible spinning rig (docs/reference/flexible-rig.md): FE beams in a floating frame,
# the seed's sequential implicit-explicit Newmark integrator, modal analysis, liquid coupling interface.
file(GLOB FSDYN_FLEX_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(fsdyn_flex STATIC ${FSDYN_FLEX_SOURCES})
target_link_libraries(fsdyn_flex PUBLIC fsdyn_common)
