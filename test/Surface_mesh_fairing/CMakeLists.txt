# One executable per property; each prints "N passed, M failed" and exits 1 on failure.
set(SMF_TESTS)
function(smf_add_test name)
  add_executable(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(${name} PRIVATE Surface_mesh_fairing)
  add_test(NAME ${name} COMMAND ${name})
endfunction()

smf_add_test(test_curvature)
smf_add_test(test_quadratic_root)
smf_add_test(test_fair_mesh)
smf_add_test(test_traits_plugin)
