# Per-target settings for eikon's own targets: warnings and sanitizers are
# private build requirements, never pushed onto consumers or set globally.
function(eikon_target_options target)
  target_compile_features(${target} PUBLIC cxx_std_20)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
      -Wno-sign-conversion)
    if(EIKON_WARNINGS_AS_ERRORS)
      target_compile_options(${target} PRIVATE -Werror)
    endif()
    if(EIKON_SANITIZE)
      target_compile_options(${target} PRIVATE -fsanitize=${EIKON_SANITIZE} -fno-omit-frame-pointer
        -fno-sanitize-recover=all)
      target_link_options(${target} PRIVATE -fsanitize=${EIKON_SANITIZE})
    endif()
  endif()
endfunction()

# Library targets share one shape: an alias eikon::NAME, headers under
# NAME/include, and an export set for find_package(eikon).
function(eikon_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_LINK" ${ARGN})
  add_library(eikon_${name} ${ARG_SOURCES})
  add_library(eikon::${name} ALIAS eikon_${name})
  set_target_properties(eikon_${name} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME eikon_${name})
  target_include_directories(eikon_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(eikon_${name} PUBLIC ${ARG_PUBLIC_LINK})
  eikon_target_options(eikon_${name})
  if(EIKON_INSTALL)
    install(TARGETS eikon_${name} EXPORT eikonTargets
      ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
      LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
      RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
    install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  endif()
endfunction()
