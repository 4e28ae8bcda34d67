# Data shipped with Trestle: class schemas, the demo bridge, models, icons.
install(DIRECTORY schemas DESTINATION ${CMAKE_INSTALL_DATADIR}/trestle)
