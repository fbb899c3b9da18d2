zt_add_test(description_test
  SOURCES urdf_loader_test.cpp world_loader_test.cpp key_registry_test.cpp shipped_files_test.cpp
          signature_file_test.cpp profile_test.cpp shape_loader_test.cpp
  LIBS zt_description)
