# libFuzzer targets (clang only): configure with
#   CXX=clang++ cmake -S . -B build/fuzz -DAPFSTAR_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo
# and run them with scripts/fuzz.sh.
foreach(name scenario_fuzz robot_fuzz path_fuzz cli_fuzz urdf_fuzz)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE apfstar_lib apfstar_options)
  target_compile_definitions(${name} PRIVATE APFSTAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()
