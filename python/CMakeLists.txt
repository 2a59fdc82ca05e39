# The robovision Python package (pybind11): robovision.epf, .sec, .omnicam, .omnieval and .omnivio with the names
# of the in-tree cv2 bindings, for Debian's python3-opencv users who do not rebuild OpenCV.
# Debian's own interpreter by default: a pyenv python on PATH has neither NumPy nor pytest.
set(RV_PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter the package is built and tested for")
if(NOT TARGET opencv_epf OR NOT TARGET opencv_sec OR NOT TARGET opencv_omnivio)
  message(STATUS "robovision Python package: off (needs BUILD_EPF, BUILD_SEC and the omni modules)")
  return()
endif()
set(Python_EXECUTABLE "${RV_PYTHON_EXECUTABLE}")
find_package(Python 3 COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG QUIET)
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(STATUS "robovision Python package: off (needs python3-dev and pybind11-dev)")
  return()
endif()
message(STATUS "robovision Python package: Python ${Python_VERSION} (${Python_EXECUTABLE}), pybind11 ${pybind11_VERSION}")

file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(robovision_python MODULE ${srcs})
target_link_libraries(robovision_python PRIVATE opencv_epf opencv_sec opencv_omnicam opencv_omnieval opencv_omnivio)
target_compile_options(robovision_python PRIVATE -Wall -Wextra)

# Installed next to Python's own packages: Debian reads /usr/lib/python3/dist-packages, and
# <prefix>/lib/python3.X/dist-packages for other prefixes (e.g. /usr/local).
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(rv_py_default "lib/python3/dist-packages")
else()
  set(rv_py_default "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages")
endif()
set(RV_PYTHON_INSTALL_DIR "${rv_py_default}" CACHE STRING "Install folder of the robovision Python module (relative to the prefix)")
file(RELATIVE_PATH rv_py_to_lib "/${RV_PYTHON_INSTALL_DIR}" "/${CMAKE_INSTALL_LIBDIR}")
set_target_properties(robovision_python PROPERTIES OUTPUT_NAME robovision
    LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python
    INSTALL_RPATH "$ORIGIN/${rv_py_to_lib}")
install(TARGETS robovision_python LIBRARY DESTINATION ${RV_PYTHON_INSTALL_DIR})

if(BUILD_TESTS)
  add_test(NAME python_robovision
      COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test)
  set_tests_properties(python_robovision PROPERTIES LABELS "python"
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;OPENCV_TEST_DATA_PATH=${RV_TEST_DATA_DIR}")
endif()
