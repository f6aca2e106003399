# fsdyn_jobs: proto specs -> solver inputs (validation, estimates, runs). One <solver>_job.cc per solver,
# compiled only when that solver is part of the build.
set(FSDYN_JOBS_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/registry.cc ${CMAKE_CURRENT_SOURCE_DIR}/job_kind.cc
    ${CMAKE_CURRENT_SOURCE_DIR}/prepare.cc)
set(FSDYN_JOBS_DEFS)
set(FSDYN_JOBS_LIBS)
foreach(solver IN LISTS FSDYN_SOLVERS)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${solver}_job.cc AND TARGET fsdyn_${solver})
    list(APPEND FSDYN_JOBS_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/${solver}_job.cc)
    # Helpers a job adapter keeps to itself: jobs/<solver>/*.cc
    file(GLOB extra CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${solver}/*.cc)
    list(APPEND FSDYN_JOBS_SOURCES ${extra})
    string(TOUPPER ${solver} upper)
    list(APPEND FSDYN_JOBS_DEFS FSDYN_HAVE_${upper})
    list(APPEND FSDYN_JOBS_LIBS fsdyn_${solver})
  endif()
endforeach()
# The flex job offers the SLOSH liquid (flex + slosh FSI, solvers/couple) when that library is built.
if(TARGET fsdyn_couple AND TARGET fsdyn_flex)
  list(APPEND FSDYN_JOBS_DEFS FSDYN_HAVE_COUPLE)
  list(APPEND FSDYN_JOBS_LIBS fsdyn_couple)
endif()
add_library(fsdyn_jobs STATIC ${FSDYN_JOBS_SOURCES})
target_include_directories(fsdyn_jobs PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(fsdyn_jobs PUBLIC ${FSDYN_JOBS_DEFS})
target_link_libraries(fsdyn_jobs PUBLIC fsdyn_proto fsdyn_common ${FSDYN_JOBS_LIBS})
