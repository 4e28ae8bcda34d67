trestle_core_module(io
  SOURCES CloudFormat.cpp CloudIO.cpp
    LasHeader.cpp LasRecordLayout.cpp LasIO.cpp LasWriter.cpp LazChunk.cpp LazLayout.cpp PcdIO.cpp
    FileByteSource.cpp LineChunkReader.cpp OutputFile.cpp PlyHeader.cpp PlyIO.cpp PlyWriter.cpp
    AsciiIO.cpp LabelExport.cpp
  DEPENDS cloud util
  LIBS ${PCL_LIBRARIES})
