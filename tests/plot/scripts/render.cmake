# render.cmake: one plot test.  Makes the SVG with `borenav plot`, checks it
# is a complete SVG document, renders it to PNG in headless Chromium and
# checks the PNG is not blank (png_ink: enough ink, and coloured pixels, i.e.
# data and not only axes).  Without chromium it prints "SKIP: chromium ..."
# (the test's SKIP_REGULAR_EXPRESSION) after checking the SVG; likewise
# "SKIP: png_ink was not built" without zlib.
# (In scripts/ so that tests/CMakeLists.txt, which includes tests/*/*.cmake, does not.)
#   cmake -DCMD=borenav -DARGS="plot|a.csv|..." -DSVG=out.svg -DPNG=out.png
#         -DINK=png_ink -DWINDOW=W,H [-DMIN_COLOUR=F] [-DOUT_OPT=--svg] -P render.cmake
string(REPLACE "|" ";" args "${ARGS}")
file(REMOVE "${SVG}" "${PNG}")
if(NOT DEFINED OUT_OPT)
  set(OUT_OPT -o)  # the option that names the SVG (borenav allan: --svg)
endif()
execute_process(COMMAND ${CMD} ${args} ${OUT_OPT} ${SVG} RESULT_VARIABLE rc OUTPUT_QUIET
                ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "borenav ${args} failed (${rc}): ${err}")
endif()
file(READ "${SVG}" doc)
string(LENGTH "${doc}" n)
if(n LESS 500 OR NOT doc MATCHES "^<\\?xml[^\n]*\n<svg " OR NOT doc MATCHES "</svg>\n$")
  message(FATAL_ERROR "${SVG} is not a complete SVG document (${n} bytes)")
endif()
if(doc MATCHES "[\"=, ](nan|inf|-nan|-inf)[\", ]")
  message(FATAL_ERROR "${SVG} holds a non-finite number")
endif()
message(STATUS "${SVG}: ${n} bytes")

if(NOT INK)
  message(STATUS "SKIP: png_ink was not built (zlib not found; Debian zlib1g-dev): the SVG was made but not rendered")
  return()
endif()
find_program(CHROMIUM NAMES chromium chromium-browser)
if(NOT CHROMIUM)
  message(STATUS "SKIP: chromium not found (Debian package chromium; .ci/run installs it): the SVG was made but not rendered")
  return()
endif()
string(RANDOM LENGTH 8 tag)
set(profile "${PNG}.profile-${tag}")
execute_process(COMMAND ${CHROMIUM} --headless --no-sandbox --disable-gpu --disable-quic
                        --no-first-run --disable-background-networking --disable-component-update
                        --disable-sync --hide-scrollbars --user-data-dir=${profile}
                        --screenshot=${PNG} --window-size=${WINDOW} file://${SVG}
                RESULT_VARIABLE rc OUTPUT_VARIABLE cout ERROR_VARIABLE cerr TIMEOUT 90)
file(REMOVE_RECURSE "${profile}")
if(NOT EXISTS "${PNG}")
  message(FATAL_ERROR "chromium wrote no screenshot (${rc}): ${cerr}")
endif()
if(NOT DEFINED MIN_COLOUR)
  set(MIN_COLOUR 0.0008)
endif()
execute_process(COMMAND ${INK} ${PNG} --min-ink 0.01 --min-colour ${MIN_COLOUR}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${PNG} looks blank (png_ink exit ${rc})")
endif()
