graspkit_library(reports DEPS graspkit::analysis graspkit::control PkgConfig::PLPLOT)
