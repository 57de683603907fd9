# The Python modules (docs/python.md), built with pybind11 for Debian's
# /usr/bin/python3 into build/python/ (the importable tree: PYTHONPATH, or the
# .pth file scripts/setup.sh writes) and installed to the interpreter's
# site-packages (INHAND_PYTHON_INSTALL_DIR):
#   inhand      the library: models, kinematics, IK, force planner, controllers;
#   inhand_sim  the simulator's experiment and the campaign (its compiled part
#               inhand_sim._core, needs the simulator and the applications),
#               with inhand_sim.campaign, the campaign on a Dask cluster.
# Their tests (label python) run pytest on python/tests/.

if(NOT pybind11_FOUND)
  find_package(pybind11 2.6 CONFIG REQUIRED)
endif()
find_package(nlohmann_json 3 REQUIRED)  # inhand_sim's verdict and the agreement test's output
set(INHAND_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
# Under the install prefix; the default prefix /usr/local gives Debian's
# /usr/local/lib/python3.X/dist-packages, on /usr/bin/python3's path.
set(INHAND_PYTHON_INSTALL_DIR "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
    CACHE PATH "Where the install puts the Python modules (relative: under CMAKE_INSTALL_PREFIX)")

pybind11_add_module(inhand_python NO_EXTRAS src/inhand_module.cpp)  # NO_EXTRAS: no LTO (build time)
set_target_properties(inhand_python PROPERTIES OUTPUT_NAME inhand LIBRARY_OUTPUT_DIRECTORY ${INHAND_PYTHON_DIR})
target_link_libraries(inhand_python PRIVATE inhand_dev_flags)
if(TARGET inhand_urdf)
  target_link_libraries(inhand_python PRIVATE inhand::urdf)
  target_compile_definitions(inhand_python PRIVATE INHAND_PY_WITH_URDF)
endif()
if(INHAND_INSTALL)
  install(TARGETS inhand_python LIBRARY DESTINATION ${INHAND_PYTHON_INSTALL_DIR} COMPONENT python)
endif()

# inhand_sim: the package's Python files linked into the build tree (edits
# take effect without a build) and its compiled part.
if(TARGET inhand_campaign)
  file(MAKE_DIRECTORY ${INHAND_PYTHON_DIR}/inhand_sim)
  file(GLOB _inhand_sim_py CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/inhand_sim/*.py)
  foreach(_file ${_inhand_sim_py})
    get_filename_component(_name ${_file} NAME)
    file(CREATE_LINK ${_file} ${INHAND_PYTHON_DIR}/inhand_sim/${_name} SYMBOLIC)
  endforeach()
  pybind11_add_module(inhand_sim_python NO_EXTRAS src/inhand_sim_module.cpp)
  set_target_properties(inhand_sim_python PROPERTIES OUTPUT_NAME _core
                        LIBRARY_OUTPUT_DIRECTORY ${INHAND_PYTHON_DIR}/inhand_sim)
  target_link_libraries(inhand_sim_python PRIVATE inhand_campaign nlohmann_json::nlohmann_json)
  if(INHAND_INSTALL)
    install(FILES ${_inhand_sim_py} DESTINATION ${INHAND_PYTHON_INSTALL_DIR}/inhand_sim COMPONENT python)
    install(TARGETS inhand_sim_python LIBRARY DESTINATION ${INHAND_PYTHON_INSTALL_DIR}/inhand_sim COMPONENT python)
  endif()
endif()

if(NOT INHAND_BUILD_TESTS)
  return()
endif()

# The C++ side of the agreement tests: the same inputs through the headers,
# printed as JSON (python/tests/test_agreement.py reads it).
add_executable(inhand_py_reference tests/reference_values.cpp)
target_link_libraries(inhand_py_reference PRIVATE inhand_dev_flags nlohmann_json::nlohmann_json)

# One ctest per file; python/tests/test_sim_*.py need inhand_sim (and the
# campaign program, which they compare with).
set(_env "PYTHONPATH=${INHAND_PYTHON_DIR}" "INHAND_PY_REFERENCE=$<TARGET_FILE:inhand_py_reference>"
    "INHAND_SOURCE_DIR=${PROJECT_SOURCE_DIR}" "MPLBACKEND=Agg")
if(TARGET campaign)
  list(APPEND _env "INHAND_CAMPAIGN=$<TARGET_FILE:campaign>")
endif()
file(GLOB _inhand_py_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
foreach(_file ${_inhand_py_tests})
  get_filename_component(_name ${_file} NAME_WE)
  set(_labels python)
  if(_name MATCHES "^test_sim_")
    if(NOT TARGET inhand_sim_python)
      continue()
    endif()
    set(_labels "python;sim")
  endif()
  add_test(NAME python.${_name} COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${_file})
  set_tests_properties(python.${_name} PROPERTIES LABELS "${_labels}" ENVIRONMENT "${_env}")
endforeach()

# The install rule: the python component installed under a scratch prefix is
# importable from there (PYTHONPATH comes before the site directory's .pth
# that names the build tree; the check asserts where the modules came from).
if(INHAND_INSTALL)
  set(_prefix ${CMAKE_CURRENT_BINARY_DIR}/install_test)
  set(_check "import inhand; assert inhand.__file__.startswith('${_prefix}'), inhand.__file__; print(inhand.__file__, inhand.shadow_hand())")
  if(TARGET inhand_sim_python)
    string(APPEND _check "; import inhand_sim; assert inhand_sim.__file__.startswith('${_prefix}'); print(inhand_sim.draw_trials(['--trials', '1'])[0]['object'])")
  endif()
  add_test(NAME python.install
           COMMAND bash -c "rm -rf '${_prefix}' && ${CMAKE_COMMAND} --install '${CMAKE_BINARY_DIR}' --component python --prefix '${_prefix}' && cd / && PYTHONPATH='${_prefix}/${INHAND_PYTHON_INSTALL_DIR}' ${Python_EXECUTABLE} -c \"${_check}\"")
  set_tests_properties(python.install PROPERTIES LABELS python)
endif()
