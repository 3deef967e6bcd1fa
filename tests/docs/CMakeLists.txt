# The documentation for readers who never link somod agrees with the machine-readable
# schemas: every field of resources/schema/*.schema.json is in docs/format.md, and back.
if(Python3_Interpreter_FOUND)
  add_test(NAME docs.format_fields
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/format_docs_test.py
            --docs ${SOMOD_SOURCE_DIR}/docs/format.md --schemas ${SOMOD_RESOURCE_DIR}/schema)
  set_tests_properties(docs.format_fields PROPERTIES LABELS docs)
endif()
