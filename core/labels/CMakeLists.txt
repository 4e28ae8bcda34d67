trestle_core_module(labels
  SOURCES LabelHistory.cpp
  DEPENDS cloud util)
