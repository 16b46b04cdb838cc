# Consumes eikon's source tree through add_subdirectory, as a planner's superbuild would.
cmake_minimum_required(VERSION 3.25)
project(eikon_subdir_consumer LANGUAGES CXX)
add_subdirectory(${EIKON_SOURCE_DIR} eikon)
add_executable(consumer ../consumer.cpp)
target_link_libraries(consumer PRIVATE eikon::solvers)
add_executable(consumer_engine ../consumer_engine.cpp)
target_link_libraries(consumer_engine PRIVATE eikon::engine)
