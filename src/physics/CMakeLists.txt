add_library(zt_physics physics_world.cpp motor.cpp row_solvers.cpp separation_cache.cpp
            polyhedral_sat.cpp flat_contacts.cpp)
target_link_libraries(zt_physics PUBLIC zt_description zt_core PRIVATE zumotwin_bullet Eigen3::Eigen)
