// The one Catch2 main that every raylab test executable links.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
