# Firmware-like controllers: Readings in, MotorCommand out. The code must be what a Zumo 32U4's
# ATmega32U4 could run, so it depends on the C++ standard library only and builds without
# exceptions or RTTI.
set(ZT_CONTROL_SOURCES constant.cpp scripted.cpp wander.cpp drive.cpp oc2.cpp)
set(ZT_CONTROL_FIRMWARE_OPTIONS -fno-exceptions -fno-rtti)

add_library(zt_control ${ZT_CONTROL_SOURCES})
target_include_directories(zt_control PUBLIC ${CMAKE_SOURCE_DIR}/src)
# Under ZUMOTWIN_SANITIZE or ZUMOTWIN_FUZZ (both UBSan), UBSan's vptr check in every consumer references the typeinfo of these
# classes, which a -fno-rtti build never emits (link error: "undefined reference to typeinfo for
# zt::ctl::WanderController"). So the sanitizer build keeps RTTI in zt_control; the firmware check
# below still builds the same sources with -fno-rtti in every configuration.
if(ZUMOTWIN_SANITIZE OR ZUMOTWIN_FUZZ)
  target_compile_options(zt_control PRIVATE -fno-exceptions)
else()
  target_compile_options(zt_control PRIVATE ${ZT_CONTROL_FIRMWARE_OPTIONS})
endif()

# Build check: the same sources with nothing but src/control on the include path and no link
# dependencies, so an include of core/, of any simulator folder or of a third-party header fails the
# build. Part of ALL; nothing links it.
add_library(control_firmware_check OBJECT ${ZT_CONTROL_SOURCES})
target_include_directories(control_firmware_check PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(control_firmware_check PRIVATE ${ZT_CONTROL_FIRMWARE_OPTIONS})
