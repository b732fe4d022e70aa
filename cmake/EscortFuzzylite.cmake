# fuzzylite 6 (Debian libfuzzylite-dev) ships a pkg-config file, no CMake package.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FUZZYLITE REQUIRED IMPORTED_TARGET fuzzylite)
add_library(escort::fuzzylite ALIAS PkgConfig::FUZZYLITE)
