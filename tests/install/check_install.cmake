# Installs the build tree BUILD into a fresh temporary prefix and runs the installed command
# from there, with TESSERA_DATA unset: its version, its materials library (found beside the
# binary, in the prefix, not in the source tree) and `tessera check` on an installed example
# deck that takes its materials from the library.
#   cmake -DBUILD=build -DSOURCE=. -P tests/install/check_install.cmake
file(REAL_PATH "${BUILD}" BUILD)
set(prefix "${BUILD}/install-test")
file(REMOVE_RECURSE "${prefix}")
unset(ENV{TESSERA_DATA})

function(run_installed expected)  # the command in ARGN; its stdout must match `expected`
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0 OR NOT out MATCHES "${expected}")
    message(FATAL_ERROR "${ARGN}\nexit status ${status}, expected output matching "
                        "'${expected}'\nstdout:\n${out}\nstderr:\n${err}")
  endif()
  message(STATUS "${ARGN}: ${out}")
endfunction()

execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD}" --prefix "${prefix}"
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${status}):\n${out}\n${err}")
endif()
foreach(file bin/tessera share/tessera/materials.toml share/doc/tessera/method.md
        share/doc/tessera/architecture.md share/doc/tessera/examples/lv_impact.toml)
  if(NOT EXISTS "${prefix}/${file}")
    message(FATAL_ERROR "cmake --install did not install ${file}")
  endif()
endforeach()

set(tessera "${prefix}/bin/tessera")
run_installed("^tessera [0-9]+\\.[0-9]+\\.[0-9]+\n$" "${tessera}" --version)
run_installed("materials library ${prefix}/share/tessera/materials.toml" "${tessera}" materials)
run_installed("valid, [0-9]+ particles" "${tessera}" check
              "${prefix}/share/doc/tessera/examples/lv_impact.toml")
file(REMOVE_RECURSE "${prefix}")
