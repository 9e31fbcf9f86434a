# Finds Kokkos with the backend named by PORESPH_BACKEND.
# A user's own Kokkos (Kokkos_ROOT / Kokkos_DIR / CMAKE_PREFIX_PATH) is used as
# is; when none is found, cmake/provide-kokkos.sh builds Kokkos 3.4.01 with
# Serial+OpenMP once per machine into a cache prefix and that one is used.
string(TOUPPER "${PORESPH_BACKEND}" _poresph_backend)

# No version in find_package: Kokkos 3.x and some 4.x releases install a
# SameMajorVersion version file, which would reject a 4.x/5.x install against a
# requested 3.4 (and then quietly fall back to providing 3.4). The floor is
# checked below instead.
find_package(Kokkos QUIET)
if(NOT Kokkos_FOUND)
  if(NOT PORESPH_PROVIDE_KOKKOS)
    message(FATAL_ERROR "poresph: no Kokkos found; set Kokkos_ROOT to a Kokkos install or enable PORESPH_PROVIDE_KOKKOS")
  endif()
  if(NOT _poresph_backend MATCHES "^(SERIAL|OPENMP|DEFAULT)$")
    message(FATAL_ERROR "poresph: backend ${PORESPH_BACKEND} needs a Kokkos built for it: set Kokkos_ROOT")
  endif()
  message(STATUS "poresph: no Kokkos found, providing Kokkos 3.4.01 (Serial+OpenMP) via cmake/provide-kokkos.sh")
  execute_process(COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/provide-kokkos.sh
                  OUTPUT_VARIABLE _poresph_kokkos_prefix OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE _poresph_rc)
  if(NOT _poresph_rc EQUAL 0)
    message(FATAL_ERROR "poresph: cmake/provide-kokkos.sh failed (exit ${_poresph_rc})")
  endif()
  find_package(Kokkos REQUIRED PATHS "${_poresph_kokkos_prefix}" NO_DEFAULT_PATH)
endif()
if(Kokkos_VERSION VERSION_LESS 3.4)
  message(FATAL_ERROR "poresph: the Kokkos at ${Kokkos_DIR} is ${Kokkos_VERSION}; poresph needs Kokkos 3.4 or newer")
endif()

if(NOT _poresph_backend STREQUAL "DEFAULT" AND NOT Kokkos_ENABLE_${_poresph_backend})
  message(FATAL_ERROR "poresph: the Kokkos at ${Kokkos_DIR} has devices '${Kokkos_DEVICES}' but PORESPH_BACKEND=${PORESPH_BACKEND}; "
                      "point Kokkos_ROOT at a Kokkos with that backend, or pick another backend")
endif()
message(STATUS "poresph: Kokkos ${Kokkos_VERSION} at ${Kokkos_DIR}, devices ${Kokkos_DEVICES}, backend ${PORESPH_BACKEND}")
