# The Python module `ilosa` (docs/python.md): pybind11 bindings of the C++ core, built for
# Debian's interpreter (/usr/bin/python3, which has numpy and scikit-learn from Debian; an
# interpreter elsewhere on PATH, e.g. pyenv's, may have neither). Pass -DPython3_EXECUTABLE=...
# to build for another one.
#
# The package is assembled in ${PROJECT_BINARY_DIR}/python/ilosa (import it with
# PYTHONPATH=build/release/python) and installed into PREFIX/lib/python3.X/site-packages/ilosa.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG QUIET)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "ilosa Python module: skipped (pybind11 or the Python 3 headers not found)")
  set(ILOSA_PYTHON_BUILT OFF PARENT_SCOPE)
  return()
endif()

set(package_dir "${PROJECT_BINARY_DIR}/python/ilosa")
# NO_EXTRAS: no link-time optimisation (it would re-optimise every static library at each link)
# and no stripping; the libraries are already optimised.
pybind11_add_module(ilosa_python MODULE NO_EXTRAS
  src/module.cpp
  src/array_input.cpp
  src/json_bridge.cpp
  src/kernel_bindings.cpp
  src/gaussian_process.cpp
  src/gp_bindings.cpp
  src/learner_bindings.cpp
  src/experiment_bindings.cpp
  src/lasa_bindings.cpp)
set_target_properties(ilosa_python PROPERTIES OUTPUT_NAME _ilosa
  LIBRARY_OUTPUT_DIRECTORY "${package_dir}")
target_include_directories(ilosa_python PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src")
target_link_libraries(ilosa_python PRIVATE ilosa::experiments ilosa::lasa ilosa::learners
  ilosa::gp ilosa::kernels ilosa::common ilosa_compile_options)
# OpenBLAS (BLAS_LIBRARIES: libopenblas.so) as the module's first needed library: Simbody's
# exported targets name the generic libblas.so and liblapack.so (whatever Debian's alternatives
# point at) and come first in the module's link line, and the dynamic linker binds dgemm_,
# dpotrf_, ... to the first needed library that defines them. The `ilosa` program's link line
# already has OpenBLAS first; so the module binds the same library whichever BLAS the
# alternatives select. (Link options precede the objects, hence --no-as-needed.)
target_link_options(ilosa_python BEFORE PRIVATE "LINKER:--push-state,--no-as-needed"
  ${BLAS_LIBRARIES} "LINKER:--pop-state")
# pybind11 hides the module's symbols; the default visibility of the static libraries' symbols
# would otherwise make -Werror builds warn about mixed visibility.
set_target_properties(ilosa_python PROPERTIES CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)

# The pure-Python part of the package, copied beside the extension (re-copied on change).
file(GLOB python_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/ilosa/*.py")
foreach(source ${python_sources})
  get_filename_component(name "${source}" NAME)
  configure_file("${source}" "${package_dir}/${name}" COPYONLY)
endforeach()

# PREFIX/lib/python3.X/site-packages: the standard layout of a prefix (PYTHONPATH points there).
set(ILOSA_PYTHON_INSTALL_DIR
  "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages"
  CACHE STRING "Where `cmake --install` puts the ilosa Python package, relative to the prefix")
install(TARGETS ilosa_python LIBRARY DESTINATION "${ILOSA_PYTHON_INSTALL_DIR}/ilosa")
install(FILES ${python_sources} DESTINATION "${ILOSA_PYTHON_INSTALL_DIR}/ilosa")

set(ILOSA_PYTHON_BUILT ON PARENT_SCOPE)
set(ILOSA_PYTHON_EXECUTABLE "${Python3_EXECUTABLE}" PARENT_SCOPE)
set(ILOSA_PYTHON_PACKAGE_PARENT "${PROJECT_BINARY_DIR}/python" PARENT_SCOPE)
