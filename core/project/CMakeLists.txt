trestle_core_module(project
  SOURCES ProjectFile.cpp EditEncoding.cpp ProjectBlobs.cpp
  DEPENDS labels cloud util partition
  LIBS SQLite::SQLite3)
