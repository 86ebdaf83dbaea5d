add_executable(sim_tests
  test_kernel.cpp
  test_eos.cpp
  test_near_limits.cpp
  test_neighbours.cpp
  test_cluster_list.cpp
  test_clusters_in_support.cpp
  test_shock_tube.cpp
  test_blast_and_interface.cpp
  test_shadowgraph.cpp
  test_uniform_state.cpp
  test_axisymmetric.cpp
  test_pmma_corner.cpp
  test_exact_riemann.cpp
  test_exact_sedov.cpp
  test_run_reader.cpp
  test_thread_count.cpp
  test_rates_reference.cpp
  test_watchdog.cpp
  test_viscosity_switch.cpp
  test_stress_deconvolution.cpp
  test_through_thickness.cpp
  test_detonation.cpp
  test_spacing_jump.cpp
  test_particle_relaxation.cpp
  test_shapes.cpp
  test_strength.cpp
  test_kernel_correction.cpp
  test_quadratic_gradient.cpp
  test_total_lagrangian.cpp
  test_stress_map.cpp
  test_spall.cpp
  test_damage.cpp
  test_mirror_planes.cpp
  test_pmma_slab_3d.cpp
  test_gauge_arrival.cpp
  test_colliding_rings.cpp
  test_morton_ranges.cpp
)
target_include_directories(sim_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(sim_tests PRIVATE stresswave_sim stresswave_sim_shadowgraph stresswave_config GTest::gtest_main)
target_compile_definitions(sim_tests PRIVATE STRESSWAVE_SOURCE_DIR="${STRESSWAVE_SOURCE_DIR}")
gtest_discover_tests(sim_tests TEST_PREFIX "sim." DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT OMP_NUM_THREADS=1)
