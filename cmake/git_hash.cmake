# Run at build time (see the graspkit_git_hash target in the top-level CMakeLists.txt): writes
# OUT with the checkout's short hash, "-dirty" when tracked files differ from HEAD, or "unknown"
# outside a git checkout. configure_file rewrites OUT only when the text changes, so a commit
# recompiles version.cpp alone and an unchanged tree recompiles nothing.
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY "${SRC}"
                OUTPUT_VARIABLE hash OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR NOT hash)
  set(hash "unknown")
else()
  # `status` refreshes stat data first, so a touched but unchanged file does not count as a change.
  execute_process(COMMAND git status --porcelain --untracked-files=no WORKING_DIRECTORY "${SRC}"
                  OUTPUT_VARIABLE changes OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(changes)
    string(APPEND hash "-dirty")
  endif()
endif()
file(WRITE "${OUT}.tmp" "#pragma once\n// Generated at build time by cmake/git_hash.cmake.\n#define GRASPKIT_GIT_HASH_STRING \"${hash}\"\n")
configure_file("${OUT}.tmp" "${OUT}" COPYONLY)
file(REMOVE "${OUT}.tmp")
