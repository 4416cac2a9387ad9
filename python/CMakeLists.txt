# The Python module: finepack/ (the package) with its compiled part
# _finepack, built into <build>/python so that one sys.path entry finds
# both (scripts/setup.sh adds it for Debian's python3).

# Debian's interpreter, the one python3-numpy belongs to; a python3 earlier
# on PATH (pyenv, conda) may lack it.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3 COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG QUIET)
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(WARNING "pybind11 or Python's headers not found: the Python module is not built "
                  "(apt-get install pybind11-dev python3-dev, or -DFINEPACK_PYTHON=OFF)")
  return()
endif()

file(GLOB FINEPACK_PYTHON_SOURCES CONFIGURE_DEPENDS src/*.cpp)
pybind11_add_module(_finepack MODULE NO_EXTRAS ${FINEPACK_PYTHON_SOURCES})
target_link_libraries(_finepack PRIVATE finepack_core)
# Only the module's entry point is exported, not the engine's symbols.
target_link_options(_finepack PRIVATE -Wl,--exclude-libs,ALL)
set(FINEPACK_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
set_target_properties(_finepack PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${FINEPACK_PYTHON_DIR}/finepack
                                           CXX_VISIBILITY_PRESET hidden)

# The pure-Python part, its type stubs and their marker (PEP 561), copied
# beside the compiled one at each build.
file(GLOB FINEPACK_PYTHON_FILES CONFIGURE_DEPENDS finepack/*.py finepack/*.pyi finepack/py.typed)
foreach(f ${FINEPACK_PYTHON_FILES})
  get_filename_component(name ${f} NAME)
  add_custom_command(OUTPUT ${FINEPACK_PYTHON_DIR}/finepack/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f}
                             ${FINEPACK_PYTHON_DIR}/finepack/${name}
                     DEPENDS ${f})
  list(APPEND FINEPACK_PYTHON_COPIES ${FINEPACK_PYTHON_DIR}/finepack/${name})
endforeach()
add_custom_target(finepack_python_files ALL DEPENDS ${FINEPACK_PYTHON_COPIES})
add_dependencies(_finepack finepack_python_files)
set(FINEPACK_PYTHON_DIR ${FINEPACK_PYTHON_DIR} PARENT_SCOPE)
set(FINEPACK_PYTHON_EXECUTABLE ${Python_EXECUTABLE} PARENT_SCOPE)
