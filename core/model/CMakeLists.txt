# trestle::core_model — the Superpoint Transformer in LibTorch. LibTorch is PRIVATE: public
# headers (SuperpointTransformer.h, ModelTrainer.h, SceneFeatures.h, ModelConfig.h) do not
# include it; detail/ holds the headers that do.
trestle_core_module(model
  SOURCES SceneFeatures.cpp SuperpointTransformer.cpp ModelFile.cpp ModelTrainer.cpp TrainingCrop.cpp
    PartitionEvaluation.cpp CloudSegmentation.cpp Calibration.cpp
    detail/SegmentOps.cpp detail/SptNetwork.cpp
  DEPENDS partition eval cloud util
  LIBS "${TORCH_LIBRARIES}" nlohmann_json::nlohmann_json)
