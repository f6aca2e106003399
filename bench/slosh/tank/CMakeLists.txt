# The tank part's speed figure (issue 6): the seed's 60 rpm orbital spin-up I3 (sphere 7.41 cm, arm 25 cm,
# glycerin, 3 s of physical time) at 16 and 32 cells per radius. Prints wall and CPU time, steps, mean dt and
# CPU us per cell-step beside the seed's 23 CPU h (DECstation 5000/200) and 200 CPU min (Cray Y-MP), and the
# ratio to the issue's targets (1 min at 16 cells per radius, 10 min at 32).
# Run: fsdyn_bench_slosh_i3 [cells_per_radius (0: both 16 and 32)=0] [end_time_s=3] [threads=1]
add_executable(fsdyn_bench_slosh_i3 i3_spin_up_bench.cc)
target_link_libraries(fsdyn_bench_slosh_i3 PRIVATE fsdyn_slosh)
