# field/: scalar-field and goal-mask images from a ShapeDescription. Pure geometry on core/ images.
add_library(zt_field field.cpp)
target_link_libraries(zt_field PUBLIC zt_core zt_description)
