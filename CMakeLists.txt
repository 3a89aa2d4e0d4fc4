cmake_minimum_required(VERSION 3.25)
project(isotrace VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(ISOTRACE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ISOTRACE_WERROR "Treat warnings as errors" OFF)
# The fuzz build (preset `fuzz`, docs/fuzzing.md): clang, libFuzzer, ASan + UBSan with no
# recovery, assertions on, toml++ compiled from its headers so that its code is instrumented
# too. It builds the libraries and tests/fuzz only; the rest of the tree is the other presets'.
option(ISOTRACE_FUZZ "Build the libFuzzer targets of tests/fuzz (needs clang)" OFF)

add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wall> $<$<COMPILE_LANGUAGE:CXX>:-Wextra>)
if(ISOTRACE_WERROR)
  add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Werror>)
endif()
if(ISOTRACE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # GCC's -Wmaybe-uninitialized reads the sanitizers' instrumentation as uses: at -O1 with ASan
  # it reports std::regex's own std::function members (libstdc++ 12) in every file that builds
  # a regex. The release build keeps the warning on the same code, where it is not confused.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wno-maybe-uninitialized>)
  endif()
endif()
if(ISOTRACE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ISOTRACE_FUZZ needs clang (libFuzzer); configure with the `fuzz` preset")
  endif()
  add_compile_options(-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -g -O1)
  # --as-needed, which Debian's GCC applies by default and clang does not: without it the
  # targets would need CUDA's stub libcuda.so.1, which CUDA::nvrtc names but nothing calls
  # (the path loads the driver at run time).
  add_link_options(-fsanitize=address,undefined -Wl,--as-needed)
endif()

# --- Dependencies (Debian 12 / Ubuntu 24.04 packages: scripts/packages.txt) ---
find_package(Threads REQUIRED)            # before glslang: its OSDependent target needs it
find_package(glslang CONFIG REQUIRED)
find_package(OpenEXR 3.1 CONFIG REQUIRED)
find_package(tomlplusplus CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(PNG REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(glfw3 CONFIG REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(IMGUI IMPORTED_TARGET imgui)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)

# The CUDA path needs NVRTC and cuda.h only (no nvcc, no GPU): libcuda is loaded at run time.
find_package(CUDAToolkit QUIET)
set(ISOTRACE_HAVE_CUDA OFF)
if(CUDAToolkit_FOUND AND TARGET CUDA::nvrtc AND EXISTS "${CUDAToolkit_INCLUDE_DIRS}/cuda.h")
  set(ISOTRACE_HAVE_CUDA ON)
endif()
message(STATUS "isotrace: CUDA path ${ISOTRACE_HAVE_CUDA}")

# glad2 generates the GL 4.5 core loader at build time; --reproducible keeps it offline.
find_program(GLAD_EXECUTABLE glad REQUIRED)
set(GLAD_DIR "${CMAKE_BINARY_DIR}/glad")
add_custom_command(
  OUTPUT "${GLAD_DIR}/src/gl.c" "${GLAD_DIR}/include/glad/gl.h"
  COMMAND "${GLAD_EXECUTABLE}" --reproducible --quiet --api gl:core=4.5 --extensions ""
          --out-path "${GLAD_DIR}" c
  COMMENT "glad: generating the GL 4.5 core loader"
  VERBATIM)
add_library(glad STATIC "${GLAD_DIR}/src/gl.c")
target_include_directories(glad PUBLIC "${GLAD_DIR}/include")
set_target_properties(glad PROPERTIES C_VISIBILITY_PRESET hidden)

enable_testing()
# Standard install folders (bin, share/isotrace, share/doc/isotrace): the install rules at the
# end, and the data folder the binary looks in (compare/cli/data_dir.h).
include(GNUInstallDirs)

add_subdirectory(common)
add_subdirectory(shader_path)
if(ISOTRACE_HAVE_CUDA)
  add_subdirectory(cuda_path)
endif()
if(ISOTRACE_FUZZ)
  add_subdirectory(tests/fuzz)
else()
  add_subdirectory(compare)
  add_subdirectory(tests)
endif()

# --- Install and package ---
# `cmake --install build/default [--prefix P]` puts isotrace in P/bin, its scenes in
# P/share/isotrace/scenes (where the binary finds them from any folder) and the README and
# docs in P/share/doc/isotrace; `cpack` (in the build folder) makes a .deb of the same.
# tests/install installs into a DESTDIR, packs the .deb, and runs both from elsewhere.
if(NOT ISOTRACE_FUZZ)
  install(TARGETS isotrace RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/isotrace/scenes)
  install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
  install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})

  set(CPACK_GENERATOR DEB)
  set(CPACK_PACKAGE_NAME isotrace)
  set(CPACK_PACKAGE_VENDOR "isotrace")
  set(CPACK_PACKAGE_CONTACT "isotrace maintainers <isotrace@localhost>")
  set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
      "Ray traces implicit surfaces on CPU, GLSL and CUDA and compares the paths")
  set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
  set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
  set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
  # Named by hand, not by dpkg-shlibdeps: libnvrtc comes from the CUDA toolkit, which no Debian
  # package provides (the binary finds it through its RUNPATH where the toolkit is installed,
  # and starts without it only where it was linked without CUDA). libcuda is opened at run
  # time, never linked. These are Debian 12's runtime packages of the build's libraries.
  set(CPACK_DEBIAN_PACKAGE_DEPENDS
      "libc6, libstdc++6, libgcc-s1, libegl1, libopengl0, libtomlplusplus3, libopenexr-3-1-30, libpng16-16, libglfw3, libstb0, libosmesa6, libgl1-mesa-dri")
  include(CPack)
endif()

