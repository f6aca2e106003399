# fsdyn_rig: rigid spinning rig with two-pendulum slosh (docs/reference/rigid-pendulum.md), its linear
# stability analysis and parameter sweeps. Eigen + std only.
file(GLOB FSDYN_RIG_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(fsdyn_rig STATIC ${FSDYN_RIG_SOURCES})
target_link_libraries(fsdyn_rig PUBLIC fsdyn_common Threads::Threads)
