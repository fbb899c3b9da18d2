# Documentation checks (label docs). Debian's Python, not one on PATH: it has pytest and the
# packages scripts/ use.
set(ZT_PYTHON /usr/bin/python3)
add_test(NAME Docs.EveryCitedFileAndSectionExists
         COMMAND ${ZT_PYTHON} scripts/check-references.py
         WORKING_DIRECTORY ${ZUMOTWIN_SOURCE_ROOT})
add_test(NAME Docs.ReferenceCheckerFlagsDanglingReferences
         COMMAND ${ZT_PYTHON} -m pytest -q -p no:cacheprovider tests/docs/test_check_references.py
         WORKING_DIRECTORY ${ZUMOTWIN_SOURCE_ROOT})
# The layering: each src/ library links exactly the libraries whose headers it includes.
add_test(NAME Build.EveryLibraryLinksExactlyWhatItIncludes
         COMMAND ${ZT_PYTHON} scripts/check-layering.py
         WORKING_DIRECTORY ${ZUMOTWIN_SOURCE_ROOT})
add_test(NAME Build.LayeringCheckerFlagsMismatchedLinks
         COMMAND ${ZT_PYTHON} -m pytest -q -p no:cacheprovider tests/docs/test_check_layering.py
         WORKING_DIRECTORY ${ZUMOTWIN_SOURCE_ROOT})
set_tests_properties(Docs.EveryCitedFileAndSectionExists Docs.ReferenceCheckerFlagsDanglingReferences
                     Build.EveryLibraryLinksExactlyWhatItIncludes
                     Build.LayeringCheckerFlagsMismatchedLinks
                     PROPERTIES LABELS docs)
add_test(NAME Docs.StatedFiguresAreThePinnedResults
         COMMAND ${ZT_PYTHON} -m pytest -q -p no:cacheprovider tests/docs/test_doc_figures.py
         WORKING_DIRECTORY ${ZUMOTWIN_SOURCE_ROOT})
set_tests_properties(Docs.StatedFiguresAreThePinnedResults PROPERTIES LABELS docs)
