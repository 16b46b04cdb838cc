# Consumes eikon's source tree through add_subdirectory, as a planner's superbuild would.
# The executables are declared, so generating the build checks every link
# interface; the test (build_and_run.cmake, SUBDIR) compiles the consumers'
# sources as object libraries, which checks the targets' include paths and
# compile requirements without compiling eikon's libraries anew (the plain
# build and the find_package consumer compile and run those), and links and
# runs the engine consumer.
cmake_minimum_required(VERSION 3.25)
project(eikon_subdir_consumer LANGUAGES CXX)
add_subdirectory(${EIKON_SOURCE_DIR} eikon)
add_executable(consumer ../consumer.cpp)
target_link_libraries(consumer PRIVATE eikon::solvers)
add_executable(consumer_engine ../consumer_engine.cpp)
target_link_libraries(consumer_engine PRIVATE eikon::engine)
add_executable(consumer_fml_io ../consumer_fml_io.cpp)
target_link_libraries(consumer_fml_io PRIVATE eikon::fml_io)
add_library(consumer_objects OBJECT ../consumer.cpp)
target_link_libraries(consumer_objects PRIVATE eikon::solvers)
add_library(consumer_fml_io_objects OBJECT ../consumer_fml_io.cpp)
target_link_libraries(consumer_fml_io_objects PRIVATE eikon::fml_io)
