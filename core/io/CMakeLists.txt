# airmotor_io: file formats and devices. Core plus QtCore; no widgets.
add_library(airmotor_io STATIC
  csv.h csv.cpp
)
# Headers are included as "io/csv.h".
target_include_directories(airmotor_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(airmotor_io PUBLIC airmotor_core Qt6::Core)
set_target_properties(airmotor_io PROPERTIES POSITION_INDEPENDENT_CODE ON)
