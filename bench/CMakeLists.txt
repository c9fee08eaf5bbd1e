# Benchmarks (Google Benchmark); figures go to docs/performance.md.

# Port hand-off in-process, across processes, and raw loopback TCP for comparison. It places
# testkit.BigField in child bcf-servers, so it needs both built.
add_executable(handoff_bench handoff_bench.cpp)
target_link_libraries(handoff_bench PRIVATE bcf_framework benchmark::benchmark)
bcf_enable_warnings(handoff_bench)
foreach(needed bcf-server bcf-plugin-testkit)
  if(TARGET ${needed})
    add_dependencies(handoff_bench ${needed})
  endif()
endforeach()

# The co-simulation coordinator's overhead per coupling step, with two trivial components.
add_executable(cosim_bench cosim_bench.cpp)
target_link_libraries(cosim_bench PRIVATE bcf_framework benchmark::benchmark)
bcf_enable_warnings(cosim_bench)
if(TARGET bcf-plugin-testkit)
  add_dependencies(cosim_bench bcf-plugin-testkit)
endif()

# The multi-material ICE solver's material-cell updates per second (2D and 3D explosions, 1 and 3
# materials, 1 and 2 threads), and on Uintah's own ICE decks (ice_uintah_decks.cpp, beside
# Uintah's sus: scripts/peers/uintah.sh); built once the solver's library exists.
if(TARGET bcf_mpmice_ice AND TARGET bcf_mpmice_eos)
  add_executable(ice_bench ice_bench.cpp ice_uintah_decks.cpp)
  target_link_libraries(ice_bench PRIVATE bcf_mpmice_core benchmark::benchmark)
  set_target_properties(ice_bench PROPERTIES CXX_STANDARD 20)
  bcf_enable_warnings(ice_bench)
  # A hash of the solver's state after 26 small problems: two builds computing bitwise alike.
  add_executable(ice_fingerprint ice_fingerprint.cpp)
  target_link_libraries(ice_fingerprint PRIVATE bcf_mpmice_core)
  set_target_properties(ice_fingerprint PROPERTIES CXX_STANDARD 20)
  bcf_enable_warnings(ice_fingerprint)
endif()

# The explicit FE solver's element updates per second (hexahedra and shells, elastic and
# plastic, 1 and 2 threads), and the hexahedron block's force evaluation alone; compared with
# LULESH (scripts/peers/lulesh.sh) in docs/performance.md.
if(TARGET bcf_fe_solver)
  add_executable(fe_bench fe_bench.cpp)
  target_link_libraries(fe_bench PRIVATE bcf_fe_solver benchmark::benchmark)
  set_target_properties(fe_bench PROPERTIES CXX_STANDARD 20)
  bcf_enable_warnings(fe_bench)
endif()
