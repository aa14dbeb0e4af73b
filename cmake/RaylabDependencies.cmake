# Finds every third-party dependency. Each is a Debian 12 package; nothing is downloaded at build
# time. A missing one stops CMake with the package to install (setup.sh installs them all).

include(RaylabRequire)

raylab_require(OpenImageIO   DEBIAN libopenimageio-dev VERSION 2.4 TARGET OpenImageIO::OpenImageIO)

# Debian 12's OpenImageIO package names /usr/include/opencv4 among its include folders although it
# does not depend on OpenCV, and CMake refuses a target with a missing include folder. raylab does
# not use OpenCV, so drop include folders that do not exist instead of installing OpenCV.
foreach(property INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
  get_target_property(folders OpenImageIO::OpenImageIO ${property})
  if(folders)
    set(existing "")
    foreach(folder IN LISTS folders)
      if(EXISTS "${folder}")
        list(APPEND existing "${folder}")
      endif()
    endforeach()
    set_target_properties(OpenImageIO::OpenImageIO PROPERTIES ${property} "${existing}")
  endif()
endforeach()
raylab_require(fmt           DEBIAN libfmt-dev         TARGET fmt::fmt)
raylab_require(CLI11         DEBIAN libcli11-dev       TARGET CLI11::CLI11)
raylab_require(nlohmann_json DEBIAN nlohmann-json3-dev TARGET nlohmann_json::nlohmann_json)
raylab_require(tomlplusplus  DEBIAN libtomlplusplus-dev TARGET tomlplusplus::tomlplusplus)

if(RAYLAB_BUILD_TESTS OR RAYLAB_DEVELOPER_TESTS)
  raylab_require(Catch2 DEBIAN catch2 VERSION 2 TARGET Catch2::Catch2)
endif()
if(RAYLAB_DEVELOPER_TESTS)
  # netpbm is the independent oracle for image files: the tests compare our PPM reader and
  # writer with what netpbm's own tools write and accept.
  foreach(tool ppmmake pamtable pnmtoplainpnm pamdepth pnmcat pamvalidate pnmflip)
    string(TOUPPER "${tool}" upper)
    raylab_require_program(RAYLAB_NETPBM_${upper} ${tool} DEBIAN netpbm)
  endforeach()
endif()
