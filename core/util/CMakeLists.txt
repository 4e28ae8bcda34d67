trestle_core_module(util
  SOURCES Error.cpp Progress.cpp Log.cpp Hash.cpp DataPaths.cpp AtomicFile.cpp Array.h Parallel.h
  PUBLIC_LIBS TBB::tbb)
# A build that was not installed finds its data in the source tree.
set_source_files_properties(DataPaths.cpp PROPERTIES
  COMPILE_DEFINITIONS TRESTLE_SOURCE_RESOURCES="${PROJECT_SOURCE_DIR}/resources")
