trestle_core_module(partition
  SOURCES BinaryGraphCut.cpp CutPursuit.cpp
  DEPENDS geometry cloud util
  LIBS Boost::graph)
