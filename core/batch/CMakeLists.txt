# trestle::core_batch — bridge inventories: manifests, the per-bridge pipeline and its records,
# the inventory report, and the local and Slurm engines that run bridge processes.
trestle_core_module(batch
  SOURCES BatchManifest.cpp BridgeJob.cpp BatchReport.cpp Slurm.cpp Subprocess.cpp BatchRun.cpp
  DEPENDS model eval project io cloud util partition
  LIBS nlohmann_json::nlohmann_json)
