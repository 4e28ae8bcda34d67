trestle_core_module(io
  SOURCES CloudFormat.cpp CloudIO.cpp FormatStubs.cpp
  DEPENDS cloud util)
