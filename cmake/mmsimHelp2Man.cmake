# Man pages from `--help`, with Debian's help2man: mmsim(1), and one page per subcommand,
# named as git names its own (mmsim-run(1), mmsim-study-run(1)), found by reading the
# "Subcommands:" table of each help text, so that a new subcommand gets its page unasked.
# Run at build time (cmake -P, see mmsimManPages.cmake) with
#   MMSIM_EXE      the built mmsim
#   MMSIM_VERSION  the project's version, for the pages' header and footer
#   HELP2MAN, GZIP the programs
#   OUT_DIR        the pages go to OUT_DIR/man1/*.1.gz (the folder is made anew)
#   SOURCE_DATE_EPOCH  optional: the pages' date (the Debian changelog's), for reproducible pages
cmake_minimum_required(VERSION 3.22)
foreach(var MMSIM_EXE MMSIM_VERSION HELP2MAN GZIP OUT_DIR)
  if(NOT ${var})
    message(FATAL_ERROR "mmsimHelp2Man.cmake: ${var} is not set")
  endif()
endforeach()

# The help text of `mmsim WORDS... --help`.
function(mmsim_help words out)
  execute_process(COMMAND ${MMSIM_EXE} ${words} --help OUTPUT_VARIABLE help
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " spelled "${words}")
    message(FATAL_ERROR "`mmsim ${spelled} --help` failed (exit ${rc}): ${err}")
  endif()
  set(${out} "${help}" PARENT_SCOPE)
endfunction()

# Appends "mmsim-word1-word2" to the list `pages`, "word1 word2" to `arguments` and its
# one-line summary to `summaries` (as a
# man page's NAME wants it: lower case, without the parenthesised detail), for each
# subcommand below WORDS, recursively.
function(mmsim_collect words)
  mmsim_help("${words}" help)
  # Semicolons would split the CMake lists below; a summary loses nothing by a comma.
  string(REPLACE ";" "," help "${help}")
  string(REGEX MATCH "\nSubcommands:\n(  [^\n]*\n)+" table "${help}")
  string(REGEX MATCHALL "\n  [a-z][a-z0-9-]*[^\n]*" rows "${table}")
  foreach(row IN LISTS rows)
    string(REGEX REPLACE "^\n  ([a-z][a-z0-9-]*).*$" "\\1" sub "${row}")
    string(REGEX REPLACE "^\n  [a-z][a-z0-9-]* *" "" summary "${row}")
    string(REGEX REPLACE " \\(.*$" "" summary "${summary}")
    if(summary STREQUAL "")
      set(summary "mmsim ${sub}")
    endif()
    string(SUBSTRING "${summary}" 0 1 first)
    string(SUBSTRING "${summary}" 1 -1 rest)
    string(TOLOWER "${first}" first)
    set(sub_words ${words} ${sub})
    string(REPLACE ";" "-" page "mmsim;${sub_words}")
    string(REPLACE ";" " " args "${sub_words}")
    set(pages ${pages} ${page})
    set(arguments ${arguments} "${args}")
    set(summaries ${summaries} "${first}${rest}")
    mmsim_collect("${sub_words}")
  endforeach()
  set(pages ${pages} PARENT_SCOPE)
  set(arguments ${arguments} PARENT_SCOPE)
  set(summaries ${summaries} PARENT_SCOPE)
endfunction()

# help2man PROGRAM NAME_LINE INCLUDE_TEXT: writes OUT_DIR/man1/<program's file name>.1.gz.
function(mmsim_man program name_line include_text)
  get_filename_component(page ${program} NAME)
  set(include_file ${OUT_DIR}/include/${page}.h2m)
  file(WRITE ${include_file} "${include_text}")
  set(env LC_ALL=C.UTF-8)
  if(SOURCE_DATE_EPOCH)
    list(APPEND env SOURCE_DATE_EPOCH=${SOURCE_DATE_EPOCH})
  endif()
  set(man ${OUT_DIR}/man1/${page}.1)
  execute_process(
    COMMAND ${CMAKE_COMMAND} -E env ${env}
            ${HELP2MAN} --no-info --section=1 --name=${name_line}
            --version-string=${MMSIM_VERSION} --source=mmsim\ ${MMSIM_VERSION}
            --include=${include_file} --output=${man} ${program}
    RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "help2man ${program} failed (exit ${rc}): ${err}")
  endif()
  # -n: no name or time stamp in the archive, so the page is the same at every build.
  execute_process(COMMAND ${GZIP} -9nf ${man} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "gzip -9n ${man} failed (exit ${rc})")
  endif()
endfunction()

file(REMOVE_RECURSE ${OUT_DIR})
file(MAKE_DIRECTORY ${OUT_DIR}/man1 ${OUT_DIR}/bin ${OUT_DIR}/include)
set(pages)
set(arguments)
set(summaries)
mmsim_collect("")

set(environment "[ENVIRONMENT]
.TP
.B MMSIM_DATA_DIR
The folder holding models/, scenarios/ and tools/. When it is not set, mmsim reads
\\fI../share/mmsim\\fR beside its own program (\\fI/usr/share/mmsim\\fR for \\fI/usr/bin/mmsim\\fR).
")
set(see_also_top "")
foreach(page IN LISTS pages)
  string(APPEND see_also_top ".BR ${page} (1),\n")
endforeach()
mmsim_man(${MMSIM_EXE}
  "whole-body differential-IK control of a mobile manipulator in MuJoCo"
  "${environment}[SEE ALSO]\n${see_also_top}and the documentation in share/doc/mmsim under the install prefix
(\\fI/usr/share/doc/mmsim\\fR for the Debian package).\n")

# A subcommand's page is made from a one-line script named after it: help2man takes the
# program's name for the page's name and runs the program with --help.
foreach(page args summary IN ZIP_LISTS pages arguments summaries)
  set(wrapper ${OUT_DIR}/bin/${page})
  file(WRITE ${wrapper} "#!/bin/sh\nexec \"${MMSIM_EXE}\" ${args} \"$@\"\n")
  file(CHMOD ${wrapper} PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ
                                    GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
  mmsim_man(${wrapper} "${summary}" "${environment}[SEE ALSO]\n.BR mmsim (1)\n")
endforeach()
file(REMOVE_RECURSE ${OUT_DIR}/bin ${OUT_DIR}/include)
file(TOUCH ${OUT_DIR}/stamp)
