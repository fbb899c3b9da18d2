zt_add_test(physics_test SOURCES physics_world_test.cpp gliding_pucks_test.cpp flat_puck_contacts_test.cpp motor_test.cpp row_solvers_test.cpp
            separation_cache_test.cpp polyhedral_sat_test.cpp
            LIBS zt_physics zumotwin_bullet)
