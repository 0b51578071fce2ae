# A program that uses the installed apfstar package: plans the paper's Experiment II through the
# public API and prints the path's length and its certification.
#   cmake -S examples/consumer -B build/consumer -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build/consumer
#   build/consumer/plan_experiment_2 PREFIX/share/apfstar/scenarios/paper-experiment-2.yaml
cmake_minimum_required(VERSION 3.25)
project(apfstar_consumer LANGUAGES CXX)

find_package(apfstar CONFIG REQUIRED)

add_executable(plan_experiment_2 plan_experiment_2.cpp)
target_link_libraries(plan_experiment_2 PRIVATE apfstar::io apfstar::pipeline)
