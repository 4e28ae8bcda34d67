# Qt translations (trestle_<lang>.ts), built with lrelease.
