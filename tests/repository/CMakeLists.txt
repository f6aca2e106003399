# Repository checks (label unit): no tracked file refers to a path outside the repository (README.md: the
# repository stands alone; the rules are in outside_paths.py), and the checker itself flags planted
# offenders with file:line and passes legitimate system paths.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME Repository.NoTrackedFileRefersOutsideTheRepository
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/outside_paths.py ${PROJECT_SOURCE_DIR})
add_test(NAME Repository.OutsidePathCheckFlagsPlantedOffenders
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/outside_paths.py --self-test)
set_tests_properties(Repository.NoTrackedFileRefersOutsideTheRepository Repository.OutsidePathCheckFlagsPlantedOffenders
                     PROPERTIES LABELS unit)
