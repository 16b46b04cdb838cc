# Consumes an installed eikon through find_package.
cmake_minimum_required(VERSION 3.25)
project(eikon_consumer LANGUAGES CXX)
find_package(eikon 0.1 REQUIRED)
add_executable(consumer ../consumer.cpp)
target_link_libraries(consumer PRIVATE eikon::solvers)
add_executable(consumer_engine ../consumer_engine.cpp)
target_link_libraries(consumer_engine PRIVATE eikon::engine)
# Installed when eikon was built with its command line or benchmarks.
if(TARGET eikon::scenarios)
  add_executable(consumer_scenarios ../consumer_scenarios.cpp)
  target_link_libraries(consumer_scenarios PRIVATE eikon::scenarios)
endif()
