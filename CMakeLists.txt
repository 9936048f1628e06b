cmake_minimum_required(VERSION 3.25)
project(crowdsight VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "People-as-sensors occlusion prediction with a reaction-based crowd simulator")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CROWDSIGHT_PREDICTOR_ONLY "Build only the predictor library (Eigen + nanoflann), no sim/eval/tools" OFF)
option(CROWDSIGHT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(CROWDSIGHT_BUILD_BENCH "Build crowdsight-bench (Google Benchmark)" ON)
option(CROWDSIGHT_BUILD_DIAG "Build the measurement tools of tools/diag (crowdsight-diag-*)" ON)
option(CROWDSIGHT_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(CROWDSIGHT_WERROR "Treat warnings as errors" OFF)
option(CROWDSIGHT_FUZZ "Build the libFuzzer targets in tests/fuzz (clang only; instruments sim/predictor)" OFF)

# Warnings apply to our targets only (not to imported ones).
add_library(crowdsight_warnings INTERFACE)
target_compile_options(crowdsight_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 false positive on std::string concatenation at -O2/-O3 (GCC bug 105329).
  target_compile_options(crowdsight_warnings INTERFACE -Wno-restrict)
endif()
if(CROWDSIGHT_WERROR)
  target_compile_options(crowdsight_warnings INTERFACE -Werror)
endif()
if(CROWDSIGHT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # GCC 12's -Wmaybe-uninitialized misfires on libstdc++ (std::regex, std::function) under ASan.
  target_compile_options(crowdsight_warnings INTERFACE -Wno-maybe-uninitialized)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nanoflann REQUIRED)
add_subdirectory(predictor)

if(NOT CROWDSIGHT_PREDICTOR_ONLY)
  find_package(box2d 2.4 REQUIRED)   # Debian's 2.4.1 reports 2.4.0
  find_package(yaml-cpp 0.7 REQUIRED)
  find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio)
  find_package(TBB REQUIRED)
  find_package(CLI11 REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)   # summary.json, manifest.json (eval only)
  find_package(OpenSSL REQUIRED)           # libcrypto: SHA-256 result_hash, base64 (eval only)
  add_subdirectory(sim)
  add_subdirectory(eval)
  add_subdirectory(tools)
endif()

if(CROWDSIGHT_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

# --- packaging: find_package(crowdsight) + crowdsight::predictor -------------------------------
install(EXPORT crowdsightTargets NAMESPACE crowdsight:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/crowdsight
        COMPONENT crowdsight_predictor)
configure_package_config_file(predictor/cmake/crowdsightConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/crowdsightConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/crowdsight)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/crowdsightConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/crowdsightConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/crowdsightConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/crowdsight COMPONENT crowdsight_predictor)
