trestle_core_module(labels
  SOURCES LabelHistory.cpp SuperpointIndex.cpp ViewProjection.cpp PointBlocks.cpp
    BrushSelection.cpp BrushStroke.cpp ClipRegion.cpp
  DEPENDS cloud util partition)
