trestle_core_module(project
  SOURCES ProjectFile.cpp EditEncoding.cpp ProjectBlobs.cpp ProjectLabels.cpp
  DEPENDS labels io cloud util partition
  LIBS SQLite::SQLite3)
