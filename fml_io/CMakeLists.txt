# File formats of FML, for any program (the eikon command line, a planner):
# demonstrations (CSV, LASA/SEDS .mat), .npy arrays, learned model directories.
# The format libraries stay private: nlohmann-json and xtensor are header-only
# and used in the sources only (BUILD_INTERFACE keeps them out of the export);
# libmatio is linked, so an installed static eikon_fml_io needs it found again
# (eikonConfig.cmake does).
find_package(nlohmann_json 3 REQUIRED)
find_package(xtensor REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)

eikon_add_library(fml_io
  SOURCES src/checked_files.cpp src/npy_io.cpp src/demonstrations_io.cpp src/model_io.cpp src/report_json.cpp
          src/seds_reference.cpp
  PUBLIC_LINK eikon::fml)
target_link_libraries(eikon_fml_io PRIVATE
  $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> $<BUILD_INTERFACE:xtensor> PkgConfig::MATIO)
