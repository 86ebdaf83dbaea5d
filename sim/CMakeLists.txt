add_library(stresswave_sim
  src/cell_list.cpp
  src/cluster_list.cpp
  src/spatial_order.cpp
  src/neighbour_cache.cpp
  src/tree.cpp
  src/shape.cpp
  src/initial_conditions.cpp
  src/particle_relaxation.cpp
  src/eos_fields.cpp
  src/programmed_burn.cpp
  src/strength.cpp
  src/spall.cpp
  src/damage.cpp
  src/sph_rates.cpp
  src/sph_rates_reference.cpp
  src/sph_rates_quadratic.cpp
  src/total_lagrangian.cpp
  src/stress_deconvolution.cpp
  src/summation_density.cpp
  src/axis_mirror.cpp
  src/smoothing_length.cpp
  src/time_step.cpp
  src/watchdog.cpp
  src/virtual_gauge.cpp
  src/simulation.cpp
  src/morton_ranges.cpp
  src/atomic_file.cpp
  src/run_file.cpp
  src/checkpoint_file.cpp
  src/run_reader.cpp
  src/l1_error.cpp
  src/exact/riemann_ideal_gas.cpp
  src/exact/riemann_general_eos.cpp
  src/exact/hugoniot.cpp
  src/exact/isentrope.cpp
  src/exact/sedov.cpp
  src/exact/sedov_reading.cpp
  src/exact/detonation.cpp
)
target_include_directories(stresswave_sim PUBLIC include)
target_link_libraries(stresswave_sim
  PUBLIC Eigen3::Eigen
  PRIVATE OpenMP::OpenMP_CXX hdf5::hdf5 GSL::gsl fmt::fmt)
# One run spread over MPI ranks (src/decomposition.hpp) where the top level finds MPI; without
# it every run is one process.
if(MPI_CXX_FOUND)
  target_sources(stresswave_sim PRIVATE src/domain_decomposition.cpp src/halo_exchange.cpp)
  target_link_libraries(stresswave_sim PRIVATE MPI::MPI_CXX)
  target_compile_definitions(stresswave_sim PRIVATE OMPI_SKIP_MPICXX)  # (the C API alone)
else()
  target_sources(stresswave_sim PRIVATE src/one_process.cpp)
endif()
add_subdirectory(shadowgraph)
add_subdirectory(bench)
