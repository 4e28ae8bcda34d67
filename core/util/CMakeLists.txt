trestle_core_module(util
  SOURCES Error.cpp Progress.cpp Log.cpp Hash.cpp Array.h Parallel.h
  PUBLIC_LIBS TBB::tbb)
