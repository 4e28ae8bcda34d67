trestle_core_module(project
  SOURCES ProjectFile.cpp EditEncoding.cpp
  DEPENDS labels cloud util
  LIBS SQLite::SQLite3)
