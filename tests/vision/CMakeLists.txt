zt_add_test(vision_test
  SOURCES ccc_test.cpp blob_assembler_test.cpp box_merge_test.cpp signature_test.cpp
          view_flags_test.cpp
  LIBS zt_vision)
