# The documentation's references: links, anchors, "file, \"Section\"" references and
# paths in README.md, the other Markdown files and the headers' comments resolve;
# nothing cites a path outside the repository or an issue number. With its negative
# control: a temporary tree with one broken reference of each kind must be reported.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  set(check ${CMAKE_CURRENT_SOURCE_DIR}/check_references.py)
  add_test(NAME "docs: every link, section reference and path in the docs resolves, and none leaves the repository"
           COMMAND ${Python3_EXECUTABLE} ${check} ${PROJECT_SOURCE_DIR})
  add_test(NAME "docs: the reference check reports each kind of broken reference (negative control)"
           COMMAND ${Python3_EXECUTABLE} ${check} --self-test)
  set_tests_properties("docs: every link, section reference and path in the docs resolves, and none leaves the repository"
                       "docs: the reference check reports each kind of broken reference (negative control)"
                       PROPERTIES LABELS "docs;no_sanitize" TIMEOUT 60)
endif()

# The numbers README.md and apps/README.md state about the default runs (each marked
# `<!-- check: ... -->` after the number) against the command line's own output, and the
# negative control on the same runs (every number changed in its last digit must fail).
# The numbers are the Release program's, so the sanitizer build (-Og) does not run it;
# the Python-only reference checks need no second run there either.
if(Python3_Interpreter_FOUND AND TARGET coopdyn_app)
  add_test(NAME "docs: the numbers the READMEs state about the default runs are what coopdyn prints"
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_claims.py $<TARGET_FILE:coopdyn_app>
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties("docs: the numbers the READMEs state about the default runs are what coopdyn prints"
                       PROPERTIES LABELS "docs;cli;no_sanitize" TIMEOUT 300 COST 10)  # 10 s: started early
endif()

# The conventions figure of docs/model.md is drawn by a script in the repository.
if(EXISTS /usr/bin/python3)
  execute_process(COMMAND /usr/bin/python3 -c "import matplotlib, numpy" RESULT_VARIABLE COOPDYN_NO_MATPLOTLIB
                  OUTPUT_QUIET ERROR_QUIET)
  if(COOPDYN_NO_MATPLOTLIB EQUAL 0)
    set(conventions ${CMAKE_CURRENT_BINARY_DIR}/conventions.png)
    add_test(NAME "docs: plot_conventions.py draws the conventions figure of docs/model.md"
             COMMAND sh -c "rm -f '${conventions}' && /usr/bin/python3 '${PROJECT_SOURCE_DIR}/apps/plot_conventions.py' \
--out '${conventions}' && test -s '${conventions}'")
    set_tests_properties("docs: plot_conventions.py draws the conventions figure of docs/model.md"
                         PROPERTIES LABELS "docs;no_sanitize" TIMEOUT 120)
  endif()
endif()
