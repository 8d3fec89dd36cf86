# Finds the three OpenCV 4 component libraries ilosa::viz draws with, from Debian's
# libopencv-{core,imgproc,imgcodecs}-dev packages, which ship no OpenCVConfig.cmake (that file
# comes only with the full libopencv-dev). Defines the imported targets
#   IlosaOpenCV::core, IlosaOpenCV::imgproc, IlosaOpenCV::imgcodecs
# and IlosaOpenCV_FOUND. Used by src/viz and, installed beside ilosaConfig.cmake, by consumers
# of the installed package (ilosa::viz is static and links these privately).
include(FindPackageHandleStandardArgs)
find_path(IlosaOpenCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4)
foreach(component core imgproc imgcodecs)
  find_library(IlosaOpenCV_${component}_LIBRARY NAMES opencv_${component})
endforeach()
if(IlosaOpenCV_INCLUDE_DIR AND EXISTS "${IlosaOpenCV_INCLUDE_DIR}/opencv2/core/version.hpp")
  file(STRINGS "${IlosaOpenCV_INCLUDE_DIR}/opencv2/core/version.hpp" _ilosa_cv_version
       REGEX "^#define CV_VERSION_(MAJOR|MINOR|REVISION) ")
  foreach(part MAJOR MINOR REVISION)
    string(REGEX MATCH "CV_VERSION_${part}[ \t]+([0-9]+)" _match "${_ilosa_cv_version}")
    set(_ilosa_cv_${part} "${CMAKE_MATCH_1}")
  endforeach()
  set(IlosaOpenCV_VERSION "${_ilosa_cv_MAJOR}.${_ilosa_cv_MINOR}.${_ilosa_cv_REVISION}")
endif()
find_package_handle_standard_args(IlosaOpenCV
  REQUIRED_VARS IlosaOpenCV_INCLUDE_DIR IlosaOpenCV_core_LIBRARY IlosaOpenCV_imgproc_LIBRARY
                IlosaOpenCV_imgcodecs_LIBRARY
  VERSION_VAR IlosaOpenCV_VERSION)
if(IlosaOpenCV_FOUND)
  set(_ilosa_cv_deps_core "")
  set(_ilosa_cv_deps_imgproc IlosaOpenCV::core)
  set(_ilosa_cv_deps_imgcodecs IlosaOpenCV::imgproc IlosaOpenCV::core)
  foreach(component core imgproc imgcodecs)
    if(NOT TARGET IlosaOpenCV::${component})
      add_library(IlosaOpenCV::${component} UNKNOWN IMPORTED)
      set_target_properties(IlosaOpenCV::${component} PROPERTIES
        IMPORTED_LOCATION "${IlosaOpenCV_${component}_LIBRARY}"
        INTERFACE_INCLUDE_DIRECTORIES "${IlosaOpenCV_INCLUDE_DIR}"
        INTERFACE_LINK_LIBRARIES "${_ilosa_cv_deps_${component}}")
    endif()
  endforeach()
endif()
mark_as_advanced(IlosaOpenCV_INCLUDE_DIR IlosaOpenCV_core_LIBRARY IlosaOpenCV_imgproc_LIBRARY
                 IlosaOpenCV_imgcodecs_LIBRARY)
