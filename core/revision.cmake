# Writes OUTPUT, the definition of seabem::revision(): `git describe --always --dirty` of SOURCE,
# or "unknown" outside a git work tree. Run at every build; the file is rewritten only when the
# revision changed, so that only it recompiles.
set(revision "unknown")
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND "${GIT_EXECUTABLE}" -C "${SOURCE}" describe --always --dirty --abbrev=12
                  OUTPUT_VARIABLE out RESULT_VARIABLE rc OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(rc EQUAL 0 AND NOT out STREQUAL "")
    set(revision "${out}")
  endif()
endif()
set(text "// Generated at build time by core/revision.cmake: the source's git revision.\n#include \"seabem/version.hpp\"\n\nnamespace seabem {\nconst char* revision() { return \"${revision}\"; }\n}  // namespace seabem\n")
set(old "")
if(EXISTS "${OUTPUT}")
  file(READ "${OUTPUT}" old)
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUTPUT}" "${text}")
endif()
