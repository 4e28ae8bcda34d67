trestle_core_module(io
  SOURCES CloudFormat.cpp CloudIO.cpp FormatStubs.cpp
    LasHeader.cpp LasRecordLayout.cpp LasIO.cpp LasWriter.cpp
  DEPENDS cloud util)
