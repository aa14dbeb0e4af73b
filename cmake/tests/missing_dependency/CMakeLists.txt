# A project that asks for a package no machine has: configuring it must fail with the
# Debian package to install. Run by the ctest cmake.missing_dependency.
cmake_minimum_required(VERSION 3.25)
project(missing_dependency LANGUAGES NONE)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_LIST_DIR}/../..")
include(RaylabRequire)
raylab_require(RaylabNoSuchPackage DEBIAN libraylab-no-such-package-dev)
